//! A PNG of 8 or 16 bits per sample: grey, grey and alpha, RGB or RGBA, its
//! codes decoded as `--encoding` says. Alpha is always linear (the PNG
//! specification stores it so); gAMA, cHRM, sRGB and iCCP chunks are not read.

use super::Encoding;
use super::error::ImageError;
use super::read::{FloatImage, ImageFormat, check_area};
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
    let (claimed_width, claimed_height) = reader.info().size();
    check_area(claimed_width as usize, claimed_height as usize)?;
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| ImageError::Malformed {
            format: ImageFormat::Png,
            why: "its size overflows".into(),
        })?;
    let mut buf = vec![0; size];
    let frame = reader.next_frame(&mut buf).map_err(malformed)?;
    // The first frame (an animated PNG's may be smaller than its canvas).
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A PNG of `samples` (row by row, each sample's bits in the low end).
    fn png(
        width: u32,
        height: u32,
        colour: ColorType,
        depth: BitDepth,
        samples: &[u16],
    ) -> Vec<u8> {
        let data: Vec<u8> = match depth {
            BitDepth::Sixteen => samples.iter().flat_map(|s| s.to_be_bytes()).collect(),
            _ => samples.iter().map(|&s| s as u8).collect(),
        };
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, width, height);
        encoder.set_color(colour);
        encoder.set_depth(depth);
        if colour == ColorType::Indexed {
            encoder.set_palette(vec![0, 0, 0, 255, 255, 255]);
        }
        let mut writer = encoder.write_header().unwrap();
        writer.write_image_data(&data).unwrap();
        writer.finish().unwrap();
        out
    }

    #[test]
    fn eight_bit_rgb_is_decoded_as_srgb_or_read_as_linear() {
        let codes = [0, 1, 10, 11, 128, 255];
        let bytes = png(2, 1, ColorType::Rgb, BitDepth::Eight, &codes);
        let linear = read(&bytes, Encoding::Linear).unwrap();
        let expected: Vec<f64> = codes.iter().map(|&c| f64::from(c) / 255.0).collect();
        assert_eq!(linear.image.pixels.concat(), expected);
        assert_eq!((linear.image.width, linear.image.height), (2, 1));
        assert_eq!(linear.alpha, None);
        let srgb = read(&bytes, Encoding::Srgb).unwrap();
        let decoded: Vec<f64> = expected.iter().map(|&v| decode_srgb(v)).collect();
        assert_eq!(srgb.image.pixels.concat(), decoded);
        // The linear segment: code 10 is 10 / 255 / 12.92; code 128 is 0.2158605.
        assert_eq!(decoded[2], 10.0 / 255.0 / 12.92);
        assert!((decoded[4] - 0.215_860_500_114).abs() < 1e-11);
        assert_eq!((decoded[0], decoded[5]), (0.0, 1.0));
    }

    #[test]
    fn sixteen_bit_rgba_keeps_its_codes_and_a_linear_alpha() {
        let samples = [0, 1, 32768, 65535, 65535, 12345, 54321, 0];
        let bytes = png(2, 1, ColorType::Rgba, BitDepth::Sixteen, &samples);
        for encoding in [Encoding::Linear, Encoding::Srgb] {
            let image = read(&bytes, encoding).unwrap();
            let code = |i: usize| f64::from(samples[i]) / 65535.0;
            let colour = |i: usize| match encoding {
                Encoding::Linear => code(i),
                Encoding::Srgb => decode_srgb(code(i)),
            };
            assert_eq!(
                image.image.pixels,
                vec![
                    [colour(0), colour(1), colour(2)],
                    [colour(4), colour(5), colour(6)]
                ]
            );
            assert_eq!(image.alpha, Some(vec![1.0, 0.0]));
        }
    }

    #[test]
    fn grey_fills_every_channel_and_its_alpha_is_kept() {
        let bytes = png(3, 1, ColorType::Grayscale, BitDepth::Eight, &[0, 51, 255]);
        let image = read(&bytes, Encoding::Linear).unwrap();
        assert_eq!(image.image.pixels, vec![[0.0; 3], [0.2; 3], [1.0; 3]]);
        let bytes = png(
            1,
            2,
            ColorType::GrayscaleAlpha,
            BitDepth::Sixteen,
            &[65535, 0, 0, 65535],
        );
        let image = read(&bytes, Encoding::Srgb).unwrap();
        assert_eq!(image.image.pixels, vec![[1.0; 3], [0.0; 3]]);
        assert_eq!(image.alpha, Some(vec![0.0, 1.0]));
    }

    #[test]
    fn palettes_small_depths_and_broken_files_are_refused() {
        let four_bit = png(2, 1, ColorType::Grayscale, BitDepth::Four, &[0x1f]);
        assert_eq!(
            read(&four_bit, Encoding::Srgb),
            Err(ImageError::UnsupportedPng {
                what: "4 bits per sample".into()
            })
        );
        let indexed = png(2, 1, ColorType::Indexed, BitDepth::Eight, &[0, 1]);
        assert_eq!(
            read(&indexed, Encoding::Srgb),
            Err(ImageError::UnsupportedPng {
                what: "indexed colour (a palette)".into()
            })
        );
        let good = png(2, 2, ColorType::Rgb, BitDepth::Eight, &[7; 12]);
        for cut in [good.len() - 20, 40, 12] {
            let e = read(&good[..cut], Encoding::Srgb).unwrap_err();
            assert!(
                matches!(
                    e,
                    ImageError::Malformed {
                        format: ImageFormat::Png,
                        ..
                    }
                ),
                "cut at {cut}: {e}"
            );
        }
    }
}
