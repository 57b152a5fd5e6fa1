//! Owen scrambling of the van der Corput sequence, by hashing.

/// A 32-bit integer hash (Wellons' lowbias32).
pub(crate) fn hash(mut x: u32) -> u32 {
    x ^= x >> 16;
    x = x.wrapping_mul(0x7feb_352d);
    x ^= x >> 15;
    x = x.wrapping_mul(0x846c_a68b);
    x ^= x >> 16;
    x
}

/// Laine and Karras's nested uniform scramble of the bit-reversed `i`
/// (Burley 2020, "Practical Hash-based Owen Scrambling"): the result, bit
/// reversed, is an Owen-scrambled van der Corput point.
pub(crate) fn owen_scramble(mut x: u32, seed: u32) -> u32 {
    x = x.wrapping_add(seed);
    x ^= x.wrapping_mul(0x6c50_b47c);
    x ^= x.wrapping_mul(0xb82f_1e52);
    x ^= x.wrapping_mul(0xc7af_e638);
    x ^= x.wrapping_mul(0x8d22_f6e6);
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hashes_are_the_published_ones() {
        // lowbias32 and the Laine–Karras permutation, computed apart from this code
        // (Python, with the constants of Wellons and of Burley 2020).
        assert_eq!(hash(0), 0);
        assert_eq!(hash(1), 0x6889_90c0);
        assert_eq!(hash(2), 0xd113_2181);
        assert_eq!(hash(0x9e37_79b9), 0x01fc_e552);
        assert_eq!(owen_scramble(0, 0x1234_5678), 0xf3e3_ac58);
        assert_eq!(owen_scramble(1, 0x1234_5678), 0xd05f_889d);
        assert_eq!(owen_scramble(5, 0x1234_5678), 0xe70c_4d49);
        // A nested scramble keeps van der Corput's strata: the first 2^k points,
        // bit reversed, fall one in each of 2^k equal intervals.
        for seed in [0, 0x1234_5678, hash(7)] {
            let mut top: Vec<u32> = (0..32)
                .map(|f| owen_scramble(f, seed).reverse_bits() >> 27)
                .collect();
            top.sort_unstable();
            assert_eq!(top, (0..32).collect::<Vec<u32>>(), "seed {seed:#x}");
        }
    }
}
