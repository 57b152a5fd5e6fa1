//! A PNG of 8 or 16 bits per sample: grey, grey and alpha, RGB or RGBA, its
//! codes decoded as `--encoding` says. Alpha is always linear (the PNG
//! specification stores it so); gAMA, cHRM, sRGB and iCCP chunks are not read.

use super::Encoding;
use super::error::ImageError;
use super::read::{FloatImage, ImageFormat};
use crate::judge::image::decode_srgb;
use crate::judge::preview::Image;
use png::{BitDepth, ColorType, Transformations};

/// The most bytes a decoded PNG may take: a 16-bit RGBA picture of 8192 ×
/// 8192 fits, a header claiming more is refused before anything is allocated.
const MAX_DECODED_BYTES: usize = 1 << 29;

/// Read a PNG file's bytes (the signature already seen).
pub(super) fn read(bytes: &[u8], encoding: Encoding) -> Result<FloatImage, ImageError> {
    let malformed = |e: png::DecodingError| ImageError::Malformed {
        format: ImageFormat::Png,
        why: e.to_string(),
    };
    let mut decoder = png::Decoder::new_with_limits(
        std::io::Cursor::new(bytes),
        png::Limits {
            bytes: MAX_DECODED_BYTES,
        },
    );
    // The samples as stored: no palette expansion, no stripping to 8 bits.
    decoder.set_transformations(Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(malformed)?;
    let (colour, depth) = (reader.info().color_type, reader.info().bit_depth);
    let channels = match colour {
        ColorType::Grayscale => 1,
        ColorType::GrayscaleAlpha => 2,
        ColorType::Rgb => 3,
        ColorType::Rgba => 4,
        ColorType::Indexed => {
            return Err(ImageError::UnsupportedPng {
                what: "indexed colour (a palette)".into(),
            });
        }
    };
    let max = match depth {
        BitDepth::Eight => 255.0,
        BitDepth::Sixteen => 65535.0,
        other => {
            return Err(ImageError::UnsupportedPng {
                what: format!("{} bits per sample", other as u8),
            });
        }
    };
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| ImageError::Malformed {
            format: ImageFormat::Png,
            why: "its size overflows".into(),
        })?;
    let mut buf = vec![0; size];
    let frame = reader.next_frame(&mut buf).map_err(malformed)?;
    let (width, height) = (frame.width as usize, frame.height as usize);
    let bytes_per_sample = if depth == BitDepth::Sixteen { 2 } else { 1 };
    let code = |row: &[u8], i: usize| -> f64 {
        match bytes_per_sample {
            // PNG stores 16-bit samples big-endian.
            2 => f64::from(u16::from_be_bytes([row[2 * i], row[2 * i + 1]])) / max,
            _ => f64::from(row[i]) / max,
        }
    };
    let linear = |v: f64| match encoding {
        Encoding::Srgb => decode_srgb(v),
        Encoding::Linear => v,
    };
    let mut pixels = Vec::with_capacity(width * height);
    let mut alpha = matches!(channels, 2 | 4).then(|| Vec::with_capacity(width * height));
    for row in buf.chunks_exact(frame.line_size).take(height) {
        for x in 0..width {
            let s = |c: usize| code(row, x * channels + c);
            pixels.push(match channels {
                1 | 2 => [linear(s(0)); 3],
                _ => [linear(s(0)), linear(s(1)), linear(s(2))],
            });
            if let Some(alpha) = &mut alpha {
                alpha.push(s(channels - 1));
            }
        }
    }
    Ok(FloatImage {
        format: ImageFormat::Png,
        image: Image {
            width,
            height,
            pixels,
        },
        alpha,
    })
}
