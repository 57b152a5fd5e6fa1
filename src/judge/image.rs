//! Linear colours to 8-bit sRGB pixels, the ΔE heat-map palette, and PNG encoding.

use crate::colour::value::Xyz;
use crate::colour::working_space::ColourSpace;
use crate::error::PictureError;
use crate::judge::preview::render::Image;

/// The sRGB transfer function, clamped, to 8 bits.
pub fn encode_srgb(linear: f64) -> u8 {
    let v = linear.clamp(0.0, 1.0);
    let e = if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    };
    (e * 255.0).round() as u8
}

/// The sRGB transfer function undone: a code in [0, 1] as a linear value
/// (IEC 61966-2-1: v / 12.92 up to 0.04045, ((v + 0.055) / 1.055)^2.4 above).
pub fn decode_srgb(code: f64) -> f64 {
    if code <= 0.040_45 {
        code / 12.92
    } else {
        ((code + 0.055) / 1.055).powf(2.4)
    }
}

/// An image of linear sRGB as 8-bit sRGB.
pub fn to_srgb8(image: &Image) -> Vec<[u8; 3]> {
    image.pixels.iter().map(|p| p.map(encode_srgb)).collect()
}

/// An image of linear `space` RGB as 8-bit sRGB: converted to linear sRGB,
/// then every channel clipped to [0, 1] (no tone mapping, so in-gamut colours
/// are shown exactly and out-of-gamut ones keep their hue roughly).
pub fn space_to_srgb8(image: &Image, space: &ColourSpace) -> Vec<[u8; 3]> {
    if space.is_srgb() {
        return to_srgb8(image);
    }
    let to_srgb = space.matrices().rgb_to_srgb;
    image
        .pixels
        .iter()
        .map(|&p| to_srgb.apply(p).map(encode_srgb))
        .collect()
}

/// An image of CIE XYZ as 8-bit sRGB (out-of-gamut colours clamped per channel).
pub fn xyz_to_srgb8(image: &Image) -> Vec<[u8; 3]> {
    // sRGB's own XYZ → RGB: the rounded published matrix.
    let srgb = ColourSpace::Srgb.matrices();
    image
        .pixels
        .iter()
        .map(|&p| srgb.rgb_of(Xyz(p)).0.map(encode_srgb))
        .collect()
}

/// Inferno-like stops from 0 to 1: dark for agreement, bright for error, and
/// readable in grey.
const HEAT: [[f64; 3]; 8] = [
    [0.0, 0.0, 4.0],
    [40.0, 11.0, 84.0],
    [101.0, 21.0, 110.0],
    [159.0, 42.0, 99.0],
    [212.0, 72.0, 66.0],
    [245.0, 125.0, 21.0],
    [250.0, 193.0, 39.0],
    [252.0, 255.0, 164.0],
];

/// The heat-map colour of `t` in [0, 1] (clamped).
pub(crate) fn heat(t: f64) -> [u8; 3] {
    let x = if t.is_nan() { 1.0 } else { t.clamp(0.0, 1.0) } * (HEAT.len() - 1) as f64;
    let i = (x.floor() as usize).min(HEAT.len() - 2);
    let f = x - i as f64;
    [0, 1, 2].map(|k| (HEAT[i][k] * (1.0 - f) + HEAT[i + 1][k] * f).round() as u8)
}

/// The smallest of 1, 2, 5 × 10^k at or above `v` (at least 0.1).
pub fn nice_ceiling(v: f64) -> f64 {
    let v = if v.is_finite() { v.max(0.1) } else { 0.1 };
    let base = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * base)
        .find(|&c| c >= v * (1.0 - 1e-12))
        .unwrap_or(10.0 * base)
}

/// A per-pixel ΔE as a heat-map from 0 to `scale`.
pub fn heat_map<T: Copy + Into<f64>>(delta_e: &[T], scale: f64) -> Vec<[u8; 3]> {
    delta_e.iter().map(|&d| heat(d.into() / scale)).collect()
}

/// 8-bit RGB rows as a PNG file.
pub fn encode_png(width: usize, height: usize, rgb: &[u8]) -> Result<Vec<u8>, PictureError> {
    let mut out = Vec::new();
    let failed = |e: png::EncodingError| PictureError::Drawing(e.to_string());
    {
        let mut encoder = png::Encoder::new(&mut out, width as u32, height as u32);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Fast);
        encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut writer = encoder.write_header().map_err(failed)?;
        writer.write_image_data(rgb).map_err(failed)?;
        writer.finish().map_err(failed)?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_encoding_of_known_values() {
        // IEC 61966-2-1: 12.92·v up to 0.0031308, 1.055·v^(1/2.4) − 0.055 above.
        for (linear, code) in [
            (0.0, 0),
            (0.002, 7),        // 12.92 · 0.002 · 255 = 6.59
            (0.003_130_8, 10), // 10.31 at the join of the two pieces
            (0.01, 25),        // 25.46
            (0.18, 118),       // 18 % grey: 117.65
            (0.214, 127),      // 127.49
            (0.5, 188),        // 187.52
            (0.8, 231),        // 231.11
            (1.0, 255),
            (-0.5, 0),
            (3.0, 255),
        ] {
            assert_eq!(encode_srgb(linear), code, "linear {linear}");
        }
    }

    #[test]
    fn srgb_decoding_undoes_the_encoding() {
        // Every 8-bit code back through the encoder, and the curve's fixed points.
        for code in 0..=255u8 {
            assert_eq!(encode_srgb(decode_srgb(f64::from(code) / 255.0)), code);
        }
        assert_eq!(decode_srgb(0.0), 0.0);
        assert!((decode_srgb(1.0) - 1.0).abs() < 1e-15);
        assert!((decode_srgb(0.040_45) - 0.040_45 / 12.92).abs() < 1e-15);
        // 50 % code: ((0.5 + 0.055) / 1.055)^2.4 = 0.214041.
        assert!((decode_srgb(0.5) - 0.214_041_140_5).abs() < 1e-9);
    }

    #[test]
    fn heat_map_colours() {
        assert_eq!(heat(0.0), [0, 0, 4]);
        assert_eq!(heat(1.0 / 7.0), [40, 11, 84]);
        assert_eq!(heat(0.1), [28, 8, 60]);
        assert_eq!(heat(0.3), [107, 23, 109]);
        assert_eq!(heat(0.5), [186, 57, 83]);
        assert_eq!(heat(0.9), [251, 212, 76]);
        assert_eq!(heat(1.0), [252, 255, 164]);
        // Out of range and undefined values are clamped.
        assert_eq!(heat(-2.0), [0, 0, 4]);
        assert_eq!(heat(7.0), [252, 255, 164]);
        assert_eq!(heat(f64::NAN), [252, 255, 164]);
        assert_eq!(
            heat_map(&[0.0, 2.5, 5.0, 10.0], 5.0),
            vec![[0, 0, 4], [186, 57, 83], [252, 255, 164], [252, 255, 164]]
        );
    }

    #[test]
    fn nice_ceilings() {
        for (v, c) in [
            (0.0, 0.1),
            (0.05, 0.1),
            (0.1, 0.1),
            (0.11, 0.2),
            (0.3, 0.5),
            (1.0, 1.0),
            (1.5, 2.0),
            (2.0, 2.0),
            (4.9, 5.0),
            (7.0, 10.0),
            (42.0, 50.0),
            (f64::NAN, 0.1),
            (f64::INFINITY, 0.1),
        ] {
            let got = nice_ceiling(v);
            assert!(
                (got - c).abs() <= 1e-12 * c,
                "nice_ceiling({v}) = {got}, not {c}"
            );
        }
    }
}
