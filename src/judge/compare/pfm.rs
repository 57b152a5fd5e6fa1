//! The portable float map: a text header (`PF` for RGB or `Pf` for grey, the
//! width and height, a scale whose sign gives the byte order: negative for
//! little-endian) and one white-space byte, then 32-bit floats, rows from the
//! bottom up.

use super::error::ImageError;
use super::read::{FloatImage, ImageFormat, check_area};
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
    check_area(width, height)?;
    let raster = rest;
    // At most MAX_PIXELS · 12 bytes: no overflow.
    let expected = width * height * 4 * channels;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A PFM of `rows` (top row first), written as the format stores them:
    /// rows bottom to top, in the byte order the scale's sign gives.
    fn pfm(rows: &[Vec<[f32; 3]>], grey: bool, little_endian: bool) -> Vec<u8> {
        let (width, height) = (rows[0].len(), rows.len());
        let scale = if little_endian { "-1.0" } else { "1.0" };
        let magic = if grey { "Pf" } else { "PF" };
        let mut out = format!("{magic}\n{width} {height}\n{scale}\n").into_bytes();
        for row in rows.iter().rev() {
            for p in row {
                for &v in if grey { &p[..1] } else { &p[..] } {
                    out.extend(if little_endian {
                        v.to_le_bytes()
                    } else {
                        v.to_be_bytes()
                    });
                }
            }
        }
        out
    }

    fn rows() -> Vec<Vec<[f32; 3]>> {
        vec![
            vec![[0.25, 0.5, 0.75], [1.0e-8, -0.125, 3.5]],
            vec![[7.0, 0.1, 0.2], [0.0, 1.0, 65504.0]],
            vec![[0.3, 0.6, 0.9], [2.0, 4.0, 8.0]],
        ]
    }

    fn read_back(bytes: &[u8]) -> Vec<[f64; 3]> {
        let image = read(bytes).unwrap();
        assert_eq!((image.image.width, image.image.height), (2, 3));
        assert_eq!((image.format, image.alpha), (ImageFormat::Pfm, None));
        image.image.pixels
    }

    #[test]
    fn both_byte_orders_read_back_exactly_top_row_first() {
        let expected: Vec<[f64; 3]> = rows()
            .concat()
            .into_iter()
            .map(|p| p.map(f64::from))
            .collect();
        for little_endian in [true, false] {
            assert_eq!(
                read_back(&pfm(&rows(), false, little_endian)),
                expected,
                "little-endian {little_endian}"
            );
        }
        // The scale's magnitude is not a factor on the samples, and any white
        // space separates the header's fields.
        let good = pfm(&rows(), false, true);
        let mut bytes = b"PF 2\t3\n-4.5\n".to_vec();
        bytes.extend(&good["PF\n2 3\n-1.0\n".len()..]);
        assert_eq!(read_back(&bytes), expected);
    }

    #[test]
    fn a_grey_map_fills_every_channel() {
        let expected: Vec<[f64; 3]> = rows()
            .concat()
            .into_iter()
            .map(|p| [f64::from(p[0]); 3])
            .collect();
        for little_endian in [true, false] {
            assert_eq!(read_back(&pfm(&rows(), true, little_endian)), expected);
        }
    }

    #[test]
    fn malformed_headers_and_rasters_are_refused_saying_why() {
        let good = pfm(&rows(), false, true);
        let header_len = good.len() - 2 * 3 * 3 * 4;
        let with_header = |header: &str| {
            let mut bytes = header.as_bytes().to_vec();
            bytes.extend(&good[header_len..]);
            bytes
        };
        for (bytes, why) in [
            (
                good[..good.len() - 1].to_vec(),
                "takes 72 bytes of samples, the file has 71",
            ),
            (
                [&good[..], &[0]].concat(),
                "takes 72 bytes of samples, the file has 73",
            ),
            (
                with_header("PF\n0 3\n-1.0\n"),
                "the width '0' is not a positive integer",
            ),
            (
                with_header("PF\n2 x\n-1.0\n"),
                "the height 'x' is not a positive integer",
            ),
            (
                with_header("PF\n2 3\n0\n"),
                "the scale '0' is not a non-zero number",
            ),
            (
                with_header("PF\n2 3\nnan\n"),
                "the scale 'nan' is not a non-zero number",
            ),
            (b"PF\n2 3".to_vec(), "the header ends after its height"),
            (b"PF\n".to_vec(), "the header ends before its width"),
            (
                b"PF\n8193 8192\n-1\n".to_vec(),
                "8193x8192 is more than the 67108864 pixels",
            ),
        ] {
            let e = read(&bytes).unwrap_err();
            assert!(
                matches!(
                    e,
                    ImageError::Malformed {
                        format: ImageFormat::Pfm,
                        ..
                    } | ImageError::TooLarge { .. }
                ) && e.to_string().contains(why),
                "{e} lacks {why:?}"
            );
        }
    }
}
