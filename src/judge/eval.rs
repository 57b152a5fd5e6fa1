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
//! - Approximation: `Σ_n K_n · c(x + s·offset_n)` with c the colour of the
//!   patch there in the configuration's working space (linear sRGB by
//!   default), averaged over the frames of a temporal sequence.
//!
//! Both become CIELAB (D65) against the scene's white, the approximation read
//! back from the working space to XYZ; the score is CIEDE2000.
//! Beside it the report gives the per-nanometre limit of the configuration's
//! basis (one matrix per nm, what the spectral method tends to) and, for a
//! temporal sequence, the convergence curve over M = 1, 2, 4, … frames and the
//! flicker: how far each frame's image lies from the frame average.
//!
//! A pixel sees each patch through a run of samples with neighbouring offsets,
//! so the approximation sums their matrices from running sums ([`Truth::render`]):
//! its cost grows with the number of patches a pixel's samples cross, not with
//! N·M.

use crate::Choice;
use crate::colour::colorimetry::Colorimetry;
use crate::colour::grid::VisibleGrid;
use crate::colour::matrix::Mat3;
use crate::colour::observer::Cmf;
use crate::colour::spectra;
use crate::colour::working_space::ColourSpace;
use crate::config::Config;
use crate::error::Error;
use crate::interleave::{Interleave, Pattern};
use crate::judge::difference::{ciede2000, lab};
use crate::judge::taa::{Model as TaaModel, Settled, TaaOptions};
use crate::methods::{Diagonal, Method, MethodKind, Spectral};
use crate::optics::dispersion::ReferenceLines;
use crate::optics::materials::Material;
use crate::sampling::Mode;
use crate::table::{Frames, Table};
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
    /// Summarise non-negative values stored as f32 (not empty), as [`Stats::of`]
    /// would, without sorting a copy: the mean is summed in f64 and the p99
    /// found by counting over the values' bit patterns.
    pub fn of_f32(values: &[f32]) -> Stats {
        let n = values.len();
        let mean = values.iter().map(|&v| f64::from(v)).sum::<f64>() / n as f64;
        let rank = ((0.99 * n as f64).ceil() as usize).clamp(1, n) - 1;
        let max = values.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        Stats {
            mean,
            p99: f64::from(nth_non_negative(values, rank)),
            max: f64::from(max),
        }
    }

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

/// The `rank`-th smallest (from 0) of non-negative, non-NaN `values`.
///
/// The bit patterns of non-negative floats sort as their values, so two passes
/// that count the upper and then the lower 16 bits find it in linear time and
/// constant memory, where sorting would copy every value.
fn nth_non_negative(values: &[f32], rank: usize) -> f32 {
    let mut counts = vec![0usize; 1 << 16];
    for v in values {
        counts[(v.to_bits() >> 16) as usize] += 1;
    }
    let mut below = 0;
    let high = counts
        .iter()
        .position(|&c| {
            let found = below + c > rank;
            if !found {
                below += c;
            }
            found
        })
        .expect("rank is below the number of values");
    counts.iter_mut().for_each(|c| *c = 0);
    for v in values {
        let bits = v.to_bits();
        if (bits >> 16) as usize == high {
            counts[(bits & 0xffff) as usize] += 1;
        }
    }
    let mut seen = below;
    let low = counts
        .iter()
        .position(|&c| {
            let found = seen + c > rank;
            if !found {
                seen += c;
            }
            found
        })
        .expect("the rank lies in this bucket");
    f32::from_bits(((high as u32) << 16) | low as u32)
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
    /// Each patch's colour in the working space (what the approximation is given).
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
        Truth::sampled_in(
            scene,
            observer,
            medium,
            spread_px,
            phase,
            &ColourSpace::Srgb,
        )
    }

    /// As [`Truth::sampled_at`], for tables that act on colours of `space`: the
    /// approximation is given each patch's colour in that space, and its
    /// result is read back to XYZ from that space.
    pub fn sampled_in(
        scene: &Scene,
        observer: &Observer,
        medium: &[f64],
        spread_px: f64,
        phase: f64,
        space: &ColourSpace,
    ) -> Truth {
        let to_rgb = space.from_xyz();
        let lab = truth_xyz(scene, observer, medium, spread_px, phase)
            .into_iter()
            .map(|xyz| lab(xyz, observer.white))
            .collect();
        let patch_rgb = scene
            .patches
            .iter()
            .map(|p| to_rgb.apply(observer.xyz(&p.reflectance)))
            .collect();
        Truth {
            spread_px,
            phase,
            lab,
            patch_rgb,
            white: observer.white,
            to_xyz: space.to_xyz_exact(),
        }
    }

    /// CIELAB of a colour in the working space, against the scene's white.
    pub(super) fn lab_of_xyz(&self, xyz: [f64; 3]) -> [f64; 3] {
        lab(xyz, self.white)
    }

    /// Linear sRGB of each pixel of the frame average of `frames`:
    /// `Σ_f Σ_n K_{f,n} · c(x + s·offset_{f,n}) / M`, no clamping.
    pub fn render(&self, scene: &Scene, frames: &[Table]) -> Vec<[f64; 3]> {
        let weight = 1.0 / frames.len() as f64;
        let pooled = Pooled::new(
            frames
                .iter()
                .flat_map(|t| t.samples.iter().map(|s| (s.offset, s.matrix))),
            self.spread_px,
            weight,
        );
        (0..scene.width())
            .map(|px| pooled.apply(self, scene, px as f64 + self.phase))
            .collect()
    }

    /// CIELAB of a rendered linear-sRGB colour, against the scene's white.
    pub(super) fn lab_of(&self, rgb: [f64; 3]) -> [f64; 3] {
        // No clamp: the truth itself leaves the sRGB gamut at saturated
        // fringes, and the score compares colours, not displays.
        lab(self.to_xyz.apply(rgb), self.white)
    }

    /// Per-pixel CIEDE2000 of the frame average of `frames` against the truth.
    pub fn delta_e(&self, scene: &Scene, frames: &[Table]) -> Vec<f64> {
        self.render(scene, frames)
            .into_iter()
            .zip(&self.lab)
            .map(|(rgb, truth)| ciede2000(*truth, self.lab_of(rgb)))
            .collect()
    }

    /// Summary statistics of [`Truth::delta_e`].
    pub fn score(&self, scene: &Scene, frames: &[Table]) -> Stats {
        Stats::of(&self.delta_e(scene, frames))
    }

    /// Frame-to-frame variation of `frames`: at each pixel, the mean over the
    /// frames of the CIEDE2000 between that frame's image and the frame
    /// average; summarised over the pixels. Zero for a single frame.
    pub fn flicker(&self, scene: &Scene, frames: &[Table]) -> Stats {
        let average: Vec<[f64; 3]> = self
            .render(scene, frames)
            .into_iter()
            .map(|rgb| self.lab_of(rgb))
            .collect();
        let mut sum = vec![0.0; scene.width()];
        for table in frames {
            let pooled = Pooled::new(
                table.samples.iter().map(|s| (s.offset, s.matrix)),
                self.spread_px,
                1.0,
            );
            for (px, total) in sum.iter_mut().enumerate() {
                let rgb = pooled.apply(self, scene, px as f64 + self.phase);
                *total += ciede2000(average[px], self.lab_of(rgb));
            }
        }
        let m = frames.len() as f64;
        Stats::of(&sum.iter().map(|s| s / m).collect::<Vec<_>>())
    }
}

/// XYZ of each pixel of `scene` seen through `medium` at `spread_px`, pixel
/// `px` sampled at `px + phase`: the CIE 1931 response to the spectrum each
/// wavelength sees there.
pub(super) fn truth_xyz(
    scene: &Scene,
    observer: &Observer,
    medium: &[f64],
    spread_px: f64,
    phase: f64,
) -> Vec<[f64; 3]> {
    let shifts: Vec<f64> = medium.iter().map(|u| spread_px * u).collect();
    (0..scene.width())
        .map(|px| {
            let x = px as f64 + phase;
            let mut xyz = [0.0; 3];
            for (i, shift) in shifts.iter().enumerate() {
                let r = scene.patches[scene.patch_at(x + shift)].reflectance[i];
                for k in 0..3 {
                    xyz[k] += observer.weights[i][k] * r;
                }
            }
            xyz
        })
        .collect()
}

/// Samples of one or many frames sorted by where they look (spread × offset),
/// with running sums of their matrices. A pixel sees each patch through a run
/// of consecutive samples, so it costs a binary search per patch it crosses,
/// not a matrix product per sample.
pub(super) struct Pooled {
    /// spread × offset of each sample, ascending.
    shift: Vec<f64>,
    /// prefix[i] = Σ_{j < i} weight · K_j.
    prefix: Vec<Mat3>,
}

impl Pooled {
    pub(super) fn new(
        samples: impl Iterator<Item = (f64, Mat3)>,
        spread_px: f64,
        weight: f64,
    ) -> Pooled {
        let mut samples: Vec<(f64, Mat3)> = samples.map(|(o, m)| (spread_px * o, m)).collect();
        samples.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut prefix = Vec::with_capacity(samples.len() + 1);
        let mut running = Mat3::ZERO;
        prefix.push(running);
        for (_, m) in &samples {
            running = running + *m * weight;
            prefix.push(running);
        }
        Pooled {
            shift: samples.into_iter().map(|s| s.0).collect(),
            prefix,
        }
    }

    /// Σ weight · K_i · c(x + shift_i).
    pub(super) fn apply(&self, truth: &Truth, scene: &Scene, x: f64) -> [f64; 3] {
        let width = scene.patch_px as f64;
        let count = scene.patches.len() as i64;
        let mut rgb = [0.0; 3];
        let mut i = 0;
        while i < self.shift.len() {
            let cell = ((x + self.shift[i]) / width).floor();
            let boundary = (cell + 1.0) * width;
            let j = i + 1 + self.shift[i + 1..].partition_point(|&s| x + s < boundary);
            let patch = (cell as i64).rem_euclid(count) as usize;
            let k = self.prefix[j] - self.prefix[i];
            let part = k.apply(truth.patch_rgb[patch]);
            for c in 0..3 {
                rgb[c] += part[c];
            }
            i = j;
        }
        rgb
    }
}

/// Which spectra a scene shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SceneSet {
    /// `spectra::judging_sets`: held out from every fit.
    Judging,
    /// `spectra::training_sets`: what the spectral method's placement was fitted on.
    Training,
    /// `emitters::wide_gamut`: LEDs and
    /// lasers clipped into Rec.2020, mostly outside sRGB; held out from every fit.
    #[serde(rename = "wide-gamut")]
    WideGamut,
}

impl Choice for SceneSet {
    const ALL: &'static [SceneSet] = &[SceneSet::Judging, SceneSet::Training, SceneSet::WideGamut];

    fn name(self) -> &'static str {
        match self {
            SceneSet::Judging => "judging",
            SceneSet::Training => "training",
            SceneSet::WideGamut => "wide-gamut",
        }
    }
}

/// The standard scene of `set`, every spectrum resampled to 1 nm over 380–780 nm.
pub fn scene(set: SceneSet, patch_px: usize) -> Scene {
    let sets = match set {
        SceneSet::Judging => spectra::judging_sets(),
        SceneSet::Training => spectra::training_sets(),
        SceneSet::WideGamut => {
            let patches = crate::colour::emitters::wide_gamut()
                .into_iter()
                .map(|(name, reflectance)| Patch { name, reflectance })
                .collect();
            return Scene::from_spectra(set.name(), patches, patch_px);
        }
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
    /// The medium the scene is seen through.
    pub medium: &'static Material,
    /// Which spectra the scene shows.
    pub scene: SceneSet,
    /// Width of each patch, pixels.
    pub patch_px: usize,
    /// F–C spreads to score, pixels.
    pub spreads_px: Vec<f64>,
    /// Where in each pixel the scene is sampled (0.5: the centre).
    pub phase: f64,
    /// Also judge through an engine's temporal anti-aliasing.
    pub taa: Option<Taa>,
}

/// The engine model [`report`] also judges through.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Taa {
    /// The model's settings.
    #[serde(flatten)]
    pub options: TaaOptions,
    /// Which set each pixel shows.
    #[serde(serialize_with = "pattern_name")]
    pub interleave: Pattern,
}

fn pattern_name<S: serde::Serializer>(p: &Pattern, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(p.name())
}

/// One spread's figures through the engine model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TaaRow {
    /// The configuration's sets, interleaved per pixel.
    pub sets: Settled,
    /// The single table of the same N (`--frames 1`) through the same model.
    pub single: Settled,
}

impl Default for EvalOptions {
    fn default() -> Self {
        EvalOptions {
            medium: Material::find("N-BK7").expect("N-BK7 is catalogued"),
            scene: SceneSet::Judging,
            patch_px: DEFAULT_PATCH_PX,
            spreads_px: SPREADS_PX.to_vec(),
            phase: 0.5,
            taa: None,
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
    /// The per-nanometre limit of the configuration's basis and observer: one
    /// matrix per nanometre, what the spectral method tends to as N or M grows.
    pub limit: Stats,
    /// With several frames: the average of M = 1, 2, 4, … frames (each its own
    /// `--frames M` sequence, the requested M last).
    pub convergence: Vec<Point>,
    /// With several frames: how far each frame's image lies from the frame
    /// average ([`Truth::flicker`]).
    pub flicker: Option<Stats>,
    /// With `--taa`: the figures through the engine model.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub taa: Option<TaaRow>,
}

/// One point of a convergence curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Point {
    /// Number of frames M.
    pub frames: usize,
    /// Scores of the M-frame average.
    pub stats: Stats,
}

/// The frame counts of a convergence curve up to `frames`: 1, 2, 4, … and
/// `frames` itself.
pub fn curve_frames(frames: usize) -> Vec<usize> {
    let mut out: Vec<usize> = std::iter::successors(Some(1usize), |m| m.checked_mul(2))
        .take_while(|&m| m < frames)
        .collect();
    out.push(frames.max(1));
    out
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
    /// The working space the tables act on and the scene's colours are given in.
    pub colour_space: ColourSpace,
    /// One row per spread.
    pub rows: Vec<Row>,
    /// With `--taa`: the engine model's settings.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub taa: Option<Taa>,
}

/// The diagonal configurations `config` is compared with: every mode that
/// supports its N, with the reference tool's default range and observer,
/// otherwise (offsets, reference line) as `config`.
pub fn diagonal_candidates(config: &Config) -> Vec<Config> {
    candidate_modes(config)
        .iter()
        .map(|&mode| Config {
            method: Method::Diagonal(Diagonal {
                mode,
                ..Diagonal::default()
            }),
            cmf: MethodKind::Diagonal.default_cmf(),
            ..config.clone()
        })
        .collect()
}

/// The modes of [`diagonal_candidates`], in its order.
fn candidate_modes(config: &Config) -> &'static [Mode] {
    if (3..=4).contains(&config.samples) {
        &[Mode::Fraunhofer, Mode::Gaussian, Mode::Linear]
    } else {
        &[Mode::Gaussian, Mode::Linear]
    }
}

/// Score `config` on the scene of `options`, beside the diagonal method's best
/// mode and the per-nanometre limit; with several frames also the convergence
/// curve and the flicker.
pub fn report(config: &Config, options: &EvalOptions) -> Result<Report, Error> {
    report_with_progress(config, options, &|_| {})
}

/// The units of work [`report_with_progress`] reports for `config`: per
/// spread, one per diagonal candidate and one per frame of `config`.
pub fn work_units(config: &Config, options: &EvalOptions) -> u64 {
    let taa = if options.taa.is_some() { 2 } else { 0 };
    let per_spread = diagonal_candidates(config).len() + config.method.frames() + taa;
    (options.spreads_px.len() * per_spread) as u64
}

/// [`report`], calling `progress` with each batch of finished work units
/// (they add up to [`work_units`]), for a front end's progress bar.
pub fn report_with_progress(
    config: &Config,
    options: &EvalOptions,
    progress: &dyn Fn(u64),
) -> Result<Report, Error> {
    let frames = crate::generate_frames(config)?;
    let medium = options.medium;
    let candidates: Vec<(Mode, Table)> = candidate_modes(config)
        .iter()
        .zip(diagonal_candidates(config))
        .map(|(&mode, c)| crate::generate(&c).map(|t| (mode, t)))
        .collect::<Result<_, _>>()?;
    let limit = crate::methods::spectral::per_nanometre(&Config {
        cmf: match config.method {
            Method::Spectral(_) => config.cmf,
            Method::Diagonal(_) => MethodKind::Spectral.default_cmf(),
        },
        ..config.clone()
    })?;
    // The shorter sequences of the curve; the requested one is `frames`.
    let shorter: Vec<Frames> = if let Method::Spectral(spectral) = config.method {
        curve_frames(spectral.frames)
            .into_iter()
            .filter(|&m| m < spectral.frames)
            .map(|m| {
                crate::generate_frames(&Config {
                    method: Method::Spectral(Spectral {
                        frames: m,
                        ..spectral
                    }),
                    ..config.clone()
                })
            })
            .collect::<Result<_, _>>()?
    } else {
        Vec::new()
    };
    // The single table of the same N, for the engine model's comparison.
    let single = match (options.taa, config.method) {
        (Some(_), Method::Spectral(spectral)) if spectral.frames > 1 => {
            Some(crate::generate(&Config {
                method: Method::Spectral(Spectral {
                    frames: 1,
                    ..spectral
                }),
                ..config.clone()
            })?)
        }
        _ => None,
    };
    let scene = scene(options.scene, options.patch_px);
    let observer = Observer::default();
    let offsets = medium_offsets(medium, &config.reference_line.lines());
    let rows = options
        .spreads_px
        .iter()
        .map(|&spread_px| {
            let truth = Truth::sampled_in(
                &scene,
                &observer,
                &offsets,
                spread_px,
                options.phase,
                &config.colour_space,
            );
            let (mode, best) = candidates
                .iter()
                .map(|(mode, t)| {
                    let stats = truth.score(&scene, std::slice::from_ref(t));
                    progress(1);
                    (*mode, stats)
                })
                .min_by(|a, b| a.1.mean.total_cmp(&b.1.mean))
                .expect("there is always a candidate mode");
            let stats = truth.score(&scene, &frames);
            let (convergence, flicker) = if config.method.frames() > 1 {
                let mut curve: Vec<Point> = shorter
                    .iter()
                    .map(|f| Point {
                        frames: f.len(),
                        stats: truth.score(&scene, f),
                    })
                    .collect();
                curve.push(Point {
                    frames: frames.len(),
                    stats,
                });
                (curve, Some(truth.flicker(&scene, &frames)))
            } else {
                (Vec::new(), None)
            };
            progress(frames.len() as u64);
            let taa = options.taa.map(|taa| {
                let model = TaaModel::new(&scene, &observer, &offsets, &truth, taa.options);
                let tile = Interleave::pattern(taa.interleave, frames.len());
                let sets = model.settle(&frames, &tile);
                progress(1);
                let single = match &single {
                    Some(table) => model.settle(std::slice::from_ref(table), &tile),
                    None => sets,
                };
                progress(1);
                TaaRow { sets, single }
            });
            Row {
                taa,
                spread_px,
                config: stats,
                diagonal_best: best,
                diagonal_best_mode: mode.name(),
                limit: truth.score(&scene, std::slice::from_ref(&limit)),
                convergence,
                flicker,
            }
        })
        .collect();
    Ok(Report {
        scene: options.scene.name(),
        patches: scene.patches.len(),
        patch_px: scene.patch_px,
        medium: medium.name,
        colour_space: config.colour_space,
        rows,
        taa: options.taa,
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

    #[test]
    fn f32_stats_match_the_sorted_ones() {
        // Zeros, ties, values across many binary exponents, and a large count.
        let values: Vec<f32> = (0..20_011u32)
            .map(|i| match i % 7 {
                0 => 0.0,
                1 => 2.5,
                _ => ((i.wrapping_mul(2_654_435_761) >> 8) as f32 / 1e5).powi(2),
            })
            .collect();
        let wide: Vec<f64> = values.iter().map(|&v| f64::from(v)).collect();
        for n in [1, 2, 3, 99, 100, 101, 1000, values.len()] {
            let (narrow, exact) = (Stats::of_f32(&values[..n]), Stats::of(&wide[..n]));
            assert_eq!(narrow.p99, exact.p99, "{n}");
            assert_eq!(narrow.max, exact.max, "{n}");
            assert!(
                (narrow.mean - exact.mean).abs() <= 1e-12 * exact.mean.max(1.0),
                "{n}"
            );
        }
    }
}
