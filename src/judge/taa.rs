//! `specgen eval --taa`: a temporal sequence judged through an engine's
//! temporal anti-aliasing instead of a box average of its frames.
//!
//! Engines (Filament, Unreal, three.js's TRAA) keep an exponential history
//! `h ← mix(rectify(h), current, α)`, the history rectified against the
//! current frame's 3×3 neighbourhood. The model runs that on the judging
//! scene made 2-D: its strip repeated down an endless screen, periodic in
//! x (the strip's period) and in y (the set tile's, [`Interleave`]), so that
//! every pixel has a full neighbourhood; one period is computed, wrapped. Pixel (x, y) of frame f shows set
//! `(f + offset(x, y)) mod M`.
//!
//! - Rectification: none; a min/max clamp of each YCoCg channel to the
//!   neighbourhood's range; or variance clipping (Salvi 2016): the history
//!   is moved toward the neighbourhood mean μ until it lies within μ ± γσ in
//!   YCoCg.
//! - Jitter: the scene is sampled at the Halton(2, 3) sequence's first 16
//!   points around the pixel centre, one a frame. A strip does not change
//!   down a column, so only the horizontal (base 2) coordinate moves the
//!   image; the reference is then the truth averaged in XYZ over the 16
//!   positions, what a perfect renderer's jittered frames average to.
//! - Settled figures: after a warm-up of [`TaaOptions::warmup`] frames, each
//!   pixel's CIEDE2000 against the reference is averaged over one period of
//!   the sequence ([`TaaOptions::window`]), as is the CIEDE2000 between consecutive
//!   outputs (the flicker); mean, p99 and max are over the pixels.

use super::difference::ciede2000;
use super::preview::render::rows_mut;
use crate::choice::choice;
use crate::colour::value::{Lab, Rgb, Xyz};
use crate::interleave::Interleave;
use crate::judge::scene::Scene;
use crate::judge::stats::Stats;
use crate::judge::truth::{Observer, ShaderRuns, Truth, truth_xyz};
use crate::sampling::{ign::ign_frame, radical_inverse::halton};
use crate::table::Table;
#[cfg(feature = "parallel")]
use rayon::prelude::*;
use serde::Serialize;

choice! {
    /// How the history is rectified against the current frame's neighbourhood.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum Rectify {
        /// Not at all: a plain exponential moving average.
        None = "none",
        /// Each YCoCg channel clamped to the neighbourhood's minimum and maximum.
        Clamp = "clamp",
        /// Clipped toward the neighbourhood mean into μ ± γσ in YCoCg.
        Variance = "variance",
    }
}

/// The IOR jitter of Filament's screen-space refraction, in units of
/// n_F − n_C: the baseline a temporal sequence has to beat.
pub const FILAMENT_IOR_JITTER: f64 = 0.35;

/// Rows the per-pixel IOR noise is modelled over (wrapped like the tile).
const NOISE_ROWS: usize = 16;

/// Frames of the sub-pixel jitter sequence.
pub const JITTER_FRAMES: usize = 16;

/// The engine model's settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TaaOptions {
    /// Weight of the current frame, α (0 < α ≤ 1).
    pub alpha: f64,
    /// How the history is rectified.
    pub rectify: Rectify,
    /// Width of the variance box in standard deviations, γ.
    pub gamma: f64,
    /// Whether the scene is sampled at Halton(2, 3) sub-pixel positions.
    pub jitter: bool,
    /// Filament's per-pixel IOR jitter, in units of n_F − n_C: each frame,
    /// every sample of pixel (x, y) refracts with its offset moved by
    /// (IGN(x, y, frame) − ½)·`ior_jitter` (interleaved gradient noise
    /// animated over frames). 0 for none.
    pub ior_jitter: f64,
    /// Frames run before any is scored.
    pub warmup: usize,
}

/// Longest scoring window, frames.
pub const MAX_WINDOW: usize = 256;

impl TaaOptions {
    /// Frames scored after the warm-up for `sets` sets: one period of the
    /// sequence, lcm(M, 16) frames (16 covers the jitter's cycle), at most
    /// [`MAX_WINDOW`]. Over a whole period the settled history repeats, so
    /// the figures are those of every later frame too.
    pub fn window(&self, sets: usize) -> usize {
        let gcd = |mut a: usize, mut b: usize| {
            while b != 0 {
                (a, b) = (b, a % b);
            }
            a
        };
        let sets = sets.max(1);
        (sets / gcd(sets, JITTER_FRAMES) * JITTER_FRAMES).min(MAX_WINDOW)
    }
}

impl Default for TaaOptions {
    /// Filament's defaults, near Unreal's: α = 0.1, variance clipping with
    /// γ = 1; 0.9^256 leaves 2·10⁻¹² of the first frame in the history.
    fn default() -> Self {
        TaaOptions {
            alpha: 0.1,
            rectify: Rectify::Variance,
            gamma: 1.0,
            jitter: false,
            ior_jitter: 0.0,
            warmup: 256,
        }
    }
}

/// What the model settles to.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Settled {
    /// Frames scored after the warm-up ([`TaaOptions::window`]).
    pub window: usize,
    /// Each pixel's CIEDE2000 against the reference, averaged over the window.
    pub error: Stats,
    /// Each pixel's CIEDE2000 between consecutive outputs, averaged over the window.
    pub flicker: Stats,
}

// `pub` for `specgen::judge::experimental` (feature `research`); without it the
// model is the judge's own.
#[cfg_attr(not(feature = "research"), allow(unreachable_pub))]
/// The scene, its reference and the sample positions of one spread.
#[derive(Debug, Clone)]
pub struct Model<'a> {
    scene: &'a Scene,
    truth: &'a Truth,
    options: TaaOptions,
    /// Where in the pixel frame f samples: `phases[f mod len]`.
    phases: Vec<f64>,
    /// CIELAB of each column's reference.
    reference: Vec<Lab>,
}

/// Above this many cached colours (16 bytes… 24 bytes each) the frames'
/// colours are computed frame by frame instead.
const CACHE_LIMIT: usize = 1 << 24;

#[cfg_attr(not(feature = "research"), allow(unreachable_pub))]
impl<'a> Model<'a> {
    /// The model of `truth`'s scene and spread (`medium` as the truth was
    /// built with), sampled at `truth.phase` or around it with jitter.
    pub fn new(
        scene: &'a Scene,
        observer: &Observer,
        medium: &[f64],
        truth: &'a Truth,
        options: TaaOptions,
    ) -> Model<'a> {
        let (phases, reference) = if options.jitter {
            let phases: Vec<f64> = (1..=JITTER_FRAMES)
                .map(|i| truth.phase + halton(i, 2) - 0.5)
                .collect();
            let mut sum = vec![Xyz::default(); scene.width()];
            for &phase in &phases {
                for (s, xyz) in
                    sum.iter_mut()
                        .zip(truth_xyz(scene, observer, medium, truth.spread_px, phase))
                {
                    *s += Xyz(xyz.0.map(|v| v / JITTER_FRAMES as f64));
                }
            }
            let reference = sum.into_iter().map(|xyz| truth.lab_of_xyz(xyz)).collect();
            (phases, reference)
        } else {
            (vec![truth.phase], truth.lab.clone())
        };
        Model {
            scene,
            truth,
            options,
            phases,
            reference,
        }
    }

    /// Rows of the 2-D scene for `tile` and `sets` sets: one period of the
    /// tile, wrapped, which is the tile repeated down an endless screen (one
    /// row when every row is the same: a single table, or a whole-screen
    /// rule); with IOR jitter at least 16, the rows the noise is modelled over.
    pub fn rows(&self, tile: &Interleave, sets: usize) -> usize {
        let rows = if sets == 1 || tile.is_screen() {
            1
        } else {
            tile.height
        };
        if self.options.ior_jitter != 0.0 {
            rows.max(NOISE_ROWS)
        } else {
            rows
        }
    }

    /// Run `frames` (set s at index s) interleaved by `tile` for `count`
    /// frames, calling `each(frame, output)` with every frame's output in
    /// the working space, row-major over [`Model::rows`] rows of the scene's
    /// width.
    pub fn run(
        &self,
        frames: &[Table],
        tile: &Interleave,
        count: usize,
        mut each: impl FnMut(usize, &[Rgb]),
    ) {
        let (width, sets) = (self.scene.width(), frames.len());
        let rows = self.rows(tile, sets);
        let shaders: Vec<ShaderRuns> = frames
            .iter()
            .map(|t| self.truth.shader(std::slice::from_ref(t)))
            .collect();
        let colour =
            |set: usize, phase: f64, x: usize| self.truth.shade(&shaders[set], x as f64 + phase);
        let ior_jitter = self.options.ior_jitter * self.truth.spread_px;
        let cached = ior_jitter == 0.0 && self.phases.len() * sets * width <= CACHE_LIMIT;
        // cache[(phase · sets + set) · width + x]
        let cache: Vec<Rgb> = if cached {
            let mut cache = vec![Rgb::default(); self.phases.len() * sets * width];
            rows_mut(&mut cache, width)
                .enumerate()
                .for_each(|(i, row)| {
                    let phase = self.phases[i / sets];
                    for (x, c) in row.iter_mut().enumerate() {
                        *c = colour(i % sets, phase, x);
                    }
                });
            cache
        } else {
            Vec::new()
        };
        // Each offset below M, so that a set is one conditional subtraction.
        let offsets: Vec<usize> = tile.offsets.iter().map(|&o| o as usize % sets).collect();
        let mut current = vec![Rgb::default(); rows * width];
        let mut history = History::new(width, rows, self.options);
        for f in 0..count {
            let (p, shift) = (f % self.phases.len(), f % sets);
            rows_mut(&mut current, width)
                .enumerate()
                .for_each(|(y, row)| {
                    let line = &offsets[(y % tile.height) * tile.width..][..tile.width];
                    let mut column = 0;
                    for (x, c) in row.iter_mut().enumerate() {
                        let mut set = shift + line[column];
                        if set >= sets {
                            set -= sets;
                        }
                        column += 1;
                        if column == tile.width {
                            column = 0;
                        }
                        *c = if cached {
                            cache[(p * sets + set) * width + x]
                        } else if ior_jitter != 0.0 {
                            let moved = (ign_frame(x, y, f) - 0.5) * ior_jitter;
                            colour(set, self.phases[p] + moved, x)
                        } else {
                            colour(set, self.phases[p], x)
                        };
                    }
                });
            history.push(&current);
            each(f, history.colours());
        }
    }

    /// The settled error and flicker of `frames` interleaved by `tile`.
    pub fn settle(&self, frames: &[Table], tile: &Interleave) -> Settled {
        let (width, rows) = (self.scene.width(), self.rows(tile, frames.len()));
        let warmup = self.options.warmup.max(1);
        let window = self.options.window(frames.len());
        let mut error = vec![0.0; rows * width];
        let mut flicker = vec![0.0; rows * width];
        let mut previous = vec![Lab::default(); rows * width];
        let mut lab = vec![Lab::default(); rows * width];
        self.run(frames, tile, warmup + window, |f, output| {
            if f + 1 < warmup {
                return;
            }
            rows_mut(&mut lab, width).enumerate().for_each(|(y, row)| {
                for (x, l) in row.iter_mut().enumerate() {
                    *l = self.truth.lab_of(output[y * width + x]);
                }
            });
            if f >= warmup {
                let (lab, previous) = (&lab, &previous);
                let per_pixel = |(y, (e, d)): (usize, (&mut [f64], &mut [f64]))| {
                    for x in 0..width {
                        let i = y * width + x;
                        e[x] += ciede2000(self.reference[x], lab[i]) / window as f64;
                        d[x] += ciede2000(previous[i], lab[i]) / window as f64;
                    }
                };
                zip_rows(&mut error, &mut flicker, width, per_pixel);
            }
            std::mem::swap(&mut previous, &mut lab);
        });
        Settled {
            window,
            error: Stats::of(&error),
            flicker: Stats::of(&flicker),
        }
    }
}

/// An engine's history over a picture, one frame at a time: each
/// [`History::push`] is `h ← mix(rectify(h), current, α)`, rectified against
/// the current frame's 3×3 neighbourhood in YCoCg, the picture wrapped at its
/// edges (the first frame starts the history as itself). `Model::run` runs
/// it on the judging scene; the playground runs it on its own pictures.
#[derive(Debug, Clone)]
pub struct History {
    options: TaaOptions,
    width: usize,
    started: bool,
    colours: Vec<Rgb>,
    /// The current frame in YCoCg, where rectification works.
    ycocg: Vec<[f64; 3]>,
    boxes: Vec<Moments>,
    next: Vec<Rgb>,
}

impl History {
    /// An empty history of `rows` rows `width` wide (both at least 1).
    pub fn new(width: usize, rows: usize, options: TaaOptions) -> History {
        let len = width * rows;
        History {
            options,
            width,
            started: false,
            colours: vec![Rgb::default(); len],
            ycocg: vec![[0.0; 3]; len],
            boxes: match options.rectify {
                Rectify::None => Vec::new(),
                _ => vec![[[0.0; 3]; 2]; len],
            },
            next: vec![Rgb::default(); len],
        }
    }

    /// Take frame `current` (row-major, the history's size, in the working
    /// space) into the history.
    pub fn push(&mut self, current: &[Rgb]) {
        assert_eq!(
            current.len(),
            self.colours.len(),
            "a frame of the history's size"
        );
        let (width, options) = (self.width, self.options);
        if !self.started {
            self.colours.copy_from_slice(current);
            self.started = true;
        }
        if options.rectify != Rectify::None {
            for (o, c) in self.ycocg.iter_mut().zip(current) {
                *o = to_ycocg(*c);
            }
            neighbourhoods(&self.ycocg, width, options.rectify, &mut self.boxes);
        }
        let (boxes, before) = (&self.boxes, &self.colours);
        let alpha = options.alpha;
        rows_mut(&mut self.next, width)
            .enumerate()
            .for_each(|(y, row)| {
                for (x, out) in row.iter_mut().enumerate() {
                    let i = y * width + x;
                    let h = match options.rectify {
                        Rectify::None => before[i],
                        rectify => from_ycocg(rectified(
                            to_ycocg(before[i]),
                            &boxes[i],
                            rectify,
                            options.gamma,
                        )),
                    };
                    *out = h * (1.0 - alpha) + current[i] * alpha;
                }
            });
        std::mem::swap(&mut self.colours, &mut self.next);
    }

    /// The history so far (zeros before the first frame).
    pub fn colours(&self) -> &[Rgb] {
        &self.colours
    }
}

/// `f((y, (row y of a, row y of b)))` for every row, on every core with the
/// `parallel` feature.
#[cfg(feature = "parallel")]
fn zip_rows(
    a: &mut [f64],
    b: &mut [f64],
    width: usize,
    f: impl Fn((usize, (&mut [f64], &mut [f64]))) + Sync + Send,
) {
    a.par_chunks_mut(width)
        .zip(b.par_chunks_mut(width))
        .enumerate()
        .for_each(f);
}

/// `f((y, (row y of a, row y of b)))` for every row, one after the other.
#[cfg(not(feature = "parallel"))]
fn zip_rows(
    a: &mut [f64],
    b: &mut [f64],
    width: usize,
    f: impl Fn((usize, (&mut [f64], &mut [f64]))),
) {
    a.chunks_mut(width)
        .zip(b.chunks_mut(width))
        .enumerate()
        .for_each(f);
}

/// YCoCg is neither XYZ nor a working space's RGB: the channels rectification
/// bounds, kept as bare numbers inside the model.
fn to_ycocg(Rgb([r, g, b]): Rgb) -> [f64; 3] {
    [
        0.25 * r + 0.5 * g + 0.25 * b,
        0.5 * r - 0.5 * b,
        -0.25 * r + 0.5 * g - 0.25 * b,
    ]
}

fn from_ycocg([y, co, cg]: [f64; 3]) -> Rgb {
    Rgb([y + co - cg, y + cg, y - co - cg])
}

/// What rectification needs of a run of pixels: per YCoCg channel the
/// minimum and maximum (clamp) or the sum and the sum of squares (variance).
type Moments = [[f64; 3]; 2];

/// The moments of `cells` for `rectify`.
fn moments(cells: impl IntoIterator<Item = [f64; 3]>, rectify: Rectify) -> Moments {
    let mut m = match rectify {
        Rectify::Clamp => [[f64::INFINITY; 3], [f64::NEG_INFINITY; 3]],
        _ => [[0.0; 3]; 2],
    };
    for c in cells {
        for k in 0..3 {
            if rectify == Rectify::Clamp {
                m[0][k] = m[0][k].min(c[k]);
                m[1][k] = m[1][k].max(c[k]);
            } else {
                m[0][k] += c[k];
                m[1][k] += c[k] * c[k];
            }
        }
    }
    m
}

/// The moments of `runs` joined (as [`moments`] of their cells together).
fn joined(runs: [Moments; 3], rectify: Rectify) -> Moments {
    let mut m = runs[0];
    for run in &runs[1..] {
        for k in 0..3 {
            if rectify == Rectify::Clamp {
                m[0][k] = m[0][k].min(run[0][k]);
                m[1][k] = m[1][k].max(run[1][k]);
            } else {
                m[0][k] += run[0][k];
                m[1][k] += run[1][k];
            }
        }
    }
    m
}

/// The index before and after `i` of `n`, wrapped.
fn around(i: usize, n: usize) -> [usize; 3] {
    [
        if i == 0 { n - 1 } else { i - 1 },
        i,
        if i + 1 == n { 0 } else { i + 1 },
    ]
}

/// Each pixel's moments over its 3×3 neighbourhood in `image` (YCoCg,
/// `width` wide, wrapped), found as the moments of three columns' runs of
/// three.
fn neighbourhoods(image: &[[f64; 3]], width: usize, rectify: Rectify, out: &mut [Moments]) {
    let rows = image.len() / width;
    let mut across = vec![[[0.0; 3]; 2]; image.len()];
    rows_mut(&mut across, width)
        .enumerate()
        .for_each(|(y, line)| {
            let row = &image[y * width..(y + 1) * width];
            for (x, m) in line.iter_mut().enumerate() {
                *m = moments(around(x, width).map(|i| row[i]), rectify);
            }
        });
    let across = &across;
    rows_mut(out, width).enumerate().for_each(|(y, line)| {
        let [up, _, down] = around(y, rows);
        for (x, m) in line.iter_mut().enumerate() {
            let at = |r: usize| across[r * width + x];
            *m = joined([at(up), at(y), at(down)], rectify);
        }
    });
}

/// The history `h` (YCoCg) rectified against a neighbourhood's moments.
fn rectified(h: [f64; 3], m: &Moments, rectify: Rectify, gamma: f64) -> [f64; 3] {
    match rectify {
        Rectify::None => h,
        Rectify::Clamp => [0, 1, 2].map(|k| h[k].clamp(m[0][k], m[1][k])),
        Rectify::Variance => {
            let mean = m[0].map(|s| s / 9.0);
            let extent = [0, 1, 2].map(|k| {
                let variance = (m[1][k] / 9.0 - mean[k] * mean[k]).max(0.0);
                gamma * variance.sqrt()
            });
            // How many extents the history lies from the mean along its
            // worst channel; beyond 1 it is pulled back along the line.
            let reach = (0..3)
                .map(|k| {
                    let d = (h[k] - mean[k]).abs();
                    if d == 0.0 { 0.0 } else { d / extent[k] }
                })
                .fold(0.0, f64::max);
            if reach > 1.0 {
                [0, 1, 2].map(|k| mean[k] + (h[k] - mean[k]) / reach)
            } else {
                h
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_history_clips_toward_the_wrapped_neighbourhood_then_mixes() {
        // A 3×3 picture: every pixel's wrapped neighbourhood is the whole picture.
        let still: Vec<Rgb> = (0..9)
            .map(|i| Rgb([0.1 * i as f64, 0.5, 0.05 * (9 - i) as f64]))
            .collect();
        let options = TaaOptions::default();
        let mut history = History::new(3, 3, options);
        history.push(&still);
        let m = moments(still.iter().map(|&c| to_ycocg(c)), Rectify::Variance);
        for (i, (&h, &c)) in history.colours().iter().zip(&still).enumerate() {
            let clipped = from_ycocg(rectified(to_ycocg(c), &m, Rectify::Variance, 1.0));
            let error = h - (clipped * 0.9 + c * 0.1);
            assert!(error.0.iter().all(|e| e.abs() < 1e-15), "pixel {i}");
        }
        // α = 1 without rectification is the current frame itself.
        let mut plain = History::new(
            3,
            3,
            TaaOptions {
                alpha: 1.0,
                rectify: Rectify::None,
                ..options
            },
        );
        plain.push(&still);
        let flat = vec![Rgb([0.25; 3]); 9];
        plain.push(&flat);
        assert_eq!(plain.colours(), &flat[..]);
    }

    #[test]
    fn ycocg_round_trips() {
        for c in [[1.0, 0.0, 0.0], [0.2, 0.7, 0.1], [-0.1, 2.0, 0.5]].map(Rgb) {
            let error = from_ycocg(to_ycocg(c)) - c;
            assert!(error.0.iter().all(|e| e.abs() < 1e-15), "{c:?}");
        }
    }

    /// A 3×3 image (wrapped: every pixel's neighbourhood is the whole image).
    fn image(values: [[f64; 3]; 9]) -> Vec<[f64; 3]> {
        values.to_vec()
    }

    #[test]
    fn the_clamp_keeps_the_history_inside_the_neighbourhood_box() {
        let img = image([
            [0.1, 0.0, 0.0],
            [0.2, 0.1, -0.1],
            [0.3, 0.0, 0.05],
            [0.4, -0.2, 0.0],
            [0.5, 0.0, 0.0],
            [0.15, 0.1, 0.1],
            [0.25, 0.0, 0.0],
            [0.35, 0.05, 0.0],
            [0.45, 0.0, -0.05],
        ]);
        for h in [
            [0.0, 0.0, 0.0],
            [1.0, 1.0, -1.0],
            [0.3, 0.05, 0.0],
            [-5.0, 0.3, 0.2],
        ] {
            let r = rectified(
                h,
                &moments(img.clone(), Rectify::Clamp),
                Rectify::Clamp,
                1.0,
            );
            for k in 0..3 {
                let (lo, hi) = img
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, u), c| {
                        (l.min(c[k]), u.max(c[k]))
                    });
                assert!(lo <= r[k] && r[k] <= hi, "{h:?} -> {r:?}");
                // Inside the box it is left alone.
                if lo <= h[k] && h[k] <= hi {
                    assert_eq!(r[k], h[k]);
                }
            }
        }
    }

    #[test]
    fn neighbourhoods_are_the_wrapped_3x3_boxes() {
        let (width, rows) = (5, 4);
        let img: Vec<[f64; 3]> = (0..width * rows)
            .map(|i| {
                let v = ((i * 7919) % 23) as f64 / 23.0;
                [v, 0.5 - v * v, (i % 3) as f64]
            })
            .collect();
        for rectify in [Rectify::Clamp, Rectify::Variance] {
            let mut got = vec![[[0.0; 3]; 2]; img.len()];
            neighbourhoods(&img, width, rectify, &mut got);
            for y in 0..rows {
                for x in 0..width {
                    let cells = (0..9).map(|j| {
                        let (dx, dy) = (j % 3 + width - 1, j / 3 + rows - 1);
                        img[(y + dy) % rows * width + (x + dx) % width]
                    });
                    let want = moments(cells, rectify);
                    let g = got[y * width + x];
                    for (a, b) in g.iter().flatten().zip(want.iter().flatten()) {
                        assert!((a - b).abs() < 1e-12, "{rectify:?} ({x}, {y})");
                    }
                }
            }
        }
    }

    #[test]
    fn variance_clipping_moves_toward_the_mean_into_the_gamma_box() {
        let mut values = [[0.0; 3]; 9];
        for (i, v) in values.iter_mut().enumerate() {
            *v = [i as f64 / 8.0, 0.1 * (i % 3) as f64, -0.05 * (i % 2) as f64];
        }
        let img = image(values);
        let mean = [0.5, 0.1, -0.05 * 4.0 / 9.0];
        for gamma in [0.5, 1.0, 2.0] {
            let far = [3.0, -1.0, 0.5];
            let r = rectified(
                far,
                &moments(img.clone(), Rectify::Variance),
                Rectify::Variance,
                gamma,
            );
            // On the segment from the mean to the history…
            let t = (r[0] - mean[0]) / (far[0] - mean[0]);
            assert!(0.0 < t && t < 1.0);
            for k in 0..3 {
                let on_line = mean[k] + t * (far[k] - mean[k]);
                assert!((r[k] - on_line).abs() < 1e-12, "{r:?}");
            }
            // …with one channel on the box's edge, none beyond it.
            let sd = |k: usize| {
                let m = img.iter().map(|c| c[k]).sum::<f64>() / 9.0;
                (img.iter().map(|c| (c[k] - m).powi(2)).sum::<f64>() / 9.0).sqrt()
            };
            let reach: Vec<f64> = (0..3)
                .map(|k| (r[k] - mean[k]).abs() / (gamma * sd(k)))
                .collect();
            assert!(reach.iter().all(|&q| q <= 1.0 + 1e-12), "{reach:?}");
            assert!(reach.iter().any(|&q| (q - 1.0).abs() < 1e-12), "{reach:?}");
        }
        // The mean itself stays.
        let r = rectified(
            mean,
            &moments(img.clone(), Rectify::Variance),
            Rectify::Variance,
            1.0,
        );
        for k in 0..3 {
            assert!((r[k] - mean[k]).abs() < 1e-15);
        }
    }

    use crate::interleave::Pattern;
    use crate::judge::scene::{SceneSet, medium_offsets};
    use crate::optics::materials::Material;
    use crate::{Config, Method, Spectral};

    /// The judging scene with 4 px patches, N-BK7 at 8 px, and `frames`
    /// sets of N = 4.
    fn setup(frames: usize) -> (Scene, Observer, Vec<f64>, Truth, Vec<Table>) {
        setup_with(frames, 4)
    }

    /// [`setup`] with patches `patch_px` wide.
    fn setup_with(
        frames: usize,
        patch_px: usize,
    ) -> (Scene, Observer, Vec<f64>, Truth, Vec<Table>) {
        let scene = Scene::standard(SceneSet::Judging, patch_px);
        let observer = Observer::default();
        let config = Config {
            material: Material::find("N-BK7").ok(),
            method: Method::Spectral(Spectral {
                frames,
                ..Spectral::default()
            }),
            ..Config::spectral(4)
        };
        let medium = medium_offsets(config.material.unwrap(), &config.reference_line.lines());
        let truth = Truth::new(&scene, &observer, &medium, 8.0);
        let tables = crate::generate_frames(&config).unwrap().into_tables();
        (scene, observer, medium, truth, tables)
    }

    fn options(alpha: f64, rectify: Rectify) -> TaaOptions {
        TaaOptions {
            alpha,
            rectify,
            ..TaaOptions::default()
        }
    }

    #[test]
    fn alpha_one_without_rectification_shows_the_current_frame_exactly() {
        let (scene, observer, medium, truth, tables) = setup(4);
        let model = Model::new(
            &scene,
            &observer,
            &medium,
            &truth,
            options(1.0, Rectify::None),
        );
        let tile = Interleave::pattern(Pattern::Ign, 4);
        let rows = model.rows(&tile, 4);
        let width = scene.width();
        let renders: Vec<Vec<Rgb>> = tables
            .iter()
            .map(|t| truth.render(&scene, std::slice::from_ref(t)))
            .collect();
        let mut sum = vec![Rgb::default(); rows * width];
        model.run(&tables, &tile, 7, |f, output| {
            for y in 0..rows {
                for x in 0..width {
                    let set = tile.set(f, x, y, 4);
                    assert_eq!(
                        output[y * width + x],
                        renders[set][x],
                        "frame {f} ({x}, {y})"
                    );
                }
            }
            if f >= 3 {
                for (s, o) in sum.iter_mut().zip(output) {
                    *s += *o * 0.25;
                }
            }
        });
        // Any four consecutive frames hold every set once at every pixel: their
        // mean is the box average eval scores.
        let average = truth.render(&scene, &tables);
        for (i, s) in sum.iter().enumerate() {
            let error = *s - average[i % width];
            assert!(error.0.iter().all(|e| e.abs() < 1e-12), "{i}: {error:?}");
        }
        // The settled error is then each frame's own, averaged.
        let settled = model.settle(&tables[..1], &tile);
        let single = truth.score(&scene, &tables[..1]);
        assert!((settled.error.mean - single.mean).abs() < 1e-9 * single.mean);
        assert!((settled.error.max - single.max).abs() < 1e-9 * single.max);
    }

    #[test]
    fn a_still_input_settles_on_itself_and_does_not_flicker() {
        // One table, nothing moving: without rectification and with the clamp
        // (whose box always holds the pixel itself) the history is the frame.
        let (scene, observer, medium, truth, tables) = setup(1);
        let box_average = truth.score(&scene, &tables);
        for rectify in [Rectify::None, Rectify::Clamp] {
            let model = Model::new(&scene, &observer, &medium, &truth, options(0.1, rectify));
            let settled = model.settle(&tables, &Interleave::screen());
            let e = settled.error;
            assert!(
                (e.mean - box_average.mean).abs() < 1e-9,
                "{rectify:?}: {e:?}"
            );
            assert!((e.p99 - box_average.p99).abs() < 1e-9, "{rectify:?}: {e:?}");
            assert!(
                settled.flicker.max < 1e-9,
                "{rectify:?}: {:?}",
                settled.flicker
            );
        }
    }

    #[test]
    fn the_history_is_the_exponential_average_of_the_frames() {
        // Two sets switched over the whole screen, no rectification: the
        // history after set a (with b before it) settles on
        // (a + (1 − α)·b) / (2 − α).
        let (scene, observer, medium, truth, tables) = setup(2);
        let alpha = 0.25;
        let model = Model::new(
            &scene,
            &observer,
            &medium,
            &truth,
            options(alpha, Rectify::None),
        );
        let renders: Vec<Vec<Rgb>> = tables
            .iter()
            .map(|t| truth.render(&scene, std::slice::from_ref(t)))
            .collect();
        let width = scene.width();
        let mut checked = 0;
        model.run(&tables, &Interleave::screen(), 200, |f, output| {
            if f < 190 {
                return;
            }
            let (a, b) = (&renders[f % 2], &renders[(f + 1) % 2]);
            for x in 0..width {
                let want = (a[x] + b[x] * (1.0 - alpha)) * (1.0 / (2.0 - alpha));
                let error = output[x] - want;
                assert!(error.0.iter().all(|e| e.abs() < 1e-12), "frame {f}, x {x}");
            }
            checked += 1;
        });
        assert_eq!(checked, 10);
    }

    #[test]
    fn whole_screen_sets_lose_to_per_pixel_ones_under_variance_clipping() {
        // What the tile is for: every pixel of a neighbourhood switching
        // together puts the settled colour outside the current box.
        let (scene, observer, medium, truth, tables) = setup(4);
        let model = Model::new(&scene, &observer, &medium, &truth, TaaOptions::default());
        let screen = model.settle(&tables, &Interleave::screen());
        let ign = model.settle(&tables, &Interleave::pattern(Pattern::Ign, 4));
        assert!(ign.error.mean < screen.error.mean, "{ign:?} {screen:?}");
        assert!(ign.flicker.mean < screen.flicker.mean, "{ign:?} {screen:?}");
    }

    #[test]
    fn jitter_scores_against_the_truth_averaged_over_its_positions() {
        let (scene, observer, medium, truth, tables) = setup_with(1, 32);
        let jittered = TaaOptions {
            jitter: true,
            ..TaaOptions::default()
        };
        let model = Model::new(&scene, &observer, &medium, &truth, jittered);
        assert_eq!(model.phases.len(), JITTER_FRAMES);
        // The positions are the pixel centre plus Halton(2) − ½: j/16 for
        // j = 1 … 15 and 1/32, all distinct, all inside the pixel.
        let mut sorted = model.phases.clone();
        sorted.sort_by(f64::total_cmp);
        let mut want: Vec<f64> = (1..16).map(|j| j as f64 / 16.0).collect();
        want.insert(0, 1.0 / 32.0);
        assert_eq!(sorted, want);
        // Away from edges the averaged reference is the truth itself; near
        // them it is not.
        let close = model
            .reference
            .iter()
            .zip(&truth.lab)
            .filter(|(a, b)| ciede2000(**a, **b) < 1e-9)
            .count();
        assert!(
            close > scene.width() / 4 && close < scene.width(),
            "{close}"
        );
        let settled = model.settle(&tables, &Interleave::screen());
        assert!(settled.flicker.mean > 0.0);
    }
}
