//! What is wrong with an image `compare` reads, or with two images together.

use super::Counting;
use super::read::ImageFormat;

/// An image file that cannot be read as linear RGB.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ImageError {
    /// The first bytes are no format `compare` reads.
    #[error("not an OpenEXR, PFM or PNG file (allowed: OpenEXR, PFM, 8- or 16-bit PNG)")]
    UnknownFormat,
    /// The file starts as `format` but breaks its rules.
    #[error("malformed {format} file: {why}")]
    Malformed {
        /// The format its first bytes name.
        format: ImageFormat,
        /// What is wrong, in the decoder's words or ours.
        why: String,
    },
    /// A valid PNG whose samples are not 8 or 16 bits of grey or RGB.
    #[error(
        "unsupported PNG: {what} (allowed: 8 or 16 bits per sample of grey, grey and alpha, \
         RGB or RGBA)"
    )]
    UnsupportedPng {
        /// Its bit depth or colour type.
        what: String,
    },
    /// More pixels than `compare` holds in memory: a header can claim sides
    /// that a few bytes of compressed data then fill.
    #[error("{width}x{height} is more than the {max} pixels an image may have")]
    TooLarge {
        /// Width, pixels.
        width: usize,
        /// Height, pixels.
        height: usize,
        /// Most pixels allowed.
        max: usize,
    },
    /// An image without a pixel.
    #[error("the image has no pixels ({width}x{height})")]
    Empty {
        /// Width, pixels.
        width: usize,
        /// Height, pixels.
        height: usize,
    },
    /// A NaN or infinite sample: it has no colour difference.
    #[error("pixel ({x}, {y}) has {value} in {channel} (every sample must be finite)")]
    NotFinite {
        /// Column, from the left.
        x: usize,
        /// Row, from the top.
        y: usize,
        /// `R`, `G`, `B` or `A`.
        channel: &'static str,
        /// The sample.
        value: f64,
    },
}

/// Two images (and a mask) that cannot be compared pixel by pixel.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CompareError {
    /// The approximation is not the truth's size.
    #[error(
        "the images differ in size: the truth is {}x{}, the approximation {}x{}",
        truth.0, truth.1, approx.0, approx.1
    )]
    Sizes {
        /// The truth's width and height.
        truth: (usize, usize),
        /// The approximation's.
        approx: (usize, usize),
    },
    /// The mask is not the images' size.
    #[error("the mask is {}x{}, the images {}x{}", mask.0, mask.1, images.0, images.1)]
    MaskSize {
        /// The mask's width and height.
        mask: (usize, usize),
        /// The images'.
        images: (usize, usize),
    },
    /// No pixel is left to score.
    #[error("{}", match counting {
        Counting::Mask => "the mask counts no pixel (every pixel of it is zero in R, G and B)",
        Counting::Alpha => "no pixel has alpha above 0 in every image that has alpha",
        Counting::All => "no pixel to compare",
    })]
    Empty {
        /// The rule that left none.
        counting: Counting,
    },
}
