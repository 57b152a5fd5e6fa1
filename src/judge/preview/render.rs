//! Rendering a picture: the spectral truth and the approximation as prefix sums
//! over runs of wavelengths (or samples) that land in one region, and their
//! CIEDE2000 pixel by pixel.

use super::scene::Picture;
use crate::colour::value::{Rgb, Xyz};
use crate::colour::working_space::ColourSpace;
use crate::judge::difference::ciede2000;

use crate::judge::truth::{Observer, Runs, ShaderRuns, SpectralRuns};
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
    /// Row-major pixels: CIE XYZ for a truth, the tables' working-space RGB
    /// for an approximation (bare numbers, as a buffer holds them).
    pub pixels: Vec<[f64; 3]>,
}

impl Image {
    /// The pixel at (x, y).
    pub fn at(&self, x: usize, y: usize) -> [f64; 3] {
        self.pixels[y * self.width + x]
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
                *out = runs.at(layout, x, s).into();
            }
            progress(1);
        });
    Image {
        width,
        height: rows.len(),
        pixels,
    }
}

/// The spectral truth of `picture` seen through a medium whose normalised
/// dispersion at 380, 381, …, 780 nm is `medium` ([`medium_offsets`](crate::judge::medium_offsets)): CIE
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
    let runs = SpectralRuns::new(&picture.palette, observer, medium);
    render(picture, &runs, view, 0..picture.height, progress)
}

/// Rows `rows` of [`truth`] (the picture's own view).
pub(crate) fn truth_rows(
    picture: &Picture,
    observer: &Observer,
    medium: &[f64],
    rows: Range<usize>,
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    let runs = SpectralRuns::new(&picture.palette, observer, medium);
    with_own_view(picture, |view| render(picture, &runs, view, rows, progress))
}

/// The linear sRGB of each palette entry (what the approximation is given).
pub(crate) fn palette_rgb(picture: &Picture, observer: &Observer) -> Vec<Rgb> {
    palette_in(picture, observer, &ColourSpace::Srgb)
}

/// Each palette entry's colour in `space` (what a table for that space is given).
pub(crate) fn palette_in(picture: &Picture, observer: &Observer, space: &ColourSpace) -> Vec<Rgb> {
    let matrices = space.matrices();
    picture
        .palette
        .iter()
        .map(|p| matrices.rgb_of(observer.xyz(&p.reflectance)))
        .collect()
}

/// The scene with no dispersion, in linear sRGB: what both renders start from.
pub fn input(picture: &Picture, observer: &Observer) -> Image {
    let colours = palette_rgb(picture, observer);
    let pixels = (0..picture.height)
        .flat_map(|y| (0..picture.width).map(move |x| (x, y)))
        .map(|(x, y)| colours[picture.patch_at(x, y)].0)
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
    let runs = shader_runs(picture, observer, frames);
    render(picture, &runs, view, 0..picture.height, progress)
}

/// Rows `rows` of [`approximation`] (the picture's own view).
pub(crate) fn approximation_rows(
    picture: &Picture,
    observer: &Observer,
    frames: &[Table],
    rows: Range<usize>,
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    let runs = shader_runs(picture, observer, frames);
    with_own_view(picture, |view| render(picture, &runs, view, rows, progress))
}

/// The shader model of `frames` over `picture`'s palette, each entry given
/// in the tables' working space.
fn shader_runs(picture: &Picture, observer: &Observer, frames: &[Table]) -> ShaderRuns {
    ShaderRuns::new(
        palette_in(picture, observer, &frames[0].config.colour_space),
        frames,
    )
}

/// Per-pixel CIEDE2000 of `approx` (linear sRGB) against `truth` (XYZ), both
/// relative to `white`, as `eval` scores them.
pub fn delta_e(
    truth: &Image,
    approx: &Image,
    white: Xyz,
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<f64> {
    delta_e_in(truth, approx, white, &ColourSpace::Srgb, progress)
}

/// [`delta_e`] of an approximation in `space`.
pub fn delta_e_in(
    truth: &Image,
    approx: &Image,
    white: Xyz,
    space: &ColourSpace,
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<f64> {
    let matrices = space.matrices();
    let mut out = vec![0.0; truth.pixels.len()];
    rows_mut(&mut out, truth.width)
        .enumerate()
        .for_each(|(y, row)| {
            let start = y * truth.width;
            for (x, d) in row.iter_mut().enumerate() {
                // The images' pixels are bare numbers: say which each is.
                let truth = Xyz(truth.pixels[start + x]);
                let approx = matrices.xyz_of(Rgb(approx.pixels[start + x]));
                *d = ciede2000(truth.to_lab(white), approx.to_lab(white));
            }
            progress(1);
        });
    out
}
