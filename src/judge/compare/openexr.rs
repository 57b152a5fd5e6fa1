//! OpenEXR through the `exr` crate: the largest resolution level of the first
//! layer that has R, G and B channels (half, float or uint samples, read as
//! f32), with its A channel where it has one.

use super::error::ImageError;
use super::read::{FloatImage, ImageFormat, check_area};
use crate::judge::preview::Image;
use exr::prelude::{ReadChannels, ReadLayers, ReadSpecificChannel};

/// Pixels as `exr` hands them over, in place.
struct Storage {
    width: usize,
    pixels: Vec<[f64; 3]>,
    alpha: Vec<f64>,
}

/// Read an OpenEXR file's bytes (the signature already seen).
pub(super) fn read(bytes: &[u8]) -> Result<FloatImage, ImageError> {
    let malformed = |e: exr::error::Error| ImageError::Malformed {
        format: ImageFormat::OpenExr,
        why: e.to_string(),
    };
    // The headers first: every layer's sides are checked before a pixel is
    // allocated (a constant picture compresses to almost nothing).
    let meta = exr::meta::MetaData::read_from_buffered(bytes, false).map_err(malformed)?;
    for header in &meta.headers {
        check_area(header.layer_size.width(), header.layer_size.height())?;
    }
    let image = exr::prelude::read()
        .no_deep_data()
        .largest_resolution_level()
        .specific_channels()
        .required("R")
        .required("G")
        .required("B")
        .optional("A", 1.0_f32)
        .collect_pixels(
            |size, _channels| Storage {
                width: size.width(),
                pixels: vec![[0.0; 3]; size.area()],
                alpha: vec![1.0; size.area()],
            },
            |storage: &mut Storage, at, (r, g, b, a): (f32, f32, f32, f32)| {
                let i = at.y() * storage.width + at.x();
                storage.pixels[i] = [r, g, b].map(f64::from);
                storage.alpha[i] = f64::from(a);
            },
        )
        .first_valid_layer()
        .all_attributes()
        .from_buffered(std::io::Cursor::new(bytes))
        .map_err(malformed)?;
    let layer = image.layer_data;
    let has_alpha = layer.channel_data.channels.3.is_some();
    let storage = layer.channel_data.pixels;
    Ok(FloatImage {
        format: ImageFormat::OpenExr,
        image: Image {
            width: layer.size.width(),
            height: layer.size.height(),
            pixels: storage.pixels,
        },
        alpha: has_alpha.then_some(storage.alpha),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use exr::prelude::{Image as Exr, SpecificChannels, Vec2, WritableImage, f16};

    fn rgba(x: usize, y: usize) -> (f32, f32, f32, f32) {
        let v = (y * 10 + x) as f32;
        (v * 0.5, -v, 1.0e-6 * v, if x == 0 { 0.0 } else { 0.25 })
    }

    /// An OpenEXR file of one layer with `channels`, in memory (a macro:
    /// exr's channel types are not easily named).
    macro_rules! bytes_of {
        ($size:expr, $channels:expr $(,)?) => {{
            let mut out = std::io::Cursor::new(Vec::new());
            let image = Exr::from_channels($size, $channels);
            image.write().to_buffered(&mut out).unwrap();
            out.into_inner()
        }};
    }

    fn half(x: usize) -> f16 {
        f16::from_f32(x as f32 * 0.375)
    }

    #[test]
    fn float_rgba_reads_back_exactly_with_its_alpha() {
        let bytes = bytes_of!((3, 2), SpecificChannels::rgba(|Vec2(x, y)| rgba(x, y)));
        let image = read(&bytes).unwrap();
        assert_eq!((image.image.width, image.image.height), (3, 2));
        let mut alpha = Vec::new();
        for y in 0..2 {
            for x in 0..3 {
                let (r, g, b, a) = rgba(x, y);
                assert_eq!(image.image.at(x, y), [r, g, b].map(f64::from), "({x}, {y})");
                alpha.push(f64::from(a));
            }
        }
        assert_eq!(image.alpha, Some(alpha));
    }

    #[test]
    fn half_rgb_has_no_alpha() {
        let bytes = bytes_of!(
            (4, 1),
            SpecificChannels::rgb(|Vec2(x, _)| (half(x), half(x + 1), half(x + 2))),
        );
        let image = read(&bytes).unwrap();
        let expected: Vec<[f64; 3]> = (0..4)
            .map(|x| [x, x + 1, x + 2].map(|i| i as f64 * 0.375))
            .collect();
        assert_eq!(image.image.pixels, expected);
        assert_eq!(image.alpha, None);
    }

    #[test]
    fn a_file_without_rgb_or_cut_short_is_refused() {
        let luminance = bytes_of!(
            (2, 2),
            SpecificChannels::build()
                .with_channel("Y")
                .with_pixel_fn(|_| (0.5_f32,)),
        );
        let rgba = bytes_of!((2, 2), SpecificChannels::rgba(|Vec2(x, y)| rgba(x, y)));
        for bytes in [&luminance[..], &rgba[..rgba.len() - 8], &rgba[..20]] {
            let e = read(bytes).unwrap_err();
            assert!(
                matches!(
                    e,
                    ImageError::Malformed {
                        format: ImageFormat::OpenExr,
                        ..
                    }
                ),
                "{e}"
            );
        }
    }
}
