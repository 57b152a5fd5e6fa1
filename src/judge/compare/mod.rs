//! `specgen compare`: two renders made anywhere, scored as `eval` and
//! `preview` score theirs.
//!
//! Both images are linear RGB of one working space (linear sRGB unless told
//! otherwise). Each pixel is read back to XYZ with the space's exact matrix,
//! taken to CIELAB against the judge's white (CIE 1931 2° under D65, Y = 1)
//! and the two compared by CIEDE2000 ([`delta_e_in`], the function `preview`
//! calls); the counted pixels are summarised by [`Stats::of`] and drawn in
//! `preview`'s heat-map colours on its scale, twice the mean.
//!
//! Which pixels count: with a mask, those where the mask is non-zero in R, G
//! or B (a grey mask's one channel; its alpha is not read). Without one,
//! those whose alpha is above 0 in every image that has alpha; every pixel
//! when neither has.

mod error;
mod openexr;
mod pfm;
mod png_image;
mod read;

pub use error::{CompareError, ImageError};
pub use read::{FloatImage, ImageFormat, read};

use crate::Choice;
use crate::colour::value::Rgb;
use crate::colour::working_space::ColourSpace;
use crate::error::PictureError;
use crate::judge::image::{heat_map, nice_ceiling};
use crate::judge::preview::{Image, Panel, compose_png, delta_e_in};
use crate::judge::stats::Stats;
use crate::judge::truth::Observer;
use serde::Serialize;
use std::borrow::Cow;

/// How a PNG's 8- or 16-bit codes become linear values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Encoding {
    /// The sRGB transfer function (IEC 61966-2-1), undone: what an engine's
    /// screenshot or an 8-bit render target holds.
    #[default]
    Srgb,
    /// The codes are linear already (code / 255 or / 65535).
    Linear,
}

impl Choice for Encoding {
    const ALL: &'static [Encoding] = &[Encoding::Srgb, Encoding::Linear];

    fn name(self) -> &'static str {
        match self {
            Encoding::Srgb => "srgb",
            Encoding::Linear => "linear",
        }
    }
}

/// What decided which pixels are counted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Counting {
    /// Neither image has alpha and there is no mask: every pixel.
    All,
    /// Alpha above 0 in every image that has it.
    Alpha,
    /// The mask, non-zero in R, G or B.
    Mask,
}

/// The heat map's colour for a pixel that is not counted.
pub const UNCOUNTED: [u8; 3] = [128, 128, 128];

/// Two images scored pixel by pixel.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// Width and height, pixels.
    pub size: (usize, usize),
    /// CIEDE2000 per pixel, row by row (every pixel, counted or not).
    pub delta_e: Vec<f64>,
    /// Whether each pixel is counted.
    pub counted: Vec<bool>,
    /// What decided `counted`.
    pub counting: Counting,
    /// How many pixels are counted.
    pub count: usize,
    /// Mean, p99 and max of the counted pixels' ΔE.
    pub stats: Stats,
}

/// Score `approx` against `truth`, both linear RGB of `space`, over the
/// pixels `mask` counts (see the module's rule).
pub fn compare(
    truth: &FloatImage,
    approx: &FloatImage,
    mask: Option<&FloatImage>,
    space: &ColourSpace,
) -> Result<Comparison, CompareError> {
    let size = truth.size();
    if approx.size() != size {
        return Err(CompareError::Sizes {
            truth: size,
            approx: approx.size(),
        });
    }
    let (counting, counted) = counted(truth, approx, mask)?;
    let count = counted.iter().filter(|&&c| c).count();
    if count == 0 {
        return Err(CompareError::Empty { counting });
    }
    // delta_e_in reads its truth as XYZ: the truth's RGB goes there by the
    // same exact matrix that it reads the approximation back with.
    let matrices = space.matrices();
    let truth_xyz = Image {
        width: size.0,
        height: size.1,
        pixels: truth
            .image
            .pixels
            .iter()
            .map(|&p| matrices.xyz_of(Rgb(p)).0)
            .collect(),
    };
    let white = Observer::default().white;
    let delta_e = delta_e_in(&truth_xyz, &approx.image, white, space, &|_| {});
    let kept: Vec<f64> = delta_e
        .iter()
        .zip(&counted)
        .filter_map(|(&d, &c)| c.then_some(d))
        .collect();
    Ok(Comparison {
        size,
        stats: Stats::of(&kept),
        delta_e,
        counted,
        counting,
        count,
    })
}

/// Which pixels count, and by which rule.
fn counted(
    truth: &FloatImage,
    approx: &FloatImage,
    mask: Option<&FloatImage>,
) -> Result<(Counting, Vec<bool>), CompareError> {
    let size = truth.size();
    let pixels = size.0 * size.1;
    if let Some(mask) = mask {
        if mask.size() != size {
            return Err(CompareError::MaskSize {
                mask: mask.size(),
                images: size,
            });
        }
        let counted = mask
            .image
            .pixels
            .iter()
            .map(|p| p.iter().any(|&v| v != 0.0))
            .collect();
        return Ok((Counting::Mask, counted));
    }
    let alphas: Vec<&Vec<f64>> = [truth, approx]
        .iter()
        .filter_map(|i| i.alpha.as_ref())
        .collect();
    if alphas.is_empty() {
        return Ok((Counting::All, vec![true; pixels]));
    }
    let counted = (0..pixels)
        .map(|i| alphas.iter().all(|a| a[i] > 0.0))
        .collect();
    Ok((Counting::Alpha, counted))
}

impl Comparison {
    /// The ΔE that the heat map's brightest colour stands for: `preview`'s
    /// scale, twice the mean rounded up to 1, 2 or 5 × 10^k.
    pub fn scale(&self) -> f64 {
        nice_ceiling(2.0 * self.stats.mean)
    }

    /// The heat map's pixels: `preview`'s colours from 0 to [`Comparison::scale`],
    /// [`UNCOUNTED`] where a pixel is not counted.
    pub fn heat_map(&self) -> Vec<[u8; 3]> {
        heat_map(&self.delta_e, self.scale())
            .into_iter()
            .zip(&self.counted)
            .map(|(colour, &c)| if c { colour } else { UNCOUNTED })
            .collect()
    }

    /// The heat map as a PNG: one `preview` panel, pixel for pixel under a
    /// caption with the scores and the scale.
    pub fn png(&self) -> Result<Vec<u8>, PictureError> {
        let (width, height) = self.size;
        let uncounted = if self.count < self.delta_e.len() {
            format!(
                ", {} of {} px counted (grey: not)",
                self.count,
                self.delta_e.len()
            )
        } else {
            String::new()
        };
        let panel = Panel {
            caption: format!(
                "CIEDE2000, truth vs approximation: mean {:.3}, p99 {:.3}, max {:.3}{uncounted}",
                self.stats.mean, self.stats.p99, self.stats.max
            ),
            pixels: Cow::Owned(self.heat_map()),
            scale: Some(self.scale()),
        };
        compose_png(width, height, &[panel])
    }
}
