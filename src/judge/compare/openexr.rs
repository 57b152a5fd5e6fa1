//! OpenEXR through the `exr` crate: the largest resolution level of the first
//! layer that has R, G and B channels (half, float or uint samples, read as
//! f32), with its A channel where it has one.

use super::error::ImageError;
use super::read::{FloatImage, ImageFormat};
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
        .map_err(|e| ImageError::Malformed {
            format: ImageFormat::OpenExr,
            why: e.to_string(),
        })?;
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
