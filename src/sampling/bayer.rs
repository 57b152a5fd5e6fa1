//! The 8×8 Bayer (ordered dither) matrix.

/// The 8×8 Bayer matrix's entry / 64, built by bit interleaving.
pub(crate) fn bayer(x: usize, y: usize) -> f64 {
    let (mut v, mut x, mut y) = (0, x, y);
    for _ in 0..3 {
        let xor = (x ^ y) & 1;
        v = (v << 2) | (xor << 1) | (y & 1);
        x >>= 1;
        y >>= 1;
    }
    // The first (finest) level lands in the most significant pair, so
    // neighbouring pixels differ most.
    v as f64 / 64.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bayer_is_the_published_matrix() {
        // The first two rows of the 8×8 Bayer matrix (Bayer 1973; as in
        // Ulichney, "Digital Halftoning", 1987).
        let row = |y: usize| {
            (0..8)
                .map(|x| (bayer(x, y) * 64.0) as u32)
                .collect::<Vec<_>>()
        };
        assert_eq!(row(0), [0, 32, 8, 40, 2, 34, 10, 42]);
        assert_eq!(row(1), [48, 16, 56, 24, 50, 18, 58, 26]);
        let mut all: Vec<u32> = (0..64)
            .map(|i| (bayer(i % 8, i / 8) * 64.0) as u32)
            .collect();
        all.sort();
        assert_eq!(all, (0..64).collect::<Vec<_>>());
    }
}
