//! Sobol' points and the random draws of `starts` and `sobol`.

use super::SETS;

/// A 64-bit linear congruential generator (Knuth's MMIX constants): the
/// random choices of `starts` and `sobol`.
pub(super) struct Lcg(pub(super) u64);

impl Lcg {
    pub(super) fn next(&mut self) -> u32 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 32) as u32
    }
}

/// Each frame's rank among `values`: the stratum it samples.
fn ranks(values: &[u32]) -> Vec<usize> {
    let mut v: Vec<(u32, usize)> = values.iter().copied().zip(0..).collect();
    v.sort();
    let mut slots = vec![0; values.len()];
    for (rank, &(_, f)) in v.iter().enumerate() {
        slots[f] = rank;
    }
    slots
}

/// Joe and Kuo's direction numbers (new-joe-kuo-6.21201, dimensions 2–8):
/// (s, a, m_1…m_s); dimension 1 is the van der Corput sequence.
const JOE_KUO: [(usize, u32, &[u32]); 7] = [
    (1, 0, &[1]),
    (2, 1, &[1, 3]),
    (3, 1, &[1, 3, 1]),
    (3, 2, &[1, 1, 1]),
    (4, 1, &[1, 1, 3, 3]),
    (4, 4, &[1, 3, 5, 13]),
    (5, 2, &[1, 1, 5, 5, 17]),
];

/// The first 32 direction numbers of Sobol' dimension `dim` (0-based).
fn directions(dim: usize) -> [u32; 32] {
    let mut v = [0u32; 32];
    if dim == 0 {
        for (k, d) in v.iter_mut().enumerate() {
            *d = 1 << (31 - k);
        }
        return v;
    }
    let (s, a, m0) = JOE_KUO[dim - 1];
    let mut m: Vec<u32> = m0.to_vec();
    for k in s..32 {
        let mut x = m[k - s] ^ (m[k - s] << s);
        for i in 1..s {
            if (a >> (s - 1 - i)) & 1 == 1 {
                x ^= m[k - i] << i;
            }
        }
        m.push(x);
    }
    for (k, d) in v.iter_mut().enumerate() {
        *d = m[k] << (31 - k);
    }
    v
}

/// Bin n's slots: the ranks of Sobol' dimension n, each dimension XORed with
/// a random digital shift unless `seed` is 0.
pub(super) fn sobol(bins: usize, seed: u32) -> Vec<Vec<usize>> {
    let mut random = Lcg(u64::from(seed));
    (0..bins)
        .map(|n| {
            let v = directions(n);
            let shift = if seed == 0 { 0 } else { random.next() };
            let values: Vec<u32> = (0..SETS)
                .map(|f| {
                    (0..32)
                        .filter(|k| (f >> k) & 1 == 1)
                        .fold(shift, |x, k| x ^ v[k])
                })
                .collect();
            ranks(&values)
        })
        .collect()
}
