//! `specgen eval`: how close a table comes to a dense spectral render.
//!
//! The scene is a 1-D strip of measured reflectance spectra under D65, with
//! sharp edges between them and against white and black, repeated
//! periodically. It is seen through a medium that displaces wavelength λ by
//! `s·u(λ)` pixels, u(λ) = (n(λ) − n_ref)/(n_F − n_C) of a real glass, s the F–C
//! spread in pixels.
//!
//! - Truth: at each pixel centre x, the CIE 1931 2° response (1 nm steps,
//!   380–780 nm) to the spectrum that each wavelength sees at x + s·u(λ).
//! - Approximation: `Σ_n K_n · c(x + s·offset_n)` with c the linear sRGB
//!   of the patch there, averaged over the frames of a temporal sequence.
//!
//! Both become CIELAB against the scene's white; the score is CIEDE2000.

use crate::colour::colorimetry::Colorimetry;
use crate::colour::grid::VisibleGrid;
use crate::colour::matrix::Mat3;
use crate::colour::observer::Cmf;
use crate::colour::space::{XYZ_TO_SRGB, srgb_to_xyz_exact};
use crate::colour::spectra;
use crate::config::Config;
use crate::error::Error;
use crate::judge::difference::{ciede2000, lab};
use crate::methods::Method;
use crate::optics::dispersion::ReferenceLines;
use crate::optics::materials::{self, Material};
use crate::sampling::Mode;
use crate::table::Table;
use serde::Serialize;

/// The F–C spreads `specgen eval` reports, pixels.
pub const SPREADS_PX: [f64; 3] = [2.0, 8.0, 32.0];
/// Default patch width, pixels.
pub const DEFAULT_PATCH_PX: usize = 32;

/// One region of the scene: a reflectance at 1 nm over 380–780 nm.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    /// Sample name (e.g. "CES 12", "white").
    pub name: String,
    /// Reflectance at 380, 381, …, 780 nm.
    pub reflectance: Vec<f64>,
}

/// A periodic 1-D strip of patches of equal width.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// What the scene shows.
    pub name: String,
    /// The patches from left to right.
    pub patches: Vec<Patch>,
    /// Width of every patch, pixels.
    pub patch_px: usize,
}

impl Scene {
    /// Lay out `spectra` as `s_i, white, s_i, black, s_i` for each i in turn, so
    /// every sample meets white, black and its neighbour in the list.
    pub fn from_spectra(name: &str, spectra: Vec<Patch>, patch_px: usize) -> Scene {
        let white = Patch {
            name: "white".into(),
            reflectance: vec![1.0; VisibleGrid::LEN],
        };
        let black = Patch {
            name: "black".into(),
            reflectance: vec![0.0; VisibleGrid::LEN],
        };
        let mut patches = Vec::with_capacity(spectra.len() * 5);
        for s in spectra {
            patches.push(s.clone());
            patches.push(white.clone());
            patches.push(s.clone());
            patches.push(black.clone());
            patches.push(s);
        }
        Scene {
            name: name.to_string(),
            patches,
            patch_px: patch_px.max(1),
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> usize {
        self.patches.len() * self.patch_px
    }

    /// Index of the patch at position `x` (pixels, periodic).
    fn patch_at(&self, x: f64) -> usize {
        let period = self.width() as f64;
        let p = x.rem_euclid(period);
        ((p / self.patch_px as f64) as usize).min(self.patches.len() - 1)
    }
}

/// The observer and light the truth is integrated with: CIE 1931 2° at 1 nm
/// times D65, normalised so a perfect white has Y = 1.
pub type Observer = Colorimetry;

impl Default for Colorimetry {
    fn default() -> Self {
        Colorimetry::new(Cmf::Cie1931)
    }
}

/// The normalised dispersion u(λ) of the medium at 380, 381, …, 780 nm.
pub fn medium_offsets(material: &Material, lines: &ReferenceLines) -> Vec<f64> {
    (0..VisibleGrid::LEN)
        .map(|i| material.normalised_offset(VisibleGrid::wavelength(i), lines))
        .collect()
}

/// Mean, 99th percentile and maximum of a set of ΔE values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stats {
    /// Mean CIEDE2000.
    pub mean: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Maximum.
    pub max: f64,
}

impl Stats {
    /// Summarise `values` (not empty).
    pub fn of(values: &[f64]) -> Stats {
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let mean = sorted.iter().sum::<f64>() / sorted.len() as f64;
        let rank = ((0.99 * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1;
        Stats {
            mean,
            p99: sorted[rank],
            max: sorted[sorted.len() - 1],
        }
    }
}

/// The scene's truth at one spread, reusable across many approximations.
#[derive(Debug, Clone)]
pub struct Truth {
    /// F–C spread, pixels.
    pub spread_px: f64,
    /// Where in each pixel it is sampled (0.5: the centre).
    pub phase: f64,
    /// CIELAB of each pixel.
    pub lab: Vec<[f64; 3]>,
    /// Linear sRGB of each patch (what the approximation is given).
    patch_rgb: Vec<[f64; 3]>,
    /// Observer white, for Lab.
    white: [f64; 3],
    to_xyz: Mat3,
}

impl Truth {
    /// Integrate the scene through the medium at `spread_px`.
    pub fn new(scene: &Scene, observer: &Observer, medium: &[f64], spread_px: f64) -> Truth {
        Truth::sampled_at(scene, observer, medium, spread_px, 0.5)
    }

    /// As [`Truth::new`], with pixel `px` sampled at `px + phase` instead of its
    /// centre: fitting over several phases keeps a placement from exploiting
    /// where edges fall between pixel centres.
    pub fn sampled_at(
        scene: &Scene,
        observer: &Observer,
        medium: &[f64],
        spread_px: f64,
        phase: f64,
    ) -> Truth {
        let shifts: Vec<f64> = medium.iter().map(|u| spread_px * u).collect();
        let lab = (0..scene.width())
            .map(|px| {
                let x = px as f64 + phase;
                let mut xyz = [0.0; 3];
                for (i, shift) in shifts.iter().enumerate() {
                    let r = scene.patches[scene.patch_at(x + shift)].reflectance[i];
                    for k in 0..3 {
                        xyz[k] += observer.weights[i][k] * r;
                    }
                }
                lab(xyz, observer.white)
            })
            .collect();
        let patch_rgb = scene
            .patches
            .iter()
            .map(|p| XYZ_TO_SRGB.apply(observer.xyz(&p.reflectance)))
            .collect();
        Truth {
            spread_px,
            phase,
            lab,
            patch_rgb,
            white: observer.white,
            to_xyz: srgb_to_xyz_exact(),
        }
    }

    /// Per-pixel CIEDE2000 of the frame average of `frames` against the truth.
    pub fn delta_e(&self, scene: &Scene, frames: &[Table]) -> Vec<f64> {
        let weight = 1.0 / frames.len() as f64;
        (0..scene.width())
            .map(|px| {
                let x = px as f64 + self.phase;
                let mut rgb = [0.0; 3];
                for table in frames {
                    let mut frame = [0.0; 3];
                    for s in &table.samples {
                        let c = self.patch_rgb[scene.patch_at(x + self.spread_px * s.offset)];
                        let part = s.matrix.apply(c);
                        for k in 0..3 {
                            frame[k] += part[k];
                        }
                    }
                    // No clamp: the truth itself leaves the sRGB gamut at saturated
                    // fringes, and the score compares colours, not displays.
                    for k in 0..3 {
                        rgb[k] += weight * frame[k];
                    }
                }
                ciede2000(self.lab[px], lab(self.to_xyz.apply(rgb), self.white))
            })
            .collect()
    }

    /// Summary statistics of [`Truth::delta_e`].
    pub fn score(&self, scene: &Scene, frames: &[Table]) -> Stats {
        Stats::of(&self.delta_e(scene, frames))
    }
}

/// Which spectra a scene shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SceneSet {
    /// [`spectra::judging_sets`]: held out from every fit.
    Judging,
    /// [`spectra::training_sets`]: what the spectral method's placement was fitted on.
    Training,
}

impl SceneSet {
    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            SceneSet::Judging => "judging",
            SceneSet::Training => "training",
        }
    }
}

/// The standard scene of `set`, every spectrum resampled to 1 nm over 380–780 nm.
pub fn scene(set: SceneSet, patch_px: usize) -> Scene {
    let sets = match set {
        SceneSet::Judging => spectra::judging_sets(),
        SceneSet::Training => spectra::training_sets(),
    };
    let patches = sets
        .iter()
        .flat_map(|s| s.iter().map(move |r| (s.name, r)))
        .map(|(set_name, r)| Patch {
            name: format!("{set_name}: {}", r.name),
            reflectance: r.resample(
                VisibleGrid::FIRST_NM as f64,
                VisibleGrid::LAST_NM as f64,
                1.0,
            ),
        })
        .collect();
    Scene::from_spectra(set.name(), patches, patch_px)
}

/// What `specgen eval` measures besides the configuration itself.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalOptions {
    /// The medium's material name (see [`materials::lookup`]).
    pub medium: String,
    /// Which spectra the scene shows.
    pub scene: SceneSet,
    /// Width of each patch, pixels.
    pub patch_px: usize,
    /// F–C spreads to score, pixels.
    pub spreads_px: Vec<f64>,
    /// Where in each pixel the scene is sampled (0.5: the centre).
    pub phase: f64,
}

impl Default for EvalOptions {
    fn default() -> Self {
        EvalOptions {
            medium: "N-BK7".into(),
            scene: SceneSet::Judging,
            patch_px: DEFAULT_PATCH_PX,
            spreads_px: SPREADS_PX.to_vec(),
            phase: 0.5,
        }
    }
}

/// One spread's scores.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// F–C spread, pixels.
    pub spread_px: f64,
    /// The configuration under test (its frame average when it has several).
    pub config: Stats,
    /// The diagonal method's best mode at the same N (lowest mean).
    pub diagonal_best: Stats,
    /// Which mode that was.
    pub diagonal_best_mode: &'static str,
}

/// The result of `specgen eval`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// Scene set name.
    pub scene: &'static str,
    /// Number of patches in the scene.
    pub patches: usize,
    /// Patch width, pixels.
    pub patch_px: usize,
    /// The medium's name.
    pub medium: &'static str,
    /// One row per spread.
    pub rows: Vec<Row>,
}

/// The diagonal configurations `config` is compared with: every mode that
/// supports its N, with the reference tool's default range and observer,
/// otherwise (offsets, reference line) as `config`.
pub fn diagonal_candidates(config: &Config) -> Vec<Config> {
    let modes: &[Mode] = if (3..=4).contains(&config.samples) {
        &[Mode::Fraunhofer, Mode::Gaussian, Mode::Linear]
    } else {
        &[Mode::Gaussian, Mode::Linear]
    };
    let defaults = Config::default();
    modes
        .iter()
        .map(|&mode| Config {
            mode,
            method: Method::Diagonal,
            cmf: Method::Diagonal.default_cmf(),
            frames: 1,
            min_nm: defaults.min_nm,
            max_nm: defaults.max_nm,
            correct: true,
            ..config.clone()
        })
        .collect()
}

/// Score `config` on the scene of `options`, beside the diagonal method's best mode.
pub fn report(config: &Config, options: &EvalOptions) -> Result<Report, Error> {
    let frames = crate::generate_frames(config)?;
    let medium = materials::lookup(&options.medium).ok_or_else(|| Error::UnknownMaterial {
        name: options.medium.clone(),
    })?;
    let candidates: Vec<(Mode, Table)> = diagonal_candidates(config)
        .into_iter()
        .map(|c| crate::generate(&c).map(|t| (c.mode, t)))
        .collect::<Result<_, _>>()?;
    let scene = scene(options.scene, options.patch_px);
    let observer = Observer::default();
    let offsets = medium_offsets(medium, &config.reference_line.lines());
    let rows = options
        .spreads_px
        .iter()
        .map(|&spread_px| {
            let truth = Truth::sampled_at(&scene, &observer, &offsets, spread_px, options.phase);
            let (mode, best) = candidates
                .iter()
                .map(|(mode, t)| (*mode, truth.score(&scene, std::slice::from_ref(t))))
                .min_by(|a, b| a.1.mean.total_cmp(&b.1.mean))
                .expect("there is always a candidate mode");
            Row {
                spread_px,
                config: truth.score(&scene, &frames),
                diagonal_best: best,
                diagonal_best_mode: mode.name(),
            }
        })
        .collect();
    Ok(Report {
        scene: options.scene.name(),
        patches: scene.patches.len(),
        patch_px: scene.patch_px,
        medium: medium.name,
        rows,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_take_the_rank_ceil_99_percent() {
        // 1, 2, …, n in a scrambled order: the 99th percentile is the value of
        // rank ⌈0.99·n⌉ (from 1), so n = 100 gives 99 and n = 101 gives 100.
        for (n, p99) in [
            (1, 1.0),
            (2, 2.0),
            (10, 10.0),
            (100, 99.0),
            (101, 100.0),
            (200, 198.0),
            (1000, 990.0),
        ] {
            let values: Vec<f64> = (0..n).map(|i| ((i * 37) % n + 1) as f64).collect();
            let stats = Stats::of(&values);
            assert_eq!(stats.p99, p99, "n = {n}");
            assert_eq!(stats.max, n as f64, "n = {n}");
            assert_eq!(stats.mean, (n + 1) as f64 / 2.0, "n = {n}");
        }
        let stats = Stats::of(&[0.5, 4.0, 0.25, 1.25]);
        assert_eq!((stats.mean, stats.p99, stats.max), (1.5, 4.0, 4.0));
    }
}
