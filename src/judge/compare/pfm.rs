//! The portable float map: a text header (`PF` for RGB or `Pf` for grey, the
//! width and height, a scale whose sign gives the byte order: negative for
//! little-endian) and one white-space byte, then 32-bit floats, rows from the
//! bottom up.

use super::error::ImageError;
use super::read::{FloatImage, ImageFormat};
use crate::judge::preview::Image;

fn malformed(why: impl Into<String>) -> ImageError {
    ImageError::Malformed {
        format: ImageFormat::Pfm,
        why: why.into(),
    }
}

/// Read a PFM file's bytes (the signature already seen).
pub(super) fn read(bytes: &[u8]) -> Result<FloatImage, ImageError> {
    let channels = if bytes[1] == b'F' { 3 } else { 1 };
    let mut rest = &bytes[2..];
    let mut field = |what: &str| -> Result<&str, ImageError> {
        let start = rest
            .iter()
            .position(|b| !b.is_ascii_whitespace())
            .ok_or_else(|| malformed(format!("the header ends before its {what}")))?;
        let len = rest[start..]
            .iter()
            .position(u8::is_ascii_whitespace)
            .ok_or_else(|| malformed(format!("the header ends after its {what}")))?;
        let word = std::str::from_utf8(&rest[start..start + len])
            .map_err(|_| malformed(format!("the {what} is not a number")))?;
        // The single white-space byte after the word ends the header.
        rest = &rest[start + len + 1..];
        Ok(word)
    };
    let side = |word: &str, what: &str| {
        word.parse::<usize>()
            .ok()
            .filter(|&v| v > 0)
            .ok_or_else(|| malformed(format!("the {what} '{word}' is not a positive integer")))
    };
    let width = side(field("width")?, "width")?;
    let height = side(field("height")?, "height")?;
    let scale_word = field("scale")?;
    let scale = scale_word
        .parse::<f64>()
        .ok()
        .filter(|s| s.is_finite() && *s != 0.0)
        .ok_or_else(|| {
            malformed(format!(
                "the scale '{scale_word}' is not a non-zero number (its sign gives the byte order)"
            ))
        })?;
    let raster = rest;
    let expected = width
        .checked_mul(height)
        .and_then(|n| n.checked_mul(4 * channels))
        .ok_or_else(|| malformed(format!("{width}x{height} is too large")))?;
    if raster.len() != expected {
        return Err(malformed(format!(
            "{width}x{height} with {channels} channel{} takes {expected} bytes of samples, \
             the file has {}",
            if channels == 1 { "" } else { "s" },
            raster.len()
        )));
    }
    let sample = |i: usize| {
        let b: [u8; 4] = raster[4 * i..4 * i + 4].try_into().expect("four bytes");
        f64::from(if scale < 0.0 {
            f32::from_le_bytes(b)
        } else {
            f32::from_be_bytes(b)
        })
    };
    // The file's first row is the picture's bottom one.
    let mut pixels = Vec::with_capacity(width * height);
    for y in (0..height).rev() {
        for x in 0..width {
            let i = (y * width + x) * channels;
            pixels.push(if channels == 3 {
                [sample(i), sample(i + 1), sample(i + 2)]
            } else {
                [sample(i); 3]
            });
        }
    }
    Ok(FloatImage {
        format: ImageFormat::Pfm,
        image: Image {
            width,
            height,
            pixels,
        },
        alpha: None,
    })
}
