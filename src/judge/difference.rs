//! CIELAB and CIEDE2000, for judging an approximation against the truth.
//!
//! The ΔE formula is palette's implementation of CIEDE2000 (Sharma, Wu & Dalal,
//! "The CIEDE2000 color-difference formula", Color Res. Appl. 30(1), 2005); Lab
//! is computed here so that the reference white is exactly the white the scene
//! was integrated with.

use palette::Lab;
use palette::color_difference::Ciede2000;
use palette::white_point::D65;

/// CIE 1976 L*a*b* of `xyz` relative to `white` (CIE 015:2018, eq. 8.8–8.11).
pub fn lab(xyz: [f64; 3], white: [f64; 3]) -> [f64; 3] {
    const EPSILON: f64 = 216.0 / 24389.0;
    const KAPPA: f64 = 24389.0 / 27.0;
    let f = |t: f64| {
        if t > EPSILON {
            t.cbrt()
        } else {
            (KAPPA * t + 16.0) / 116.0
        }
    };
    let (fx, fy, fz) = (
        f(xyz[0] / white[0]),
        f(xyz[1] / white[1]),
        f(xyz[2] / white[2]),
    );
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIEDE2000 colour difference of two Lab colours.
pub fn ciede2000(a: [f64; 3], b: [f64; 3]) -> f64 {
    let a: Lab<D65, f64> = Lab::new(a[0], a[1], a[2]);
    let b: Lab<D65, f64> = Lab::new(b[0], b[1], b[2]);
    a.difference(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sharma_test_pairs() {
        // Pairs 1, 7 and 17 of Sharma, Wu & Dalal (2005), Table 1.
        let cases = [
            ([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 2.0425),
            ([50.0, 0.0, 0.0], [50.0, -1.0, 2.0], 2.3669),
            ([50.0, 2.5, 0.0], [73.0, 25.0, -18.0], 27.1492),
        ];
        for (a, b, expected) in cases {
            assert!((ciede2000(a, b) - expected).abs() < 1e-4, "{a:?} {b:?}");
        }
    }

    #[test]
    fn white_is_l100() {
        let w = [0.95047, 1.0, 1.08883];
        let l = lab(w, w);
        assert!((l[0] - 100.0).abs() < 1e-12 && l[1].abs() < 1e-12 && l[2].abs() < 1e-12);
    }
}
