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
pub fn bradford(from: Xyz, to: Xyz) -> Mat3 {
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
pub fn xy_to_xyz([x, y]: [f64; 2]) -> Xyz {
    Xyz([x / y, 1.0, (1.0 - x - y) / y])
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
