//! Linear sRGB ⇄ CIE XYZ (D65).
//!
//! The two matrices are the rounded published values (Bruce Lindbloom's
//! "RGB/XYZ Matrices", sRGB, D65 reference white) that the reference tool,
//! Google Filament's `tools/specgen`, uses. They are not exact inverses of each
//! other: their product differs from the identity by about 1e-7, which is why
//! Σ K_n = I holds to that tolerance rather than exactly.

use crate::colour::matrix::Mat3;

/// Linear sRGB → CIE XYZ, D65 white (rounded published values).
pub(crate) const SRGB_TO_XYZ: Mat3 = Mat3([
    [0.4124564, 0.3575761, 0.1804375],
    [0.2126729, 0.7151522, 0.0721750],
    [0.0193339, 0.1191920, 0.9503041],
]);

/// CIE XYZ → linear sRGB, D65 white (rounded published values).
pub(crate) const XYZ_TO_SRGB: Mat3 = Mat3([
    [3.2404542, -1.5371385, -0.4985314],
    [-0.9692660, 1.8760108, 0.0415560],
    [0.0556434, -0.2040259, 1.0572252],
]);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_round_trips() {
        let inv = XYZ_TO_SRGB.inverse().unwrap();
        assert!((inv * XYZ_TO_SRGB).max_abs_diff(&Mat3::IDENTITY) < 1e-14);
        // The published pair are inverses to about 1e-7 only.
        assert!(inv.max_abs_diff(&SRGB_TO_XYZ) < 1e-6);
        assert!((XYZ_TO_SRGB * SRGB_TO_XYZ).max_abs_diff(&Mat3::IDENTITY) > 1e-9);
        assert_eq!(Mat3::ZERO.inverse(), None);
    }
}
