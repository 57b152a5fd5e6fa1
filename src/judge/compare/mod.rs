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
pub use read::{FloatImage, ImageFormat, MAX_PIXELS, read};

use crate::choice::choice;
use crate::colour::value::Rgb;
use crate::colour::working_space::ColourSpace;
use crate::error::PictureError;
use crate::judge::image::{heat_map, nice_ceiling};
use crate::judge::preview::{Image, Panel, compose_png, delta_e_in};
use crate::judge::stats::Stats;
use crate::judge::truth::Observer;
use serde::Serialize;
use std::borrow::Cow;

choice! {
    /// How a PNG's 8- or 16-bit codes become linear values.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
    pub enum Encoding {
        /// The sRGB transfer function (IEC 61966-2-1), undone: what an engine's
        /// screenshot or an 8-bit render target holds.
        #[default]
        Srgb = "srgb",
        /// The codes are linear already (code / 255 or / 65535).
        Linear = "linear",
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colour::value::Xyz;
    use crate::judge::image::heat;

    /// Linear RGB of `space` whose CIELAB against the judge's white is `lab`
    /// (CIE 015:2018's inverse of eq. 8.8–8.11).
    fn rgb_of_lab(lab: [f64; 3], space: &ColourSpace) -> [f64; 3] {
        const EPSILON: f64 = 216.0 / 24389.0;
        const KAPPA: f64 = 24389.0 / 27.0;
        let white = Observer::default().white.0;
        let fy = (lab[0] + 16.0) / 116.0;
        let f = [fy + lab[1] / 500.0, fy, fy - lab[2] / 200.0];
        let t = |f: f64| {
            if f.powi(3) > EPSILON {
                f.powi(3)
            } else {
                (116.0 * f - 16.0) / KAPPA
            }
        };
        let xyz = Xyz([0, 1, 2].map(|i| white[i] * t(f[i])));
        space.matrices().rgb_of(xyz).0
    }

    fn image(pixels: Vec<[f64; 3]>, width: usize, alpha: Option<Vec<f64>>) -> FloatImage {
        FloatImage {
            format: ImageFormat::Pfm,
            image: Image {
                width,
                height: pixels.len() / width,
                pixels,
            },
            alpha,
        }
    }

    /// Sharma, Wu & Dalal (2005), Table 1, pairs 1, 17, 25 and 34 (as in
    /// difference.rs), with their published ΔE00.
    const PAIRS: [([f64; 3], [f64; 3], f64); 4] = [
        ([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 2.0425),
        ([50.0, 2.5, 0.0], [73.0, 25.0, -18.0], 27.1492),
        (
            [60.2574, -34.0099, 36.2677],
            [60.4626, -34.1751, 39.4387],
            1.2644,
        ),
        (
            [2.0776, 0.0795, -1.1350],
            [0.9033, -0.0636, -0.5514],
            0.9082,
        ),
    ];

    fn pair_images(space: &ColourSpace) -> (FloatImage, FloatImage) {
        let truth = PAIRS.iter().map(|p| rgb_of_lab(p.0, space)).collect();
        let approx = PAIRS.iter().map(|p| rgb_of_lab(p.1, space)).collect();
        (image(truth, 2, None), image(approx, 2, None))
    }

    #[test]
    fn images_a_published_pair_apart_score_its_ciede2000() {
        for space in [ColourSpace::Srgb, ColourSpace::Rec2020, ColourSpace::AcesCg] {
            let (truth, approx) = pair_images(&space);
            let c = compare(&truth, &approx, None, &space).unwrap();
            for (d, pair) in c.delta_e.iter().zip(PAIRS) {
                assert!(
                    (d - pair.2).abs() <= 0.5e-4 + 1e-9,
                    "{space:?}: {d} for {}",
                    pair.2
                );
            }
            let mean = PAIRS.iter().map(|p| p.2).sum::<f64>() / 4.0;
            assert!((c.stats.mean - mean).abs() < 0.5e-4, "{space:?}");
            // Four values: the 99th percentile is the largest.
            assert_eq!((c.stats.p99, c.stats.max), (c.delta_e[1], c.delta_e[1]));
            assert_eq!((c.count, c.counting, c.size), (4, Counting::All, (2, 2)));
            // Identical images score 0 everywhere.
            let same = compare(&truth, &truth, None, &space).unwrap();
            assert_eq!(
                same.stats,
                Stats {
                    mean: 0.0,
                    p99: 0.0,
                    max: 0.0
                }
            );
        }
    }

    #[test]
    fn the_same_colours_score_the_same_in_any_working_space() {
        // sRGB pixels taken into Rec.2020 by its matrix: --colour-space rec2020
        // reads them back to the same XYZ.
        let (truth, approx) = pair_images(&ColourSpace::Srgb);
        let to_2020 = ColourSpace::Rec2020.matrices().srgb_to_rgb;
        let moved = |i: &FloatImage| {
            image(
                i.image.pixels.iter().map(|&p| to_2020.apply(p)).collect(),
                2,
                None,
            )
        };
        let srgb = compare(&truth, &approx, None, &ColourSpace::Srgb).unwrap();
        let wide = compare(&moved(&truth), &moved(&approx), None, &ColourSpace::Rec2020).unwrap();
        for (a, b) in srgb.delta_e.iter().zip(&wide.delta_e) {
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
        // Read as sRGB, the same numbers are other colours.
        let wrong = compare(&moved(&truth), &moved(&approx), None, &ColourSpace::Srgb).unwrap();
        assert!((wrong.stats.mean - srgb.stats.mean).abs() > 0.1);
    }

    #[test]
    fn a_mask_or_alpha_chooses_the_pixels() {
        let space = ColourSpace::Srgb;
        let (truth, approx) = pair_images(&space);
        let all = compare(&truth, &approx, None, &space).unwrap();
        let d = &all.delta_e;
        // A mask counts where R, G or B is non-zero, negative values too.
        let mask = image(
            vec![[0.0, 0.0, 1.0], [0.0; 3], [-0.5, 0.0, 0.0], [0.0; 3]],
            2,
            Some(vec![0.0; 4]),
        );
        let c = compare(&truth, &approx, Some(&mask), &space).unwrap();
        assert_eq!((c.counting, c.count), (Counting::Mask, 2));
        assert_eq!(c.counted, vec![true, false, true, false]);
        assert_eq!(c.stats, Stats::of(&[d[0], d[2]]));
        // A mask overrides the images' alpha.
        let with_alpha = image(approx.image.pixels.clone(), 2, Some(vec![0.0; 4]));
        let c = compare(&truth, &with_alpha, Some(&mask), &space).unwrap();
        assert_eq!(c.stats, Stats::of(&[d[0], d[2]]));
        // Without a mask, alpha above 0 in every image that has alpha.
        let a = |alpha: [f64; 4], of: &FloatImage| {
            image(of.image.pixels.clone(), 2, Some(alpha.to_vec()))
        };
        let c = compare(&a([1.0, 1e-9, 0.0, 0.5], &truth), &approx, None, &space).unwrap();
        assert_eq!(
            (c.counting, c.counted.clone()),
            (Counting::Alpha, vec![true, true, false, true])
        );
        assert_eq!(c.stats, Stats::of(&[d[0], d[1], d[3]]));
        let c = compare(
            &a([1.0, 1e-9, 0.0, 0.5], &truth),
            &a([0.0, 1.0, 1.0, 1.0], &approx),
            None,
            &space,
        )
        .unwrap();
        assert_eq!(c.counted, vec![false, true, false, true]);
        assert_eq!(c.stats, Stats::of(&[d[1], d[3]]));
    }

    #[test]
    fn sizes_that_differ_and_masks_that_leave_nothing_are_refused() {
        let space = ColourSpace::Srgb;
        let (truth, approx) = pair_images(&space);
        let column = image(approx.image.pixels.clone(), 1, None);
        assert_eq!(
            compare(&truth, &column, None, &space)
                .unwrap_err()
                .to_string(),
            "the images differ in size: the truth is 2x2, the approximation 1x4"
        );
        assert_eq!(
            compare(&truth, &approx, Some(&column), &space)
                .unwrap_err()
                .to_string(),
            "the mask is 1x4, the images 2x2"
        );
        let black = image(vec![[0.0; 3]; 4], 2, Some(vec![1.0; 4]));
        assert_eq!(
            compare(&truth, &approx, Some(&black), &space),
            Err(CompareError::Empty {
                counting: Counting::Mask
            })
        );
        let clear = image(truth.image.pixels.clone(), 2, Some(vec![0.0; 4]));
        assert_eq!(
            compare(&clear, &approx, None, &space)
                .unwrap_err()
                .to_string(),
            "no pixel has alpha above 0 in every image that has alpha"
        );
    }

    #[test]
    fn the_heat_map_has_previews_colours_and_scale() {
        let space = ColourSpace::Srgb;
        let (truth, approx) = pair_images(&space);
        let mask = image(vec![[1.0; 3], [1.0; 3], [1.0; 3], [0.0; 3]], 2, None);
        let c = compare(&truth, &approx, Some(&mask), &space).unwrap();
        // Mean of pairs 1, 17 and 25: 10.1520; twice that rounds up to 50.
        assert_eq!(c.scale(), 50.0);
        let expected: Vec<[u8; 3]> = c.delta_e[..3]
            .iter()
            .map(|&d| heat(d / 50.0))
            .chain([UNCOUNTED])
            .collect();
        assert_eq!(c.heat_map(), expected);
        let png = c.png().unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(&png[..]));
        let reader = decoder.read_info().unwrap();
        // The caption strip's 22 px above the 2 x 2 panel.
        assert_eq!(reader.info().size(), (2, 24));
    }
}
