//! An image file as linear RGB: the format told by its first bytes, every
//! sample checked finite.

use super::error::ImageError;
use super::{Encoding, openexr, pfm, png_image};
use crate::judge::preview::Image;
use serde::Serialize;

/// The file formats `compare` reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ImageFormat {
    /// OpenEXR (half, float or uint samples; the first layer with R, G and B).
    OpenExr,
    /// Portable float map (`PF` colour, `Pf` grey; either byte order).
    Pfm,
    /// PNG, 8 or 16 bits per sample.
    Png,
}

impl std::fmt::Display for ImageFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ImageFormat::OpenExr => "OpenEXR",
            ImageFormat::Pfm => "PFM",
            ImageFormat::Png => "PNG",
        })
    }
}

impl ImageFormat {
    /// The format whose signature `bytes` start with.
    pub fn of(bytes: &[u8]) -> Option<ImageFormat> {
        // OpenEXR's magic number 20000630 (little-endian); PNG's signature;
        // PFM's "PF" or "Pf" and the white space that ends it.
        if bytes.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
            Some(ImageFormat::OpenExr)
        } else if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
            Some(ImageFormat::Png)
        } else if (bytes.starts_with(b"PF") || bytes.starts_with(b"Pf"))
            && bytes.get(2).is_some_and(u8::is_ascii_whitespace)
        {
            Some(ImageFormat::Pfm)
        } else {
            None
        }
    }
}

/// Most pixels an image may have: 8192 × 8192, preview's largest panel.
/// Scoring takes about 100 bytes a pixel across both images, so this bounds
/// what a header can ask for at a few gigabytes.
pub const MAX_PIXELS: usize = 8192 * 8192;

/// Refuse a header's sides before anything is allocated for them.
pub(super) fn check_area(width: usize, height: usize) -> Result<(), ImageError> {
    match width.checked_mul(height) {
        Some(n) if n <= MAX_PIXELS => Ok(()),
        _ => Err(ImageError::TooLarge {
            width,
            height,
            max: MAX_PIXELS,
        }),
    }
}

/// An image as `compare` scores it.
#[derive(Debug, Clone, PartialEq)]
pub struct FloatImage {
    /// The file's format.
    pub format: ImageFormat,
    /// Linear RGB of the working space per pixel, top row first, as stored
    /// (a grey sample in all three channels; not divided by alpha).
    pub image: Image,
    /// Alpha per pixel, where the file has it (PNG's scaled to [0, 1]).
    pub alpha: Option<Vec<f64>>,
}

impl FloatImage {
    /// Width and height, pixels.
    pub fn size(&self) -> (usize, usize) {
        (self.image.width, self.image.height)
    }
}

/// Read an OpenEXR, PFM or PNG file's bytes; `encoding` says how a PNG's
/// codes become linear values (the float formats are linear).
pub fn read(bytes: &[u8], encoding: Encoding) -> Result<FloatImage, ImageError> {
    let image = match ImageFormat::of(bytes).ok_or(ImageError::UnknownFormat)? {
        ImageFormat::OpenExr => openexr::read(bytes)?,
        ImageFormat::Pfm => pfm::read(bytes)?,
        ImageFormat::Png => png_image::read(bytes, encoding)?,
    };
    let (width, height) = image.size();
    if width == 0 || height == 0 {
        return Err(ImageError::Empty { width, height });
    }
    check_finite(&image)?;
    Ok(image)
}

/// The first NaN or infinite sample, in reading order.
fn check_finite(image: &FloatImage) -> Result<(), ImageError> {
    let width = image.image.width;
    let at = |i: usize, channel, value| ImageError::NotFinite {
        x: i % width,
        y: i / width,
        channel,
        value,
    };
    for (i, p) in image.image.pixels.iter().enumerate() {
        for (channel, &value) in ["R", "G", "B"].into_iter().zip(p) {
            if !value.is_finite() {
                return Err(at(i, channel, value));
            }
        }
        match image.alpha.as_ref().map(|alpha| alpha[i]) {
            Some(a) if !a.is_finite() => return Err(at(i, "A", a)),
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_are_told_by_their_first_bytes() {
        assert_eq!(
            ImageFormat::of(&[0x76, 0x2f, 0x31, 0x01, 2]),
            Some(ImageFormat::OpenExr)
        );
        assert_eq!(
            ImageFormat::of(b"\x89PNG\r\n\x1a\n"),
            Some(ImageFormat::Png)
        );
        assert_eq!(ImageFormat::of(b"PF\n1 1"), Some(ImageFormat::Pfm));
        assert_eq!(ImageFormat::of(b"Pf 1 1"), Some(ImageFormat::Pfm));
        for other in [
            &b""[..],
            b"PF",
            b"PFM\n",
            b"P6\n1 1\n255\n",
            b"\x89PNG",
            b"GIF89a",
        ] {
            assert_eq!(ImageFormat::of(other), None, "{other:?}");
            assert_eq!(read(other, Encoding::Srgb), Err(ImageError::UnknownFormat));
        }
    }

    #[test]
    fn the_first_sample_that_is_not_finite_is_named() {
        let pfm = |samples: [f32; 6]| {
            let mut bytes = b"PF\n2 1\n-1\n".to_vec();
            bytes.extend(samples.iter().flat_map(|v| v.to_le_bytes()));
            bytes
        };
        assert!(read(&pfm([0.0; 6]), Encoding::Srgb).is_ok());
        let e = read(
            &pfm([0.0, 0.0, 0.0, 1.0, f32::NAN, f32::INFINITY]),
            Encoding::Srgb,
        );
        assert_eq!(
            e.unwrap_err().to_string(),
            "pixel (1, 0) has NaN in G (every sample must be finite)"
        );
        let e = read(
            &pfm([f32::NEG_INFINITY, 0.0, 0.0, 0.0, 0.0, 0.0]),
            Encoding::Srgb,
        );
        assert!(matches!(
            e,
            Err(ImageError::NotFinite { x: 0, y: 0, channel: "R", value }) if value == f64::NEG_INFINITY
        ));
    }

    #[test]
    fn sides_are_bounded_before_anything_is_allocated() {
        assert_eq!(check_area(8192, 8192), Ok(()));
        assert_eq!(check_area(1, MAX_PIXELS), Ok(()));
        for (width, height) in [(8192, 8193), (usize::MAX, 2), (1 << 40, 1 << 40)] {
            assert_eq!(
                check_area(width, height),
                Err(ImageError::TooLarge {
                    width,
                    height,
                    max: MAX_PIXELS
                })
            );
        }
    }

    #[test]
    fn a_nan_alpha_is_named_too() {
        let image = FloatImage {
            format: ImageFormat::OpenExr,
            image: Image {
                width: 2,
                height: 2,
                pixels: vec![[0.5; 3]; 4],
            },
            alpha: Some(vec![1.0, 1.0, 0.0, f64::NAN]),
        };
        let e = check_finite(&image).unwrap_err();
        assert_eq!(
            e.to_string(),
            "pixel (1, 1) has NaN in A (every sample must be finite)"
        );
    }
}
