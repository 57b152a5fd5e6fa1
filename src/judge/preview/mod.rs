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
//!
//! [`compute`] renders in bands of rows and keeps only what the picture shows:
//! 8-bit panels and an f32 ΔE per pixel, about 10 bytes a pixel for one
//! configuration, so an 8192×8192 preview stays near a gigabyte.

mod panels;
pub(crate) mod render;
mod scene;

pub use panels::{Panel, compose_png, compose_png_from};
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

use crate::judge::image::{heat_map, nice_ceiling, space_to_srgb8, xyz_to_srgb8};
use crate::judge::scene::medium_offsets;
use crate::judge::stats::Stats;
use crate::judge::truth::Observer;
use crate::optics::materials::Material;
use crate::table::Frames;
use std::borrow::Cow;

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
            medium: Material::find("N-BK7").expect("N-BK7 is catalogued"),
        }
    }
}

/// One configuration's approximation and its score.
#[derive(Debug, Clone, PartialEq)]
pub struct Approximation {
    /// The configuration.
    pub config: Config,
    /// The approximation as 8-bit sRGB per pixel (from the configuration's
    /// working space, out-of-gamut channels clipped).
    pub pixels: Vec<[u8; 3]>,
    /// CIEDE2000 per pixel against the truth (computed in f64, stored as f32).
    pub delta_e: Vec<f32>,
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
    /// The truth through the first configuration's reference lines, as 8-bit
    /// sRGB per pixel.
    pub truth: Vec<[u8; 3]>,
    /// One per configuration, in order.
    pub approximations: Vec<Approximation>,
}

/// What [`compute`] keeps of one configuration while it renders band by band:
/// its 8-bit pixels, its ΔE, and their sum and largest value in f64 (so that the
/// mean is `eval`'s rather than that of rounded values).
struct Kept {
    pixels: Vec<[u8; 3]>,
    delta_e: Vec<f32>,
    sum: f64,
    max: f64,
}

/// Pixels rendered at a time by [`compute`] (a band of whole rows).
const BAND_PIXELS: usize = 1 << 21;

/// Rows of work [`compute`] reports for `configs` configurations.
pub fn work_rows(picture: &Picture, configs: &[Config]) -> u64 {
    let mut lines: Vec<_> = configs.iter().map(|c| c.reference_line).collect();
    lines.dedup();
    (picture.height * (lines.len() + 2 * configs.len())) as u64
}

/// Render the truth once per reference line and every configuration's
/// approximation and ΔE, band by band. `progress` hears of every finished row
/// (see [`work_rows`]).
pub fn compute(
    configs: &[Config],
    options: &PreviewOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<Preview, PictureError> {
    let band = (BAND_PIXELS / options.size.0.max(1)).max(1);
    compute_in_bands(configs, options, band, progress)
}

/// [`compute`], `band` rows at a time.
fn compute_in_bands(
    configs: &[Config],
    options: &PreviewOptions,
    band: usize,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<Preview, PictureError> {
    let medium = options.medium;
    let frames: Vec<Frames> = configs
        .iter()
        .map(crate::generate_frames)
        .collect::<Result<_, _>>()?;
    let picture = Picture::of_kind(options.scene, options.size, options.spread_px)?;
    let observer = Observer::default();
    // A table's offsets are relative to its reference lines; the truth is
    // displaced the same way, as `eval` does: one truth per line in use.
    let mut lines: Vec<(crate::ReferenceLine, Vec<f64>)> = Vec::new();
    for config in configs {
        let line = config.reference_line;
        if !lines.iter().any(|(l, _)| *l == line) {
            lines.push((line, medium_offsets(medium, &line.lines())));
        }
    }
    let pixels = picture.width * picture.height;
    let mut truth8 = Vec::with_capacity(pixels);
    let mut kept: Vec<Kept> = configs
        .iter()
        .map(|_| Kept {
            pixels: Vec::with_capacity(pixels),
            delta_e: Vec::with_capacity(pixels),
            sum: 0.0,
            max: 0.0,
        })
        .collect();
    for start in (0..picture.height).step_by(band) {
        let rows = start..(start + band).min(picture.height);
        let truths: Vec<Image> = lines
            .iter()
            .map(|(_, u)| render::truth_rows(&picture, &observer, u, rows.clone(), progress))
            .collect();
        truth8.extend(xyz_to_srgb8(&truths[0]));
        for ((config, frames), kept) in configs.iter().zip(&frames).zip(&mut kept) {
            let line = lines
                .iter()
                .position(|(l, _)| *l == config.reference_line)
                .expect("every configuration's line has its truth");
            let image =
                render::approximation_rows(&picture, &observer, frames, rows.clone(), progress);
            let band_delta_e = delta_e_in(
                &truths[line],
                &image,
                observer.white,
                &config.colour_space,
                progress,
            );
            kept.delta_e.extend(band_delta_e.iter().map(|&d| d as f32));
            kept.sum += band_delta_e.iter().sum::<f64>();
            kept.max = band_delta_e.iter().copied().fold(kept.max, f64::max);
            kept.pixels
                .extend(space_to_srgb8(&image, &config.colour_space));
        }
    }
    let approximations = configs
        .iter()
        .zip(kept)
        .map(|(config, kept)| Approximation {
            config: config.clone(),
            stats: Stats {
                mean: kept.sum / kept.delta_e.len() as f64,
                max: kept.max,
                ..Stats::of_f32(&kept.delta_e)
            },
            pixels: kept.pixels,
            delta_e: kept.delta_e,
        })
        .collect();
    Ok(Preview {
        truth: truth8,
        picture,
        medium: medium.name,
        approximations,
    })
}

impl Preview {
    /// The panels: truth, then each approximation followed by its ΔE heat-map,
    /// every heat-map on one shared scale: twice the worst mean, so typical
    /// errors sit mid-scale and the worst fringes saturate.
    pub fn panels(&self) -> Vec<Panel<'_>> {
        (0..self.panel_count()).map(|i| self.panel(i)).collect()
    }

    /// How many panels [`Preview::panels`] has.
    pub fn panel_count(&self) -> usize {
        1 + 2 * self.approximations.len()
    }

    /// Panel `index` of [`Preview::panels`], made on its own (a heat-map's
    /// pixels only while it is needed).
    pub fn panel(&self, index: usize) -> Panel<'_> {
        if index == 0 {
            let spread = match self.picture.spread {
                Spread::Uniform(s) => format!("F-C spread {} px", trim(s)),
                Spread::Ramp(s) => format!("F-C spread 0 → {} px, left to right", trim(s)),
            };
            return Panel {
                caption: format!(
                    "Spectral truth (1 nm steps, 380-780 nm) through {}, {spread}",
                    self.medium
                ),
                pixels: Cow::Borrowed(&self.truth),
                scale: None,
            };
        }
        let i = (index - 1) / 2;
        let a = &self.approximations[i];
        let which = if self.approximations.len() > 1 {
            format!(" {}", i + 1)
        } else {
            String::new()
        };
        if index % 2 == 1 {
            return Panel {
                caption: format!(
                    "Approximation{which}: Σ K_n c(x + s·offset_n), {}{}",
                    describe(&a.config),
                    if a.config.colour_space.is_srgb() {
                        ""
                    } else {
                        "; shown as sRGB, out-of-gamut channels clipped"
                    }
                ),
                pixels: Cow::Borrowed(&a.pixels),
                scale: None,
            };
        }
        let worst_mean = self
            .approximations
            .iter()
            .map(|a| a.stats.mean)
            .fold(0.0, f64::max);
        let scale = nice_ceiling(2.0 * worst_mean);
        Panel {
            caption: format!(
                "CIEDE2000{which}, truth vs approximation: mean {:.3}, p99 {:.3}, max {:.3}",
                a.stats.mean, a.stats.p99, a.stats.max
            ),
            pixels: Cow::Owned(heat_map(&a.delta_e, scale)),
            scale: Some(scale),
        }
    }

    /// The whole preview as one PNG, each panel made as it is written.
    pub fn png(&self) -> Result<Vec<u8>, PictureError> {
        let (width, height) = (self.picture.width, self.picture.height);
        compose_png_from(width, height, self.panel_count(), |i| self.panel(i))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::judge::image::to_srgb8;

    #[test]
    fn bands_render_what_one_pass_renders() {
        let configs = [Config::spectral(4), Config::default()];
        let options = PreviewOptions {
            size: (40, 23),
            spread_px: 9.0,
            ..PreviewOptions::default()
        };
        let picture = Picture::of_kind(options.scene, options.size, options.spread_px).unwrap();
        let observer = Observer::default();
        let u = medium_offsets(options.medium, &crate::ReferenceLine::SodiumD.lines());
        let truth = truth(&picture, &observer, &u, &|_| {});
        for band in [1, 5, 23, 100] {
            let preview = compute_in_bands(&configs, &options, band, &|_| {}).unwrap();
            assert_eq!(preview.truth, xyz_to_srgb8(&truth), "band {band}");
            for (config, a) in configs.iter().zip(&preview.approximations) {
                let frames = crate::generate_frames(config).unwrap();
                let image = approximation(&picture, &observer, &frames, &|_| {});
                assert_eq!(a.pixels, to_srgb8(&image), "band {band}");
                let de = delta_e(&truth, &image, observer.white, &|_| {});
                let de32: Vec<f32> = de.iter().map(|&d| d as f32).collect();
                assert_eq!(a.delta_e, de32, "band {band}");
                let stats = Stats::of(&de);
                assert!((a.stats.mean - stats.mean).abs() < 1e-12, "band {band}");
                assert_eq!(a.stats.max, stats.max, "band {band}");
                assert_eq!(a.stats.p99, f64::from(stats.p99 as f32), "band {band}");
            }
        }
    }
}
