//! Roberts' R_d sequences (Kronecker sequences on the powers of the generalised
//! golden ratio), "The unreasonable effectiveness of quasirandom sequences"
//! (2018): R_1 steps by the golden ratio, R2 tiles the screen.

/// The golden ratio's fractional part, (√5 − 1)/2.
pub(crate) const GOLDEN: f64 = 0.618_033_988_749_894_8;

/// Roberts' generators of the R_d sequence, d = `dims`: α_n = φ_d^−(n+1), φ_d the
/// positive root of x^(d+1) = x + 1, found as Roberts does by the fixed point
/// φ ← (1 + φ)^(1/(d+1)) (the map's slope is below 0.31 from 2 down to the root,
/// so 64 steps reach it to the last bit).
pub(crate) fn golden_generators(dims: usize) -> Vec<f64> {
    let mut phi: f64 = 2.0;
    for _ in 0..64 {
        phi = (1.0 + phi).powf(1.0 / (dims + 1) as f64);
    }
    (0..dims)
        .map(|n| phi.powi(-(n as i32 + 1)).fract())
        .collect()
}

/// The R2 sequence as a lattice: fract(½ + x/φ₂ + y/φ₂²), φ₂ the plastic number.
pub(crate) fn r2(x: usize, y: usize) -> f64 {
    const PLASTIC: f64 = 1.324_717_957_244_746;
    (0.5 + x as f64 / PLASTIC + y as f64 / (PLASTIC * PLASTIC)).fract()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tolerance: f64) -> bool {
        (a - b).abs() <= tolerance
    }

    #[test]
    fn roberts_generators_are_the_inverse_powers_of_the_generalised_golden_ratio() {
        // φ_d, the positive root of x^(d+1) = x + 1: the golden ratio, the plastic
        // number 1.3247179572447460, 1.2207440846057595 and 1.1673039782614187.
        let want: [&[f64]; 4] = [
            &[1.0 / 1.618_033_988_749_895],
            &[
                1.0 / 1.324_717_957_244_746,
                1.0 / 1.324_717_957_244_746_f64.powi(2),
            ],
            &[
                1.0 / 1.220_744_084_605_759_5,
                1.0 / 1.220_744_084_605_759_5_f64.powi(2),
                1.0 / 1.220_744_084_605_759_5_f64.powi(3),
            ],
            &[
                0.856_674_883_854_503,
                0.733_891_856_627_126,
                0.628_706_721_037_809,
                0.538_597_257_223_610,
            ],
        ];
        for (d, want) in want.iter().enumerate() {
            let got = golden_generators(d + 1);
            assert_eq!(got.len(), d + 1);
            for (g, w) in got.iter().zip(*want) {
                assert!(close(*g, *w, 1e-12), "d = {}: {got:?}", d + 1);
            }
        }
        assert!(close(GOLDEN, (5.0_f64.sqrt() - 1.0) / 2.0, 1e-15));
    }
    #[test]
    fn r2_is_the_two_dimensional_generators_lattice() {
        // The lattice steps by R_2's own generators, φ₂⁻¹ and φ₂⁻², from ½.
        let alpha = golden_generators(2);
        for (x, y) in [(0, 0), (3, 5), (17, 2), (63, 63)] {
            let want = (0.5 + x as f64 * alpha[0] + y as f64 * alpha[1]).fract();
            assert!(close(r2(x, y), want, 1e-12), "({x}, {y})");
        }
    }
}
