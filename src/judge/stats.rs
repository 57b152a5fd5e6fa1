//! Summaries of per-pixel colour differences: mean, 99th percentile, maximum.

use serde::Serialize;

/// Mean, 99th percentile and maximum of a set of ΔE values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stats {
    /// Mean CIEDE2000.
    pub mean: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Maximum.
    pub max: f64,
}

impl Stats {
    /// Summarise non-negative values stored as f32 (not empty), as [`Stats::of`]
    /// would, without sorting a copy: the mean is summed in f64 and the p99
    /// found by counting over the values' bit patterns.
    pub fn of_f32(values: &[f32]) -> Stats {
        let n = values.len();
        let mean = values.iter().map(|&v| f64::from(v)).sum::<f64>() / n as f64;
        let rank = ((0.99 * n as f64).ceil() as usize).clamp(1, n) - 1;
        let max = values.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        Stats {
            mean,
            p99: f64::from(nth_non_negative(values, rank)),
            max: f64::from(max),
        }
    }

    /// Summarise `values` (not empty).
    pub fn of(values: &[f64]) -> Stats {
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let mean = sorted.iter().sum::<f64>() / sorted.len() as f64;
        let rank = ((0.99 * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1;
        Stats {
            mean,
            p99: sorted[rank],
            max: sorted[sorted.len() - 1],
        }
    }
}

/// The `rank`-th smallest (from 0) of non-negative, non-NaN `values`.
///
/// The bit patterns of non-negative floats sort as their values, so two passes
/// that count the upper and then the lower 16 bits find it in linear time and
/// constant memory, where sorting would copy every value.
fn nth_non_negative(values: &[f32], rank: usize) -> f32 {
    let mut counts = vec![0usize; 1 << 16];
    for v in values {
        counts[(v.to_bits() >> 16) as usize] += 1;
    }
    let mut below = 0;
    let high = counts
        .iter()
        .position(|&c| {
            let found = below + c > rank;
            if !found {
                below += c;
            }
            found
        })
        .expect("rank is below the number of values");
    counts.iter_mut().for_each(|c| *c = 0);
    for v in values {
        let bits = v.to_bits();
        if (bits >> 16) as usize == high {
            counts[(bits & 0xffff) as usize] += 1;
        }
    }
    let mut seen = below;
    let low = counts
        .iter()
        .position(|&c| {
            let found = seen + c > rank;
            if !found {
                seen += c;
            }
            found
        })
        .expect("the rank lies in this bucket");
    f32::from_bits(((high as u32) << 16) | low as u32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_take_the_rank_ceil_99_percent() {
        // 1, 2, …, n in a scrambled order: the 99th percentile is the value of
        // rank ⌈0.99·n⌉ (from 1), so n = 100 gives 99 and n = 101 gives 100.
        for (n, p99) in [
            (1, 1.0),
            (2, 2.0),
            (10, 10.0),
            (100, 99.0),
            (101, 100.0),
            (200, 198.0),
            (1000, 990.0),
        ] {
            let values: Vec<f64> = (0..n).map(|i| ((i * 37) % n + 1) as f64).collect();
            let stats = Stats::of(&values);
            assert_eq!(stats.p99, p99, "n = {n}");
            assert_eq!(stats.max, n as f64, "n = {n}");
            assert_eq!(stats.mean, (n + 1) as f64 / 2.0, "n = {n}");
        }
        let stats = Stats::of(&[0.5, 4.0, 0.25, 1.25]);
        assert_eq!((stats.mean, stats.p99, stats.max), (1.5, 4.0, 4.0));
    }

    #[test]
    fn f32_stats_match_the_sorted_ones() {
        // Zeros, ties, values across many binary exponents, and a large count.
        let values: Vec<f32> = (0..20_011u32)
            .map(|i| match i % 7 {
                0 => 0.0,
                1 => 2.5,
                _ => ((i.wrapping_mul(2_654_435_761) >> 8) as f32 / 1e5).powi(2),
            })
            .collect();
        let wide: Vec<f64> = values.iter().map(|&v| f64::from(v)).collect();
        for n in [1, 2, 3, 99, 100, 101, 1000, values.len()] {
            let (narrow, exact) = (Stats::of_f32(&values[..n]), Stats::of(&wide[..n]));
            assert_eq!(narrow.p99, exact.p99, "{n}");
            assert_eq!(narrow.max, exact.max, "{n}");
            assert!(
                (narrow.mean - exact.mean).abs() <= 1e-12 * exact.mean.max(1.0),
                "{n}"
            );
        }
    }
}
