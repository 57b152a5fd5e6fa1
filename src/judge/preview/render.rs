//! Rendering a picture: the spectral truth and the approximation as prefix sums
//! over runs of wavelengths (or samples) that land in one region, and their
//! CIEDE2000 pixel by pixel.

use super::scene::{Layout, Picture};
use crate::colour::matrix::Mat3;
use crate::colour::working_space::ColourSpace;
use crate::judge::difference::{ciede2000, lab};

use crate::judge::truth::Observer;
use crate::table::Table;
#[cfg(feature = "parallel")]
use rayon::prelude::*;
use std::ops::Range;

/// The rows of an image buffer, on every core with the `parallel` feature.
#[cfg(feature = "parallel")]
pub(crate) fn rows_mut<T: Send>(buf: &mut [T], width: usize) -> rayon::slice::ChunksMut<'_, T> {
    buf.par_chunks_mut(width)
}

/// The rows of an image buffer, one after the other.
#[cfg(not(feature = "parallel"))]
pub(crate) fn rows_mut<T>(buf: &mut [T], width: usize) -> std::slice::ChunksMut<'_, T> {
    buf.chunks_mut(width)
}

/// One value per pixel, row by row.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// Row-major pixels.
    pub pixels: Vec<[f64; 3]>,
}

impl Image {
    /// The pixel at (x, y).
    pub fn at(&self, x: usize, y: usize) -> [f64; 3] {
        self.pixels[y * self.width + x]
    }
}

/// A weighted sum over samples sorted by their displacement coefficient, split
/// into runs that each see one palette entry.
trait Runs: Sync {
    /// The whole sum for a pixel that sees `patch` with every sample.
    fn total(&self, patch: usize) -> [f64; 3];
    /// Samples `from..to` seeing `patch`.
    fn run(&self, patch: usize, from: usize, to: usize) -> [f64; 3];
}

/// Σ over samples j of the contribution of what sample j sees at `x + s·coeff[j]`;
/// `coeff` ascending.
fn integrate(runs: &impl Runs, coeff: &[f64], layout: &Layout, x: f64, s: f64) -> [f64; 3] {
    let m = coeff.len();
    let at = |i: usize| x + s * coeff[i];
    let (mut k, mut base) = layout.locate(at(0));
    let mut right = base + layout.edges[k + 1];
    if at(m - 1) < right {
        return runs.total(layout.patches[k]);
    }
    let mut out = [0.0; 3];
    let mut j = 0;
    loop {
        // Runs are short where regions are narrow: gallop from j, then bisect.
        // Sample j is the region's own, so every step makes progress.
        let (mut lo, mut step) = (j + 1, 1);
        let hi = loop {
            let probe = lo + step - 1;
            if probe >= m {
                break m;
            }
            if at(probe) >= right {
                break probe;
            }
            lo = probe + 1;
            step *= 2;
        };
        let next = lo + coeff[lo..hi].partition_point(|&a| x + s * a < right);
        let part = runs.run(layout.patches[k], j, next);
        for c in 0..3 {
            out[c] += part[c];
        }
        if next == m {
            return out;
        }
        j = next;
        (k, base) = layout.advance(k, base, at(j));
        right = base + layout.edges[k + 1];
    }
}

/// The truth's runs: per palette entry, prefix sums of CMF·D65·ρ in u order.
struct TruthRuns {
    stride: usize,
    prefix: Vec<[f64; 3]>,
    totals: Vec<[f64; 3]>,
}

impl Runs for TruthRuns {
    fn total(&self, patch: usize) -> [f64; 3] {
        self.totals[patch]
    }

    fn run(&self, patch: usize, from: usize, to: usize) -> [f64; 3] {
        let (a, b) = (
            self.prefix[patch * self.stride + from],
            self.prefix[patch * self.stride + to],
        );
        [b[0] - a[0], b[1] - a[1], b[2] - a[2]]
    }
}

/// The approximation's runs: prefix sums of the frame-weighted K_n in offset order.
struct ApproxRuns {
    prefix: Vec<[[f64; 3]; 3]>,
    colours: Vec<[f64; 3]>,
    totals: Vec<[f64; 3]>,
}

impl Runs for ApproxRuns {
    fn total(&self, patch: usize) -> [f64; 3] {
        self.totals[patch]
    }

    fn run(&self, patch: usize, from: usize, to: usize) -> [f64; 3] {
        let (a, b, c) = (&self.prefix[from], &self.prefix[to], self.colours[patch]);
        let mut out = [0.0; 3];
        for r in 0..3 {
            for k in 0..3 {
                out[r] += (b[r][k] - a[r][k]) * c[k];
            }
        }
        out
    }
}

/// How an image sees a picture: `width` pixels across and as many rows as the
/// picture, pixel (x, y) looking along row y at `at(x, y)` = (the position,
/// pixels, that the reference line lands on; the F–C spread there, pixels). A
/// picture's own [`Spread`](super::Spread) is the view of its width with
/// `at(x, y) = (x + 0.5, spread at x)`.
pub struct View<'a> {
    /// Width of the image, pixels (the picture's rows repeat along it).
    pub width: usize,
    /// Where each pixel looks.
    pub at: &'a (dyn Fn(usize, usize) -> (f64, f64) + Sync),
}

/// `f` of the picture's own view: pixel (x, y) looks at x + 0.5 with the
/// picture's spread at column x.
fn with_own_view<R>(picture: &Picture, f: impl FnOnce(&View) -> R) -> R {
    let width = picture.width;
    let spreads: Vec<f64> = (0..width).map(|px| picture.spread.at(px, width)).collect();
    let at = |px: usize, _| (px as f64 + 0.5, spreads[px]);
    f(&View { width, at: &at })
}

/// Evaluate every pixel of `picture` as `view` sees it, rows in parallel,
/// reporting each finished row.
fn render(
    picture: &Picture,
    runs: &impl Runs,
    coeff: &[f64],
    view: &View,
    rows: Range<usize>,
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    let width = view.width;
    let mut pixels = vec![[0.0; 3]; width * rows.len()];
    rows_mut(&mut pixels, width)
        .enumerate()
        .for_each(|(i, row)| {
            let y = rows.start + i;
            let layout = picture.layout(y);
            for (px, out) in row.iter_mut().enumerate() {
                let (x, s) = (view.at)(px, y);
                *out = integrate(runs, coeff, layout, x, s);
            }
            progress(1);
        });
    Image {
        width,
        height: rows.len(),
        pixels,
    }
}

/// Indices of `values` sorted ascending, and the sorted values.
fn sorted(values: &[f64]) -> (Vec<usize>, Vec<f64>) {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let sorted = order.iter().map(|&i| values[i]).collect();
    (order, sorted)
}

/// The spectral truth of `picture` seen through a medium whose normalised
/// dispersion at 380, 381, …, 780 nm is `medium` ([`medium_offsets`](crate::judge::scene::medium_offsets)): CIE
/// XYZ per pixel, white at `observer.white`. `progress` hears of each row.
pub fn truth(
    picture: &Picture,
    observer: &Observer,
    medium: &[f64],
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    truth_rows(picture, observer, medium, 0..picture.height, progress)
}

/// [`truth`] with each pixel seen as `view` says rather than through the
/// picture's own spread: for a glass whose shape sets where each pixel looks.
pub fn truth_through(
    picture: &Picture,
    observer: &Observer,
    medium: &[f64],
    view: &View,
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    let (runs, coeff) = truth_runs(picture, observer, medium);
    render(picture, &runs, &coeff, view, 0..picture.height, progress)
}

/// Rows `rows` of [`truth`] (the picture's own view).
pub(crate) fn truth_rows(
    picture: &Picture,
    observer: &Observer,
    medium: &[f64],
    rows: Range<usize>,
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    let (runs, coeff) = truth_runs(picture, observer, medium);
    with_own_view(picture, |view| {
        render(picture, &runs, &coeff, view, rows, progress)
    })
}

/// The truth's prefix sums over the wavelengths sorted by `medium`'s
/// dispersion, and those sorted coefficients.
fn truth_runs(picture: &Picture, observer: &Observer, medium: &[f64]) -> (TruthRuns, Vec<f64>) {
    let (order, coeff) = sorted(medium);
    let stride = order.len() + 1;
    let mut prefix = Vec::with_capacity(picture.palette.len() * stride);
    let mut totals = Vec::with_capacity(picture.palette.len());
    for patch in &picture.palette {
        let mut acc = [0.0; 3];
        prefix.push(acc);
        for &i in &order {
            let (w, r) = (observer.weights[i], patch.reflectance[i]);
            for k in 0..3 {
                acc[k] += w[k] * r;
            }
            prefix.push(acc);
        }
        // Summed in wavelength order, as `eval` does, so an undispersed pixel is
        // bit for bit the patch's colour.
        totals.push(observer.xyz(&patch.reflectance));
    }
    let runs = TruthRuns {
        stride,
        prefix,
        totals,
    };
    (runs, coeff)
}

/// The linear sRGB of each palette entry (what the approximation is given).
pub(crate) fn palette_rgb(picture: &Picture, observer: &Observer) -> Vec<[f64; 3]> {
    palette_in(picture, observer, &ColourSpace::Srgb)
}

/// Each palette entry's colour in `space` (what a table for that space is given).
pub(crate) fn palette_in(
    picture: &Picture,
    observer: &Observer,
    space: &ColourSpace,
) -> Vec<[f64; 3]> {
    let to_rgb = space.from_xyz();
    picture
        .palette
        .iter()
        .map(|p| to_rgb.apply(observer.xyz(&p.reflectance)))
        .collect()
}

/// The scene with no dispersion, in linear sRGB: what both renders start from.
pub fn input(picture: &Picture, observer: &Observer) -> Image {
    let colours = palette_rgb(picture, observer);
    let pixels = (0..picture.height)
        .flat_map(|y| (0..picture.width).map(move |x| (x, y)))
        .map(|(x, y)| colours[picture.patch_at(x, y)])
        .collect();
    Image {
        width: picture.width,
        height: picture.height,
        pixels,
    }
}

/// `Σ_n K_n · c(x + s·offset_n)` averaged over `frames` (not empty), per pixel
/// in the tables' working space (linear sRGB by default), unclamped.
pub fn approximation(
    picture: &Picture,
    observer: &Observer,
    frames: &[Table],
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    approximation_rows(picture, observer, frames, 0..picture.height, progress)
}

/// [`approximation`] with each pixel seen as `view` says (see [`truth_through`]).
pub fn approximation_through(
    picture: &Picture,
    observer: &Observer,
    frames: &[Table],
    view: &View,
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    let (runs, coeff) = approximation_runs(picture, observer, frames);
    render(picture, &runs, &coeff, view, 0..picture.height, progress)
}

/// Rows `rows` of [`approximation`] (the picture's own view).
pub(crate) fn approximation_rows(
    picture: &Picture,
    observer: &Observer,
    frames: &[Table],
    rows: Range<usize>,
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    let (runs, coeff) = approximation_runs(picture, observer, frames);
    with_own_view(picture, |view| {
        render(picture, &runs, &coeff, view, rows, progress)
    })
}

/// The approximation's prefix sums of the frame-weighted K_n in offset order,
/// and the sorted offsets.
fn approximation_runs(
    picture: &Picture,
    observer: &Observer,
    frames: &[Table],
) -> (ApproxRuns, Vec<f64>) {
    let weight = 1.0 / frames.len() as f64;
    let samples: Vec<(f64, Mat3)> = frames
        .iter()
        .flat_map(|t| t.samples.iter().map(|s| (s.offset, s.matrix)))
        .collect();
    let offsets: Vec<f64> = samples.iter().map(|s| s.0).collect();
    let (order, coeff) = sorted(&offsets);
    let mut prefix = Vec::with_capacity(order.len() + 1);
    let mut acc = [[0.0; 3]; 3];
    prefix.push(acc);
    for &i in &order {
        let m = samples[i].1.0;
        for r in 0..3 {
            for k in 0..3 {
                acc[r][k] += weight * m[r][k];
            }
        }
        prefix.push(acc);
    }
    let colours = palette_in(picture, observer, &frames[0].config.colour_space);
    // Undispersed pixels are summed frame by frame, as `eval` sums every pixel.
    let totals = colours
        .iter()
        .map(|&c| {
            let mut rgb = [0.0; 3];
            for table in frames {
                let frame = table.combine(&vec![c; table.samples.len()]);
                for k in 0..3 {
                    rgb[k] += weight * frame[k];
                }
            }
            rgb
        })
        .collect();
    let runs = ApproxRuns {
        prefix,
        colours,
        totals,
    };
    (runs, coeff)
}

/// Per-pixel CIEDE2000 of `approx` (linear sRGB) against `truth` (XYZ), both
/// relative to `white`, as `eval` scores them.
pub fn delta_e(
    truth: &Image,
    approx: &Image,
    white: [f64; 3],
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<f64> {
    delta_e_in(truth, approx, white, &ColourSpace::Srgb, progress)
}

/// [`delta_e`] of an approximation in `space`.
pub fn delta_e_in(
    truth: &Image,
    approx: &Image,
    white: [f64; 3],
    space: &ColourSpace,
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<f64> {
    let to_xyz = space.to_xyz_exact();
    let mut out = vec![0.0; truth.pixels.len()];
    rows_mut(&mut out, truth.width)
        .enumerate()
        .for_each(|(y, row)| {
            let start = y * truth.width;
            for (x, d) in row.iter_mut().enumerate() {
                let (t, a) = (truth.pixels[start + x], approx.pixels[start + x]);
                *d = ciede2000(lab(t, white), lab(to_xyz.apply(a), white));
            }
            progress(1);
        });
    out
}
