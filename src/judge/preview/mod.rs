//! `specgen preview`: a dispersive scene drawn three ways.
//!
//! - Truth: every pixel is the CIE 1931 2° response under D65 (1 nm, 380–780 nm)
//!   to what each wavelength λ sees at `x + s·u(λ)`, u the medium's normalised
//!   dispersion and s the F–C spread in pixels, exactly as [`crate::judge::eval`]
//!   integrates it.
//! - Approximation: `Σ_n K_n · c(x + s·offset_n)`, c the linear sRGB of the
//!   region there, averaged over the frames of a temporal sequence.
//! - Their CIEDE2000, pixel by pixel, against the scene's white.
//!
//! A picture is made of rows of regions, each region one reflectance, so the
//! dispersion only ever moves along a row. Every wavelength that lands in one
//! region lands there on a contiguous run of the wavelengths sorted by u, so a
//! pixel costs the regions it crosses: a prefix sum over that order turns each
//! run into one subtraction. The approximation does the same over its samples
//! sorted by offset, which also keeps long temporal sequences cheap.

mod panels;
pub(crate) mod render;
mod scene;

pub use panels::{Panel, compose_png};
pub use render::{
    Image, View, approximation, approximation_through, delta_e, delta_e_in, input, truth,
    truth_through,
};
pub use scene::{
    DEFAULT_SIZE, DEFAULT_SPREAD_PX, EVAL_HEIGHT_PX, MAX_SIDE, MAX_SPREAD_PX, MIN_SIDE, Picture,
    SceneKind, Spread, check_size, check_spread,
};

use crate::config::Config;
use crate::error::PictureError;
use crate::judge::caption::{describe, trim};
use crate::judge::eval::{self, Observer, Stats};
use crate::judge::image::{heat_map, nice_ceiling, space_to_srgb8, xyz_to_srgb8};
use crate::optics::materials::{self, Material};
use crate::table::Frames;

/// What a preview shows besides the configurations.
#[derive(Debug, Clone, PartialEq)]
pub struct PreviewOptions {
    /// Which scene.
    pub scene: SceneKind,
    /// Width and height of each panel (the eval strip uses the height only).
    pub size: (usize, usize),
    /// F–C spread, pixels (at the right edge, for the glass scene).
    pub spread_px: f64,
    /// The medium the scene is seen through.
    pub medium: &'static Material,
}

impl Default for PreviewOptions {
    fn default() -> Self {
        PreviewOptions {
            scene: SceneKind::Glass,
            size: DEFAULT_SIZE,
            spread_px: DEFAULT_SPREAD_PX,
            medium: materials::lookup("N-BK7").expect("N-BK7 is catalogued"),
        }
    }
}

/// One configuration's approximation and its score.
#[derive(Debug, Clone, PartialEq)]
pub struct Approximation {
    /// The configuration.
    pub config: Config,
    /// Linear sRGB per pixel.
    pub image: Image,
    /// CIEDE2000 per pixel against the truth.
    pub delta_e: Vec<f64>,
    /// Summary of `delta_e`.
    pub stats: Stats,
}

/// A computed preview: the truth and one approximation per configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Preview {
    /// The scene.
    pub picture: Picture,
    /// The medium's name.
    pub medium: &'static str,
    /// CIE XYZ per pixel, through the first configuration's reference lines.
    pub truth: Image,
    /// One per configuration, in order.
    pub approximations: Vec<Approximation>,
}

/// Rows of work [`compute`] reports for `configs` configurations.
pub fn work_rows(picture: &Picture, configs: &[Config]) -> u64 {
    let mut lines: Vec<_> = configs.iter().map(|c| c.reference_line).collect();
    lines.dedup();
    (picture.height * (lines.len() + 2 * configs.len())) as u64
}

/// Render the truth once and every configuration's approximation and ΔE.
/// `progress` hears of every finished row (see [`work_rows`]).
pub fn compute(
    configs: &[Config],
    options: &PreviewOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<Preview, PictureError> {
    let medium = options.medium;
    let frames: Vec<Frames> = configs
        .iter()
        .map(crate::generate_frames)
        .collect::<Result<_, _>>()?;
    let picture = Picture::of_kind(options.scene, options.size, options.spread_px)?;
    let observer = Observer::default();
    let mut truths: Vec<(crate::ReferenceLine, Image)> = Vec::new();
    let mut approximations = Vec::with_capacity(configs.len());
    for (config, frames) in configs.iter().zip(&frames) {
        // A table's offsets are relative to its reference lines; the truth is
        // displaced the same way, as `eval` does.
        let line = config.reference_line;
        if !truths.iter().any(|(l, _)| *l == line) {
            let u = eval::medium_offsets(medium, &line.lines());
            truths.push((line, truth(&picture, &observer, &u, progress)));
        }
        let truth = &truths
            .iter()
            .find(|(l, _)| *l == line)
            .expect("just added")
            .1;
        let image = approximation(&picture, &observer, frames, progress);
        let delta_e = delta_e_in(
            truth,
            &image,
            observer.white,
            &config.colour_space,
            progress,
        );
        approximations.push(Approximation {
            config: config.clone(),
            stats: Stats::of(&delta_e),
            image,
            delta_e,
        });
    }
    Ok(Preview {
        truth: truths.swap_remove(0).1,
        picture,
        medium: medium.name,
        approximations,
    })
}

impl Preview {
    /// The panels: truth, then each approximation followed by its ΔE heat-map,
    /// every heat-map on one shared scale: twice the worst mean, so typical
    /// errors sit mid-scale and the worst fringes saturate.
    pub fn panels(&self) -> Vec<Panel> {
        let worst_mean = self
            .approximations
            .iter()
            .map(|a| a.stats.mean)
            .fold(0.0, f64::max);
        let scale = nice_ceiling(2.0 * worst_mean);
        let spread = match self.picture.spread {
            Spread::Uniform(s) => format!("F-C spread {} px", trim(s)),
            Spread::Ramp(s) => format!("F-C spread 0 → {} px, left to right", trim(s)),
        };
        let mut panels = vec![Panel {
            caption: format!(
                "Spectral truth (1 nm steps, 380-780 nm) through {}, {spread}",
                self.medium
            ),
            pixels: xyz_to_srgb8(&self.truth),
            scale: None,
        }];
        for (i, a) in self.approximations.iter().enumerate() {
            let which = if self.approximations.len() > 1 {
                format!(" {}", i + 1)
            } else {
                String::new()
            };
            panels.push(Panel {
                caption: format!(
                    "Approximation{which}: Σ K_n c(x + s·offset_n), {}{}",
                    describe(&a.config),
                    if a.config.colour_space.is_srgb() {
                        ""
                    } else {
                        "; shown as sRGB, out-of-gamut channels clipped"
                    }
                ),
                pixels: space_to_srgb8(&a.image, &a.config.colour_space),
                scale: None,
            });
            panels.push(Panel {
                caption: format!(
                    "CIEDE2000{which}, truth vs approximation: mean {:.3}, p99 {:.3}, max {:.3}",
                    a.stats.mean, a.stats.p99, a.stats.max
                ),
                pixels: heat_map(&a.delta_e, scale),
                scale: Some(scale),
            });
        }
        panels
    }

    /// The whole preview as one PNG.
    pub fn png(&self) -> Result<Vec<u8>, PictureError> {
        compose_png(self.picture.width, self.picture.height, &self.panels())
    }
}
