//! Chromatic adaptation: the Bradford transform between two white points.
//!
//! Lam (1985) and Hunt's linearised Bradford cone-response matrix, as
//! CIE 159:2004 (CIECAT02's predecessor) and ICC.1:2022 Annex E (the ICC
//! profile connection space) tabulate it. A colour seen under white `from`
//! becomes the colour that looks the same under white `to`: the cone responses
//! are scaled by the ratio of the two whites' responses (von Kries).

use crate::colour::matrix::Mat3;
use crate::colour::value::Xyz;

/// The Bradford cone-response matrix, XYZ → ρ, γ, β (ICC.1:2022 Annex E).
pub(crate) const BRADFORD: Mat3 = Mat3([
    [0.8951, 0.2664, -0.1614],
    [-0.7502, 1.7135, 0.0367],
    [0.0389, -0.0685, 1.0296],
]);

/// The Bradford adaptation of XYZ seen under white `from` to white `to` (both
/// XYZ, any scale; the adapted white keeps `to`'s scale).
pub(crate) fn bradford(from: Xyz, to: Xyz) -> Mat3 {
    // Cone responses ρ, γ, β: neither XYZ nor RGB, so plain arrays.
    let cone_from = BRADFORD.apply(from.0);
    let cone_to = BRADFORD.apply(to.0);
    let inverse = BRADFORD
        .inverse()
        .expect("the Bradford matrix is invertible");
    let scale = [0, 1, 2].map(|k| cone_to[k] / cone_from[k]);
    inverse.sandwich_diagonal(scale, &BRADFORD)
}

/// XYZ of chromaticity `(x, y)` at luminance Y = 1.
pub(crate) fn xy_to_xyz([x, y]: [f64; 2]) -> Xyz {
    Xyz([x / y, 1.0, (1.0 - x - y) / y])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colour::working_space::{ColourSpace, Primaries};

    #[test]
    fn identity_for_one_white_and_maps_white_to_white() {
        let d65 = xy_to_xyz([0.3127, 0.3290]);
        assert!(bradford(d65, d65).max_abs_diff(&Mat3::IDENTITY) < 1e-15);
        let aces = xy_to_xyz([0.32168, 0.33767]);
        let m = bradford(d65, aces);
        let w = Xyz(m.apply(d65.0));
        let error = w - aces;
        assert!(error.0.iter().all(|e| e.abs() < 1e-14), "{error:?}");
    }

    #[test]
    fn bradford_matches_published_matrices() {
        // Lindbloom, "Chromatic Adaptation": Bradford D65 → D50 for his whites.
        let d65 = Xyz([0.95047, 1.0, 1.08883]);
        let d50 = Xyz([0.96422, 1.0, 0.82521]);
        let published = Mat3([
            [1.0478112, 0.0228866, -0.0501270],
            [0.0295424, 0.9904844, -0.0170491],
            [-0.0092345, 0.0150436, 0.7521316],
        ]);
        assert!(bradford(d65, d50).max_abs_diff(&published) < 1e-7);
        // Linear sRGB → ACEScg with Bradford from D65 to the ACES white, as
        // OpenColorIO's ACES 1.x configurations and colour-science publish it.
        let srgb_to_acescg = Mat3([
            [0.6130974024, 0.3395231462, 0.0473794514],
            [0.0701937225, 0.9163538791, 0.0134523985],
            [0.0206155929, 0.1095697729, 0.8698146342],
        ]);
        let srgb_npm = ColourSpace::Srgb.primaries().npm();
        let ours = ColourSpace::AcesCg.matrices().xyz_to_rgb * srgb_npm;
        assert!(ours.max_abs_diff(&srgb_to_acescg) < 1e-9, "{ours:?}");
        // D65 white becomes RGB (1, 1, 1) in the ACES spaces.
        for space in [
            ColourSpace::AcesCg,
            ColourSpace::Aces2065_1,
            adobe_rgb_d50(),
        ] {
            let w = space
                .matrices()
                .xyz_to_rgb
                .apply(xy_to_xyz([0.3127, 0.3290]).0);
            assert!(
                w.iter().all(|v| (v - 1.0).abs() < 1e-12),
                "{space:?}: {w:?}"
            );
        }
    }

    /// Adobe RGB (1998) primaries with a D50 white: a custom space that needs adaptation.
    fn adobe_rgb_d50() -> ColourSpace {
        ColourSpace::Custom(Primaries {
            rgb: [[0.64, 0.33], [0.21, 0.71], [0.15, 0.06]],
            white: [0.3457, 0.3585],
        })
    }
}
