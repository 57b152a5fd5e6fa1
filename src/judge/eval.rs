//! `specgen eval`: how close a table comes to a dense spectral render.
//!
//! The scene is a 1-D strip of measured reflectance spectra under D65, with
//! sharp edges between them and against white and black, repeated
//! periodically. It is seen through a medium that displaces wavelength λ by
//! `s·u(λ)` pixels, u(λ) = (n(λ) − n_ref)/(n_F − n_C) of a real glass, s the F–C
//! spread in pixels.
//!
//! The truth and the shader model it is compared with are in `src/judge/truth.rs`,
//! the scene in `src/judge/scene.rs` (for the research crate, in
//! `specgen::judge::experimental`).
//!
//! Both become CIELAB (D65) against the scene's white, the approximation read
//! back from the working space to XYZ; the score is CIEDE2000.
//! Beside it the report gives the per-nanometre limit of the configuration's
//! basis (one matrix per nm, what the spectral method tends to) and, for a
//! temporal sequence, the convergence curve over M = 1, 2, 4, … frames and the
//! flicker: how far each frame's image lies from the frame average.
//!

use crate::Choice;
use crate::colour::working_space::ColourSpace;
use crate::config::Config;
use crate::error::Error;
use crate::interleave::{Interleave, Pattern};

use crate::judge::scene::{DEFAULT_PATCH_PX, Scene, SceneSet, medium_offsets};
use crate::judge::stats::Stats;
use crate::judge::taa::{FILAMENT_IOR_JITTER, Model as TaaModel, Settled, TaaOptions};
use crate::judge::truth::{Observer, Truth};
use crate::methods::{Diagonal, Method, MethodKind, Spectral};
use crate::optics::materials::Material;
use crate::sampling::Mode;
use crate::table::{Frames, Table};
use serde::Serialize;

/// The basis whose per-nanometre limit [`report`] reports: the spectral
/// method's own, for the diagonal method the default in its working space.
pub use crate::methods::spectral::response::basis_of as limit_basis;

/// The F–C spreads `specgen eval` reports, pixels.
pub const SPREADS_PX: [f64; 3] = [2.0, 8.0, 32.0];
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
    /// The baseline to beat: that single table with Filament's per-pixel IOR
    /// jitter ([`FILAMENT_IOR_JITTER`]) through the same model.
    pub filament: Settled,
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
    /// average (`Truth::flicker`).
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
            cmf: None,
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
    let taa = if options.taa.is_some() { 3 } else { 0 };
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
    let limit = crate::methods::spectral::frames::per_nanometre(&Config {
        cmf: Some(match config.method {
            Method::Spectral(_) => config.cmf(),
            Method::Diagonal(_) => MethodKind::Spectral.default_cmf(),
        }),
        ..config.clone()
    })?;
    let (shorter, single) = match config.method {
        Method::Spectral(spectral) => {
            // The shorter sequences of the curve; the requested one is `frames`.
            let shorter = curve_frames(spectral.frames)
                .into_iter()
                .filter(|&m| m < spectral.frames)
                .map(|m| crate::generate_frames(&with_frames(config, spectral, m)))
                .collect::<Result<_, _>>()?;
            // The single table of the same N, for the engine model's comparison.
            let single = match options.taa {
                Some(_) if spectral.frames > 1 => {
                    Some(crate::generate(&with_frames(config, spectral, 1))?)
                }
                _ => None,
            };
            (shorter, single)
        }
        Method::Diagonal(_) => (Vec::new(), None),
    };
    let scene = Scene::standard(options.scene, options.patch_px);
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
            let (convergence, flicker) = if frames.len() > 1 {
                let mut curve = convergence(&truth, &scene, &shorter);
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
                let judge = TaaJudge {
                    scene: &scene,
                    observer: &observer,
                    offsets: &offsets,
                    truth: &truth,
                };
                judge.row(taa, &frames, single.as_ref(), progress)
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

/// `config` with its spectral sequence cut to `frames` sets.
fn with_frames(config: &Config, spectral: Spectral, frames: usize) -> Config {
    Config {
        method: Method::Spectral(Spectral { frames, ..spectral }),
        ..config.clone()
    }
}

/// The convergence curve's points for the sequences shorter than the one judged.
fn convergence(truth: &Truth, scene: &Scene, shorter: &[Frames]) -> Vec<Point> {
    shorter
        .iter()
        .map(|f| Point {
            frames: f.len(),
            stats: truth.score(scene, f),
        })
        .collect()
}

/// What the engine model is run over at one spread.
struct TaaJudge<'a> {
    scene: &'a Scene,
    observer: &'a Observer,
    offsets: &'a [f64],
    truth: &'a Truth,
}

impl TaaJudge<'_> {
    fn model(&self, options: TaaOptions) -> TaaModel<'_> {
        TaaModel::new(self.scene, self.observer, self.offsets, self.truth, options)
    }

    /// The sets, the single table of the same N and the baseline with
    /// Filament's IOR jitter, each settled through the model.
    fn row(
        &self,
        taa: Taa,
        frames: &[Table],
        single: Option<&Table>,
        progress: &dyn Fn(u64),
    ) -> TaaRow {
        let model = self.model(taa.options);
        let tile = Interleave::pattern(taa.interleave, frames.len());
        let sets = model.settle(frames, &tile);
        progress(1);
        let one = single.map_or(&frames[..1], std::slice::from_ref);
        let single = match single {
            Some(table) => model.settle(std::slice::from_ref(table), &tile),
            None => sets,
        };
        progress(1);
        let filament = self
            .model(TaaOptions {
                ior_jitter: FILAMENT_IOR_JITTER,
                ..taa.options
            })
            .settle(one, &tile);
        progress(1);
        TaaRow {
            sets,
            single,
            filament,
        }
    }
}
