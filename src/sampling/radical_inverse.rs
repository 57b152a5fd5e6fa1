//! Radical inverses: the van der Corput sequence in base 2 and, in any base,
//! the coordinates of the Halton sequence.

/// The base-2 radical inverse of `i` (the van der Corput sequence), in [0, 1).
pub(crate) fn van_der_corput(i: u32) -> f64 {
    f64::from(i.reverse_bits()) / 4_294_967_296.0
}

// The judge's TAA model is its only user.
#[cfg(any(test, feature = "judge"))]
/// Element `index` (from 1) of the van der Corput sequence in `base`: one
/// coordinate of the Halton sequence.
pub(crate) fn halton(mut index: usize, base: usize) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while index > 0 {
        f /= base as f64;
        r += f * (index % base) as f64;
        index /= base;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_radical_inverse_reverses_the_binary_digits() {
        let cases = [
            (0, 0.0),
            (1, 0.5),
            (2, 0.25),
            (3, 0.75),
            (6, 0.375),
            (11, 0.8125),
        ];
        for (i, want) in cases {
            assert_eq!(van_der_corput(i), want, "{i}");
        }
        assert!(van_der_corput(u32::MAX) < 1.0);
    }
    #[test]
    fn halton_is_the_van_der_corput_sequence() {
        let base2: Vec<f64> = (1..=8).map(|i| halton(i, 2)).collect();
        assert_eq!(base2, [0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875, 0.0625]);
        let base3: Vec<f64> = (1..=4).map(|i| halton(i, 3)).collect();
        let want = [1.0 / 3.0, 2.0 / 3.0, 1.0 / 9.0, 4.0 / 9.0];
        for (g, w) in base3.iter().zip(want) {
            assert!((g - w).abs() < 1e-15);
        }
    }
}
