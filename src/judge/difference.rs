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

    /// Sharma, Wu & Dalal, "The CIEDE2000 color-difference formula: implementation
    /// notes, supplementary test data, and mathematical observations", Color Res.
    /// Appl. 30(1):21–30 (2005), Table 1: all 34 pairs, (L*, a*, b*) twice and
    /// ΔE00, as published (4 decimals).
    const SHARMA_2005_TABLE_1: [([f64; 3], [f64; 3], f64); 34] = [
        (
            [50.0000, 2.6772, -79.7751],
            [50.0000, 0.0000, -82.7485],
            2.0425,
        ),
        (
            [50.0000, 3.1571, -77.2803],
            [50.0000, 0.0000, -82.7485],
            2.8615,
        ),
        (
            [50.0000, 2.8361, -74.0200],
            [50.0000, 0.0000, -82.7485],
            3.4412,
        ),
        (
            [50.0000, -1.3802, -84.2814],
            [50.0000, 0.0000, -82.7485],
            1.0000,
        ),
        (
            [50.0000, -1.1848, -84.8006],
            [50.0000, 0.0000, -82.7485],
            1.0000,
        ),
        (
            [50.0000, -0.9009, -85.5211],
            [50.0000, 0.0000, -82.7485],
            1.0000,
        ),
        (
            [50.0000, 0.0000, 0.0000],
            [50.0000, -1.0000, 2.0000],
            2.3669,
        ),
        (
            [50.0000, -1.0000, 2.0000],
            [50.0000, 0.0000, 0.0000],
            2.3669,
        ),
        (
            [50.0000, 2.4900, -0.0010],
            [50.0000, -2.4900, 0.0009],
            7.1792,
        ),
        (
            [50.0000, 2.4900, -0.0010],
            [50.0000, -2.4900, 0.0010],
            7.1792,
        ),
        (
            [50.0000, 2.4900, -0.0010],
            [50.0000, -2.4900, 0.0011],
            7.2195,
        ),
        (
            [50.0000, 2.4900, -0.0010],
            [50.0000, -2.4900, 0.0012],
            7.2195,
        ),
        (
            [50.0000, -0.0010, 2.4900],
            [50.0000, 0.0009, -2.4900],
            4.8045,
        ),
        (
            [50.0000, -0.0010, 2.4900],
            [50.0000, 0.0010, -2.4900],
            4.8045,
        ),
        (
            [50.0000, -0.0010, 2.4900],
            [50.0000, 0.0011, -2.4900],
            4.7461,
        ),
        (
            [50.0000, 2.5000, 0.0000],
            [50.0000, 0.0000, -2.5000],
            4.3065,
        ),
        (
            [50.0000, 2.5000, 0.0000],
            [73.0000, 25.0000, -18.0000],
            27.1492,
        ),
        (
            [50.0000, 2.5000, 0.0000],
            [61.0000, -5.0000, 29.0000],
            22.8977,
        ),
        (
            [50.0000, 2.5000, 0.0000],
            [56.0000, -27.0000, -3.0000],
            31.9030,
        ),
        (
            [50.0000, 2.5000, 0.0000],
            [58.0000, 24.0000, 15.0000],
            19.4535,
        ),
        ([50.0000, 2.5000, 0.0000], [50.0000, 3.1736, 0.5854], 1.0000),
        ([50.0000, 2.5000, 0.0000], [50.0000, 3.2972, 0.0000], 1.0000),
        ([50.0000, 2.5000, 0.0000], [50.0000, 1.8634, 0.5757], 1.0000),
        ([50.0000, 2.5000, 0.0000], [50.0000, 3.2592, 0.3350], 1.0000),
        (
            [60.2574, -34.0099, 36.2677],
            [60.4626, -34.1751, 39.4387],
            1.2644,
        ),
        (
            [63.0109, -31.0961, -5.8663],
            [62.8187, -29.7946, -4.0864],
            1.2630,
        ),
        (
            [61.2901, 3.7196, -5.3901],
            [61.4292, 2.2480, -4.9620],
            1.8731,
        ),
        (
            [35.0831, -44.1164, 3.7933],
            [35.0232, -40.0716, 1.5901],
            1.8645,
        ),
        (
            [22.7233, 20.0904, -46.6940],
            [23.0331, 14.9730, -42.5619],
            2.0373,
        ),
        (
            [36.4612, 47.8580, 18.3852],
            [36.2715, 50.5065, 21.2231],
            1.4146,
        ),
        (
            [90.8027, -2.0831, 1.4410],
            [91.1528, -1.6435, 0.0447],
            1.4441,
        ),
        (
            [90.9257, -0.5406, -0.9208],
            [88.6381, -0.8985, -0.7239],
            1.5381,
        ),
        (
            [6.7747, -0.2908, -2.4247],
            [5.8714, -0.0985, -2.2286],
            0.6377,
        ),
        (
            [2.0776, 0.0795, -1.1350],
            [0.9033, -0.0636, -0.5514],
            0.9082,
        ),
    ];

    #[test]
    fn all_of_sharmas_pairs_to_the_published_four_decimals() {
        for (i, (a, b, expected)) in SHARMA_2005_TABLE_1.into_iter().enumerate() {
            for (got, order) in [(ciede2000(a, b), "1-2"), (ciede2000(b, a), "2-1")] {
                // The table rounds to 4 decimals: within half a unit of the last.
                assert!(
                    (got - expected).abs() <= 0.5e-4 + 1e-12,
                    "pair {} ({order}): {got:.6} where Sharma gives {expected}",
                    i + 1
                );
            }
        }
        assert_eq!(ciede2000([50.0, 2.5, 0.0], [50.0, 2.5, 0.0]), 0.0);
    }

    const D65: [f64; 3] = [0.95047, 1.0, 1.08883];

    fn assert_lab(got: [f64; 3], want: [f64; 3], tolerance: f64) {
        for k in 0..3 {
            assert!(
                (got[k] - want[k]).abs() <= tolerance,
                "{got:?} where {want:?} is expected"
            );
        }
    }

    #[test]
    fn lab_of_known_colours() {
        // 18 % grey: L* = 116 · 0.18^(1/3) − 16.
        assert_lab(
            lab(D65.map(|w| 0.18 * w), D65),
            [49.496_107_610, 0.0, 0.0],
            1e-9,
        );
        // Below (216/24389) the cube root gives way to the straight line:
        // L* = (24389/27) · Y.
        assert_lab(
            lab(D65.map(|w| 0.005 * w), D65),
            [4.516_481_481, 0.0, 0.0],
            1e-9,
        );
        // The sRGB primaries red and blue (their XYZ are the columns of the
        // sRGB matrix), as Lindbloom's calculator gives them, D65.
        assert_lab(
            lab([0.4124564, 0.2126729, 0.0193339], D65),
            [53.2408, 80.0925, 67.2032],
            1e-4,
        );
        assert_lab(
            lab([0.1804375, 0.0721750, 0.9503041], D65),
            [32.2970, 79.1875, -107.8601],
            1e-4,
        );
        // One channel on each branch: X and Z on the line, Y on the cube root.
        assert_lab(
            lab([0.001 * D65[0], 0.5, 0.002 * D65[2]], D65),
            [76.069_261_014, -323.991_227_232, 128.039_083_485],
            1e-8,
        );
        // The white is relative: any white maps to L* = 100.
        assert_lab(
            lab([2.0, 4.0, 8.0], [2.0, 4.0, 8.0]),
            [100.0, 0.0, 0.0],
            1e-12,
        );
    }

    #[test]
    fn white_is_l100() {
        let w = [0.95047, 1.0, 1.08883];
        let l = lab(w, w);
        assert!((l[0] - 100.0).abs() < 1e-12 && l[1].abs() < 1e-12 && l[2].abs() < 1e-12);
    }
}
