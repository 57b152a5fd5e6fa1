//! Temporal sequences of the spectral method: each frame samples one stratum of
//! every bin, and the frame average tends to the per-nanometre limit. The
//! tuning types are in `scheme.rs`, the strata and matrices of one sequence in
//! `sequence.rs`, the fitted orders in the generated `fitted.rs`.

use super::basis_of;
use super::placement::Placement;
use super::response::Response;
use super::scheme::FrameScheme;
use super::sequence::Sequence;
use crate::colour::grid::VisibleGrid;
use crate::config::Config;
use crate::error::Error;
use crate::methods::{Method, Spectral};
use crate::table::Table;

/// The per-nanometre limit of `config`'s basis ([`basis_of`]) and observer:
/// one bin, with its own matrix and offset, per nanometre of 380–780 nm (what
/// the method tends to as N grows).
pub fn per_nanometre(config: &Config) -> Result<Table, Error> {
    let config = Config {
        method: Method::Spectral(Spectral {
            basis: Some(basis_of(config)),
            frames: 1,
        }),
        samples: 400,
        ..config.clone()
    };
    let response = Response::new(&config)?;
    let edges: Vec<f64> = (0..=400)
        .map(|i| VisibleGrid::RANGE_NM.0 + i as f64)
        .collect();
    Ok(response.table(&config, &edges))
}

/// Build the table of `config` (validated first) with the spectral method and
/// the default placement.
///
/// (The first frame of its temporal sequence when it has several frames.)
pub(crate) fn generate_frame(config: &Config, frame: usize) -> Result<Table, Error> {
    generate_frame_with(config, frame, FrameScheme::DEFAULT)
}

/// Frame `frame` of `config`'s temporal sequence built with `scheme`; a single
/// frame is the single-set table whatever the scheme.
pub(crate) fn generate_frame_with(
    config: &Config,
    frame: usize,
    scheme: FrameScheme,
) -> Result<Table, Error> {
    config.validate()?;
    let response = Response::new(config)?;
    let placement = Placement::default_for(&response, config.samples);
    let frames = config.method.frames();
    if frames <= 1 {
        return Ok(response.table_at(config, &placement.edges, placement.wavelengths.as_deref()));
    }
    let sequence = Sequence::new(&response, &placement.edges, frames, scheme);
    let slots: Vec<usize> = sequence
        .all_slots()
        .iter()
        .map(|bin| bin[frame % frames])
        .collect();
    Ok(sequence.frame(config, &slots))
}

/// Every frame of `config`'s temporal sequence ([`Method::frames`] tables).
pub(crate) fn generate_frames(config: &Config) -> Result<Vec<Table>, Error> {
    generate_frames_with(config, FrameScheme::DEFAULT)
}

/// Every frame of `config`'s temporal sequence built with `scheme`.
pub fn generate_frames_with(config: &Config, scheme: FrameScheme) -> Result<Vec<Table>, Error> {
    Ok(frames_with_slots(config, scheme, None)?.1)
}

/// The frames of `config`'s temporal sequence when bin n samples stratum
/// `slots[n][f]` in frame f, built with `scheme`'s strata and correction: for
/// searching orders that no [`Order`](super::scheme::Order) generates. `None` takes `scheme`'s own
/// order. Returned with the frames: every bin's slots under that order (one
/// row of M values per bin). A single frame is the single-set table whatever
/// the slots.
///
/// # Panics
///
/// If `slots` has fewer rows than `config` has bins, or a row fewer than M
/// values. A row should be a permutation of 0…M − 1, so that the frames
/// visit every stratum once; values are read modulo M.
pub fn frames_with_slots(
    config: &Config,
    scheme: FrameScheme,
    slots: Option<&[Vec<usize>]>,
) -> Result<(Vec<Vec<usize>>, Vec<Table>), Error> {
    config.validate()?;
    let response = Response::new(config)?;
    let placement = Placement::default_for(&response, config.samples);
    let frames = config.method.frames();
    if frames <= 1 {
        let single = response.table_at(config, &placement.edges, placement.wavelengths.as_deref());
        return Ok((vec![vec![0]; placement.edges.len() - 1], vec![single]));
    }
    let sequence = Sequence::new(&response, &placement.edges, frames, scheme);
    let own = sequence.all_slots();
    let slots = slots.unwrap_or(&own);
    let tables = (0..frames)
        .map(|f| {
            let frame: Vec<usize> = slots[..own.len()]
                .iter()
                .map(|bin| bin[f] % frames)
                .collect();
            sequence.frame(config, &frame)
        })
        .collect();
    Ok((own, tables))
}

#[cfg(test)]
mod tests {
    use super::super::fitted::{FITTED_FRAMES, FITTED_SLOTS};
    use super::super::placement::exponents_for;
    use super::super::scheme::{Correction, Order, Strata};
    use super::*;
    use crate::choice::Choice;
    use crate::colour::matrix::Mat3;
    use crate::colour::value::Xyz;

    fn close(a: f64, b: f64, tolerance: f64) -> bool {
        (a - b).abs() <= tolerance
    }

    fn with_frames(samples: usize, frames: usize) -> Config {
        Config {
            method: Method::Spectral(Spectral {
                frames,
                ..Spectral::default()
            }),
            ..Config::spectral(samples)
        }
    }

    fn scheme(strata: Strata, order: Order, correction: Correction) -> FrameScheme {
        FrameScheme {
            strata,
            order,
            correction,
        }
    }

    /// The response and default bins of N = 4 with `frames` frames.
    fn fixture(frames: usize) -> (Response, Vec<f64>) {
        fixture_bins(4, frames)
    }

    fn fixture_bins(bins: usize, frames: usize) -> (Response, Vec<f64>) {
        let response = Response::new(&with_frames(bins, frames)).unwrap();
        let edges = Placement::default_for(&response, bins).edges;
        (response, edges)
    }

    #[test]
    fn a_frame_built_alone_is_the_same_frame_of_the_sequence() {
        let config = with_frames(4, 16);
        for order in Order::ALL {
            for correction in [Correction::Fixed, Correction::Others] {
                let s = scheme(Strata::Sensitivity, order, correction);
                let tables = generate_frames_with(&config, s).unwrap();
                assert_eq!(tables.len(), 16);
                for (f, table) in tables.iter().enumerate() {
                    assert_eq!(
                        &generate_frame_with(&config, f, s).unwrap(),
                        table,
                        "{s:?} {f}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_fitted_order_is_its_table_and_golden_elsewhere() {
        let golden = scheme(Strata::Sensitivity, Order::Golden, Correction::Others);
        let fitted = scheme(Strata::Sensitivity, Order::Fitted, Correction::Others);
        for table in FITTED_SLOTS {
            let (bins, frames) = (table.len(), FITTED_FRAMES);
            let (response, edges) = fixture_bins(bins, frames);
            let f = Sequence::new(&response, &edges, frames, fitted).all_slots();
            for n in 0..bins {
                let want: Vec<usize> = table[n].iter().map(|&s| usize::from(s)).collect();
                assert_eq!(f[n], want, "bin {n} of N = {bins}");
                let mut visited = f[n].clone();
                visited.sort_unstable();
                assert_eq!(visited, (0..frames).collect::<Vec<_>>());
            }
            let g = Sequence::new(&response, &edges, frames, golden).all_slots();
            assert_ne!(f, g);
        }
        // Elsewhere it is Golden.
        for (bins, frames) in [(4, 8), (5, 16), (8, 64), (16, 16)] {
            let (response, edges) = fixture_bins(bins, frames);
            assert_eq!(
                Sequence::new(&response, &edges, frames, fitted).all_slots(),
                Sequence::new(&response, &edges, frames, golden).all_slots()
            );
        }
    }

    #[test]
    fn the_fitted_correction_is_the_mean_where_the_order_is_fitted_and_others_elsewhere() {
        let at = |bins: usize, frames: usize, correction: Correction| {
            let s = scheme(Strata::Sensitivity, Order::Fitted, correction);
            generate_frames_with(&with_frames(bins, frames), s).unwrap()
        };
        for (bins, frames) in [(4, 16), (8, 16)] {
            let fitted = at(bins, frames, Correction::Fitted);
            assert_eq!(fitted, at(bins, frames, Correction::Mean));
            let (others, right) = (
                at(bins, frames, Correction::Others),
                at(bins, frames, Correction::Right),
            );
            for f in 0..frames {
                for n in 0..bins {
                    let (a, b) = (others[f].samples[n].matrix, right[f].samples[n].matrix);
                    let mean = fitted[f].samples[n].matrix;
                    assert!(mean.max_abs_diff(&((a + b) * 0.5)) < 1e-15, "{f} {n}");
                    // The two corrections differ, so the mean is neither.
                    assert!(a.max_abs_diff(&b) > 1e-4, "{f} {n}");
                    assert_eq!(fitted[f].samples[n].offset, others[f].samples[n].offset);
                }
            }
        }
        for (bins, frames) in [(4, 8), (5, 16), (8, 64), (16, 16)] {
            assert_eq!(
                at(bins, frames, Correction::Fitted),
                at(bins, frames, Correction::Others),
                "N = {bins}, M = {frames}"
            );
        }
    }

    #[test]
    fn every_order_visits_every_stratum_once_per_cycle() {
        // Ranks of the orders' values, worked out apart from this code.
        let cases: [(Order, usize, [&[usize]; 4]); 5] = [
            (Order::Shared, 4, [&[0, 2, 1, 3]; 4]),
            (
                Order::Rotated,
                4,
                [&[0, 2, 1, 3], &[2, 0, 3, 1], &[0, 2, 1, 3], &[3, 1, 0, 2]],
            ),
            (
                Order::Golden,
                4,
                [&[3, 2, 1, 0], &[1, 0, 3, 2], &[2, 0, 3, 1], &[2, 0, 3, 1]],
            ),
            (
                Order::Golden,
                5,
                [
                    &[3, 2, 1, 0, 4],
                    &[2, 0, 4, 3, 1],
                    &[3, 1, 4, 2, 0],
                    &[2, 0, 3, 1, 4],
                ],
            ),
            (
                Order::Scrambled,
                5,
                [
                    &[1, 4, 0, 3, 2],
                    &[1, 3, 2, 4, 0],
                    &[2, 4, 0, 3, 1],
                    &[1, 3, 2, 4, 0],
                ],
            ),
        ];
        for (order, frames, want) in cases {
            let s = scheme(Strata::Sensitivity, order, Correction::Others);
            let (response, edges) = fixture(frames);
            let sequence = Sequence::new(&response, &edges, frames, s);
            let all = sequence.all_slots();
            for n in 0..4 {
                assert_eq!(all[n], want[n], "{order:?} M = {frames}, bin {n}");
            }
        }
        let s = scheme(Strata::Sensitivity, Order::Shared, Correction::Others);
        let (response, edges) = fixture(8);
        let sequence = Sequence::new(&response, &edges, 8, s);
        assert_eq!(sequence.all_slots()[0], [0, 4, 2, 6, 1, 5, 3, 7]);
    }

    #[test]
    fn strata_cut_each_bin_into_equal_shares() {
        let frames = 5;
        for strata in Strata::ALL {
            let s = scheme(strata, Order::Golden, Correction::Others);
            let (response, edges) = fixture(frames);
            let sequence = Sequence::new(&response, &edges, frames, s);
            let (alpha, beta) = exponents_for(4 * frames);
            let density = response.placement_density(alpha, beta);
            for n in 0..4 {
                let (a, b) = (sequence.edge_t[n], sequence.edge_t[n + 1]);
                let share = |(t0, t1): (f64, f64)| -> f64 {
                    match strata {
                        Strata::Sensitivity => {
                            let c = &sequence.cumulative;
                            (c.weight_at(t1) - c.weight_at(t0)) / (c.weight_at(b) - c.weight_at(a))
                        }
                        Strata::Width => (t1 - t0) / (b - a),
                        Strata::Density => {
                            // Σ of the density over the cells, fractions at the ends.
                            let part = |t: f64| -> f64 {
                                let whole = t.floor() as usize;
                                density[..whole].iter().sum::<f64>()
                                    + density.get(whole).map_or(0.0, |d| d * t.fract())
                            };
                            (part(t1) - part(t0)) / (part(b) - part(a))
                        }
                    }
                };
                let mut start = a;
                for j in 0..frames {
                    let (t0, t1) = sequence.stratum(n, j);
                    assert!(close(t0, start, 1e-9), "{strata:?} bin {n} stratum {j}");
                    let got = share((t0, t1));
                    assert!(
                        close(got, 0.2, 1e-9),
                        "{strata:?} bin {n} stratum {j}: {got}"
                    );
                    start = t1;
                }
                assert!(close(start, b, 1e-9));
            }
        }
        // Equal-sensitivity bounds are the bin's sensitivity quantiles (to a cell).
        let s = FrameScheme::DEFAULT;
        let (response, edges) = fixture(frames);
        let sequence = Sequence::new(&response, &edges, frames, s);
        for j in 1..frames {
            let (t, _) = sequence.stratum(2, j);
            let q = response.sensitivity_quantile(edges[2], edges[3], j as f64 / 5.0);
            assert!(close(Sequence::nm(t), q, 0.1), "{} {q}", Sequence::nm(t));
        }
    }

    #[test]
    fn a_bin_that_sees_nothing_is_cut_into_equal_widths() {
        let config = with_frames(3, 4);
        let mut response = Response::new(&config).unwrap();
        for (l, s) in response.lambda.iter().zip(&mut response.sensitivity) {
            if (480.0..580.0).contains(l) {
                *s = 0.0;
            }
        }
        let edges = [380.0, 480.0, 580.0, 780.0];
        let sequence = Sequence::new(&response, &edges, 4, FrameScheme::DEFAULT);
        assert_eq!(sequence.stratum(1, 0), (1000.0, 1250.0));
        assert_eq!(sequence.stratum(1, 1), (1250.0, 1500.0));
        assert_eq!(sequence.stratum(1, 3), (1750.0, 2000.0));
        // Its samples sit at the middle of their strata.
        let frame = sequence.frame(&config, &[0, 1, 0]);
        let s = &frame.samples[1];
        let middle = response.offset_at_wavelength(517.5);
        assert!(close(s.offset, middle, 1e-12), "{s:?}");
        assert!((505.0..=530.0).contains(&s.wavelength_nm), "{s:?}");
    }

    #[test]
    fn each_correction_makes_a_frame_sum_to_the_identity_as_designed() {
        let (response, edges) = fixture(4);
        // Frame matrices equal to the bins' but for a residual d in bin 1.
        let d = Mat3([
            [0.01, -0.02, 0.003],
            [0.0, 0.015, -0.01],
            [0.004, 0.0, -0.02],
        ]);
        for &correction in Correction::ALL {
            let s = scheme(Strata::Sensitivity, Order::Golden, correction);
            let sequence = Sequence::new(&response, &edges, 4, s);
            let bin = &sequence.bin_matrix;
            let share = &sequence.share;
            let mut raw = bin.clone();
            raw[1] += d;
            let out = sequence.correct(&raw);
            let total: Mat3 = out.iter().copied().sum();
            assert!(
                total.max_abs_diff(&Mat3::IDENTITY) < 1e-12,
                "{correction:?}"
            );
            let inverse = (Mat3::IDENTITY + d).inverse().unwrap();
            let right: Vec<Mat3> = raw.iter().map(|k| *k * inverse).collect();
            let others: Vec<Mat3> = (0..4)
                .map(|n| match n {
                    1 => raw[1],
                    _ => raw[n] - d * (share[n] / (1.0 - share[1])),
                })
                .collect();
            let want: Vec<Mat3> = match correction {
                Correction::Fixed => bin.clone(),
                Correction::Right => right,
                Correction::Left => raw.iter().map(|k| inverse * *k).collect(),
                Correction::Shared => (0..4).map(|n| raw[n] - d * share[n]).collect(),
                // Four frames: no fitted table, so the fitted correction is Others.
                Correction::Others | Correction::Fitted => others,
                Correction::Mean => (0..4).map(|n| (others[n] + right[n]) * 0.5).collect(),
                Correction::Neighbours => (0..4)
                    .map(|n| match n {
                        0 | 2 => raw[n] - d * (share[n] / (share[0] + share[2])),
                        _ => raw[n],
                    })
                    .collect(),
            };
            for n in 0..4 {
                assert!(
                    out[n].max_abs_diff(&want[n]) < 1e-12,
                    "{correction:?} bin {n}"
                );
            }
        }
        // The last bin's only neighbour takes all of its residual.
        let s = scheme(Strata::Sensitivity, Order::Golden, Correction::Neighbours);
        let sequence = Sequence::new(&response, &edges, 4, s);
        let mut raw = sequence.bin_matrix.clone();
        raw[3] += d;
        let out = sequence.correct(&raw);
        assert!(out[2].max_abs_diff(&(raw[2] - d)) < 1e-12);
        assert!(out[0].max_abs_diff(&raw[0]) < 1e-15);
    }

    #[test]
    fn the_bins_share_the_sensitivity_and_their_matrices_sum_to_the_identity() {
        let (response, edges) = fixture(4);
        let sequence = Sequence::new(&response, &edges, 4, FrameScheme::DEFAULT);
        let total: f64 = sequence.share.iter().sum();
        assert!(close(total, 1.0, 1e-12));
        // The fitted N = 4 bins, 380–479.24–540.12–584.95–780 nm, from the response.
        let weight = |lo: f64, hi: f64| -> f64 {
            let cells = response.lambda.iter().zip(&response.sensitivity);
            cells
                .filter(|(l, _)| **l >= lo && **l < hi)
                .map(|c| c.1)
                .sum()
        };
        let all = weight(380.0, 780.0);
        let first = weight(380.0, 479.24) / all;
        assert!(
            close(sequence.share[0], first, 2e-4),
            "{:?} {first}",
            sequence.share
        );
        let bins: Mat3 = sequence.bin_matrix.iter().copied().sum();
        assert!(bins.max_abs_diff(&Mat3::IDENTITY) < 1e-12);
        let single = response.table(&with_frames(4, 1), &edges);
        for (m, s) in sequence.bin_matrix.iter().zip(&single.samples) {
            assert!(m.max_abs_diff(&s.matrix) < 1e-3, "{m:?} {:?}", s.matrix);
        }
    }

    #[test]
    fn frames_sum_to_the_identity_and_average_to_the_bins() {
        let frames = 4;
        for correction in [
            Correction::Shared,
            Correction::Others,
            Correction::Neighbours,
        ] {
            let s = scheme(Strata::Sensitivity, Order::Golden, correction);
            let config = with_frames(4, frames);
            let tables = generate_frames_with(&config, s).unwrap();
            assert_eq!(tables.len(), frames);
            let response = Response::new(&config).unwrap();
            let edges = Placement::default_for(&response, 4).edges;
            let sequence = Sequence::new(&response, &edges, frames, s);
            let white: Xyz = response.white_xyz.iter().copied().sum();
            for table in &tables {
                assert!(
                    table.sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12,
                    "{correction:?}"
                );
                let sum: Mat3 = table.samples.iter().map(|s| s.matrix).sum();
                assert!(sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12, "{correction:?}");
                for k in 0..3 {
                    assert!(close(table.xyz_weight_sum[k], white.0[k], 1e-9));
                }
            }
            for n in 0..4 {
                let mean = tables.iter().map(|t| t.samples[n].matrix).sum::<Mat3>() * 0.25;
                let bin = sequence.bin_matrix[n];
                assert!(mean.max_abs_diff(&bin) < 1e-12, "{correction:?} bin {n}");
            }
        }
    }

    #[test]
    fn a_frames_samples_sit_in_their_strata() {
        let frames = 4;
        let config = with_frames(4, frames);
        let response = Response::new(&config).unwrap();
        let edges = Placement::default_for(&response, 4).edges;
        let sequence = Sequence::new(&response, &edges, frames, FrameScheme::DEFAULT);
        let slots = [3, 1, 0, 2];
        let frame = sequence.frame(&config, &slots);
        for (n, s) in frame.samples.iter().enumerate() {
            let (t0, t1) = sequence.stratum(n, slots[n]);
            let (lo, hi) = (Sequence::nm(t0), Sequence::nm(t1));
            assert_eq!(s.index, n);
            assert!(lo >= edges[n] - 1e-9 && hi <= edges[n + 1] + 1e-9);
            assert!(
                (lo..=hi).contains(&s.wavelength_nm),
                "bin {n}: {s:?} in {lo}–{hi}"
            );
            // The offset is the stratum's sensitivity-weighted mean of u, the
            // cells at its ends counted by the part of them it covers.
            let (mut w, mut wu) = (0.0, 0.0);
            for i in 0..response.lambda.len() {
                let cover = (t1.min(i as f64 + 1.0) - t0.max(i as f64)).max(0.0);
                w += cover * response.sensitivity[i];
                wu += cover * response.sensitivity[i] * response.offset[i];
            }
            assert!(
                close(s.offset, wu / w, 1e-12),
                "bin {n}: {} {}",
                s.offset,
                wu / w
            );
            assert!(close(
                response.offset_at_wavelength(s.wavelength_nm),
                s.offset,
                1e-9
            ));
            // The weight is the bin's width, the XYZ weight the bin's white.
            assert!(close(s.weight, edges[n + 1] - edges[n], 1e-12));
            let single = response.table(&config, &edges);
            for k in 0..3 {
                assert!(close(
                    s.xyz_weight[k],
                    single.samples[n].xyz_weight[k],
                    1e-3
                ));
            }
        }
        // The stratum's matrix stands for the whole bin: M times its share.
        let s = scheme(Strata::Sensitivity, Order::Golden, Correction::Right);
        let sequence = Sequence::new(&response, &edges, frames, s);
        let frame = sequence.frame(&config, &[0, 0, 0, 0]);
        let c = &sequence.cumulative;
        let (t0, t1) = sequence.stratum(0, 0);
        let raw: Vec<Mat3> = (0..4)
            .map(|n| {
                let (a, b) = sequence.stratum(n, 0);
                (c.matrix_at(b) - c.matrix_at(a)) * 4.0 * sequence.correction
            })
            .collect();
        let inverse = raw.iter().copied().sum::<Mat3>().inverse().unwrap();
        assert!(frame.samples[0].matrix.max_abs_diff(&(raw[0] * inverse)) < 1e-12);
        assert!(t1 > t0);
    }

    #[test]
    fn fixed_frames_keep_the_bins_matrices_and_move_the_sample() {
        let frames = 4;
        let config = with_frames(4, frames);
        for strata in [Strata::Sensitivity, Strata::Width] {
            let s = scheme(strata, Order::Shared, Correction::Fixed);
            let tables = generate_frames_with(&config, s).unwrap();
            let response = Response::new(&config).unwrap();
            let edges = Placement::default_for(&response, 4).edges;
            let single = response.table(&config, &edges);
            // Frame 1 samples stratum 2 of every bin (van der Corput's ranks 0 2 1 3):
            // the quantile 5/8 of its sensitivity, or of its width.
            for (n, s) in tables[1].samples.iter().enumerate() {
                assert!(s.matrix.max_abs_diff(&single.samples[n].matrix) < 1e-12);
                let (lo, hi) = (edges[n], edges[n + 1]);
                let want = match strata {
                    Strata::Width => lo + 0.625 * (hi - lo),
                    _ => response.sensitivity_quantile(lo, hi, 0.625),
                };
                assert!(close(s.wavelength_nm, want, 1e-9), "{strata:?} bin {n}");
            }
        }
    }

    #[test]
    fn a_frame_is_its_place_in_the_sequence_and_one_frame_is_the_single_set() {
        let config = with_frames(4, 3);
        let all = generate_frames(&config).unwrap();
        for f in 0..7 {
            let one = generate_frame(&config, f).unwrap();
            assert_eq!(one.samples, all[f % 3].samples, "frame {f}");
        }
        assert_ne!(all[0].samples, all[1].samples);
        let single = with_frames(4, 1);
        let table = generate_frame(&single, 5).unwrap();
        let response = Response::new(&single).unwrap();
        let placement = Placement::default_for(&response, 4);
        let want = response.table_at(&single, &placement.edges, placement.wavelengths.as_deref());
        assert_eq!(table.samples, want.samples);
        assert_eq!(generate_frames(&single).unwrap()[0].samples, want.samples);
        // Both refuse what validation refuses.
        let bad = with_frames(0, 3);
        assert!(generate_frame(&bad, 0).is_err());
        assert!(generate_frames(&bad).is_err());
    }

    #[test]
    fn the_per_nanometre_limit_has_a_bin_per_nanometre() {
        let table = per_nanometre(&with_frames(4, 3)).unwrap();
        assert_eq!(table.samples.len(), 400);
        assert_eq!(table.config.samples, 400);
        assert_eq!(table.config.method.frames(), 1);
        for (i, s) in table.samples.iter().enumerate() {
            assert!(close(s.weight, 1.0, 1e-9));
            let lo = 380.0 + i as f64;
            assert!((lo..=lo + 1.0).contains(&s.wavelength_nm), "{i}: {s:?}");
        }
        assert!(table.sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12);
        // The basis is the configuration's.
        let fitted = Config {
            method: Method::Spectral(Spectral {
                basis: Some(crate::colour::basis::Basis::Fitted),
                frames: 1,
            }),
            ..Config::spectral(4)
        };
        let other = per_nanometre(&fitted).unwrap();
        assert!(
            other.samples[200]
                .matrix
                .max_abs_diff(&table.samples[200].matrix)
                > 1e-4
        );
    }
}
