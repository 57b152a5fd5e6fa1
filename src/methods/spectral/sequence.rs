//! One temporal sequence of the spectral method: its strata, the stratum each
//! frame samples in each bin, and each frame's corrected matrices.

use super::cumulative::{Cumulative, position_of, running_at};
use super::fitted::{FITTED_FRAMES, FITTED_SLOTS};
use super::placement::exponents_for;
use super::response::{Response, STEP_NM};
use super::scheme::{Correction, FrameScheme, Order, Strata};
use crate::colour::grid::VisibleGrid;
use crate::colour::matrix::Mat3;
use crate::colour::value::Xyz;
use crate::config::Config;
use crate::sampling::owen::{hash, owen_scramble};
use crate::sampling::radical_inverse::van_der_corput;
use crate::sampling::roberts::{GOLDEN, golden_generators};
use crate::table::{Sample, Table};

/// The strata and matrices of one temporal sequence.
pub(super) struct Sequence<'a> {
    pub(super) response: &'a Response,
    pub(super) cumulative: Cumulative,
    pub(super) scheme: FrameScheme,
    pub(super) frames: usize,
    /// Bin edges, nm, and as grid positions.
    pub(super) edges: Vec<f64>,
    pub(super) edge_t: Vec<f64>,
    /// (Σ over all cells)⁻¹: the single table's residual correction.
    pub(super) correction: Mat3,
    /// Each bin's matrix K_n, corrected.
    pub(super) bin_matrix: Vec<Mat3>,
    /// Each bin's share of the sensitivity.
    pub(super) share: Vec<f64>,
    /// Low-discrepancy generators of [`Order::Golden`], one per bin.
    pub(super) alpha: Vec<f64>,
    /// The running sum that cuts the strata: sensitivity, width or density.
    pub(super) cut: Vec<f64>,
}

impl<'a> Sequence<'a> {
    pub(super) fn new(
        response: &'a Response,
        edges: &[f64],
        frames: usize,
        scheme: FrameScheme,
    ) -> Self {
        let cumulative = Cumulative::new(response);
        let edge_t: Vec<f64> = edges
            .iter()
            .map(|&e| {
                ((e - VisibleGrid::RANGE_NM.0) / STEP_NM).clamp(0.0, cumulative.cells() as f64)
            })
            .collect();
        let total = cumulative.matrix[cumulative.cells()];
        let correction = total.inverse().unwrap_or(Mat3::IDENTITY);
        let bins = edges.len() - 1;
        let cut = match scheme.strata {
            Strata::Sensitivity => cumulative.weight.clone(),
            Strata::Width => (0..=cumulative.cells()).map(|i| i as f64).collect(),
            Strata::Density => {
                let (alpha, beta) = exponents_for(bins * frames);
                let mut sum = vec![0.0];
                for p in response.placement_density(alpha, beta) {
                    sum.push(sum.last().expect("starts non-empty") + p);
                }
                sum
            }
        };
        let bin_matrix = (0..bins)
            .map(|n| {
                (cumulative.matrix_at(edge_t[n + 1]) - cumulative.matrix_at(edge_t[n])) * correction
            })
            .collect();
        let total_weight = cumulative.weight[cumulative.cells()];
        let share = (0..bins)
            .map(|n| {
                (cumulative.weight_at(edge_t[n + 1]) - cumulative.weight_at(edge_t[n]))
                    / total_weight
            })
            .collect();
        Sequence {
            response,
            cumulative,
            scheme,
            frames,
            edges: edges.to_vec(),
            edge_t,
            correction,
            bin_matrix,
            share,
            alpha: golden_generators(bins),
            cut,
        }
    }

    /// x_n(f) of the scheme's order, in [0, 1).
    pub(super) fn order_value(&self, n: usize, f: usize) -> f64 {
        match self.scheme.order {
            Order::Shared => van_der_corput(f as u32),
            Order::Rotated => (van_der_corput(f as u32) + n as f64 * GOLDEN).fract(),
            Order::Golden | Order::Fitted => (0.5 + f as f64 * self.alpha[n]).fract(),
            Order::Scrambled => {
                let seed = hash(n as u32 ^ 0x9e37_79b9);
                van_der_corput(owen_scramble(f as u32, seed))
            }
        }
    }

    /// `slots[n][f]`: every frame's stratum of every bin.
    pub(super) fn all_slots(&self) -> Vec<Vec<usize>> {
        if let Some(fitted) = self.fitted_slots() {
            return fitted;
        }
        (0..self.edges.len() - 1)
            .map(|n| {
                let mut order: Vec<(f64, usize)> = (0..self.frames)
                    .map(|f| (self.order_value(n, f), f))
                    .collect();
                order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                let mut slots = vec![0; self.frames];
                for (slot, &(_, f)) in order.iter().enumerate() {
                    slots[f] = slot;
                }
                slots
            })
            .collect()
    }

    /// The table of [`FITTED_SLOTS`] for this sequence's N and M, if any.
    pub(super) fn fitted_table(&self) -> Option<&'static [[u8; FITTED_FRAMES]]> {
        let bins = self.edges.len() - 1;
        FITTED_SLOTS
            .iter()
            .find(|table| table.len() == bins && self.frames == FITTED_FRAMES)
            .copied()
    }

    /// Every bin's strata under [`Order::Fitted`], where fitted.
    pub(super) fn fitted_slots(&self) -> Option<Vec<Vec<usize>>> {
        if self.scheme.order != Order::Fitted {
            return None;
        }
        self.fitted_table().map(|table| {
            table
                .iter()
                .map(|bin| bin.iter().map(|&s| usize::from(s)).collect())
                .collect()
        })
    }

    /// Stratum `slot` of bin `n`, as grid positions.
    pub(super) fn stratum(&self, n: usize, slot: usize) -> (f64, f64) {
        let (a, b) = (self.edge_t[n], self.edge_t[n + 1]);
        let m = self.frames as f64;
        let at = |j: usize| -> f64 {
            if j == 0 {
                return a;
            }
            if j == self.frames {
                return b;
            }
            let q = j as f64 / m;
            let (ca, cb) = (running_at(&self.cut, a), running_at(&self.cut, b));
            if cb > ca {
                position_of(&self.cut, ca + q * (cb - ca)).clamp(a, b)
            } else {
                a + q * (b - a)
            }
        };
        (at(slot), at(slot + 1))
    }

    pub(super) fn nm(t: f64) -> f64 {
        VisibleGrid::RANGE_NM.0 + t * STEP_NM
    }

    /// The frame whose bin n samples stratum `slots[n]`.
    pub(super) fn frame(&self, config: &Config, slots: &[usize]) -> Table {
        let bins = slots.len();
        let c = &self.cumulative;
        let strata: Vec<(f64, f64)> = slots
            .iter()
            .enumerate()
            .map(|(n, &j)| self.stratum(n, j))
            .collect();
        if self.scheme.correction == Correction::Fixed {
            // The bins' own matrices; the sample at the stratum's centre quantile.
            let wavelengths: Vec<f64> = (0..bins)
                .map(|n| {
                    let q = (slots[n] as f64 + 0.5) / self.frames as f64;
                    let (lo, hi) = (self.edges[n], self.edges[n + 1]);
                    match self.scheme.strata {
                        Strata::Width => lo + q * (hi - lo),
                        _ => self.response.sensitivity_quantile(lo, hi, q),
                    }
                })
                .collect();
            return self
                .response
                .table_at(config, &self.edges, Some(&wavelengths));
        }
        let m = self.frames as f64;
        let raw: Vec<Mat3> = strata
            .iter()
            .map(|&(t0, t1)| (c.matrix_at(t1) - c.matrix_at(t0)) * m * self.correction)
            .collect();
        let matrices = self.correct(&raw);
        let mut samples = Vec::with_capacity(bins);
        let mut sum = Mat3::ZERO;
        let mut white_sum = Xyz::default();
        for n in 0..bins {
            let (t0, t1) = strata[n];
            let w = c.weight_at(t1) - c.weight_at(t0);
            let (lo, hi) = (Self::nm(t0), Self::nm(t1));
            let offset = if w > 0.0 {
                (c.weighted_offset_at(t1) - c.weighted_offset_at(t0)) / w
            } else {
                self.response.offset_at_wavelength(0.5 * (lo + hi))
            };
            let white = c.white_at(self.edge_t[n + 1]) - c.white_at(self.edge_t[n]);
            white_sum += white;
            sum += matrices[n];
            samples.push(Sample {
                index: n,
                wavelength_nm: self.response.wavelength_at_offset(offset, lo, hi),
                weight: self.edges[n + 1] - self.edges[n],
                // The table's serialised weights: the stratum's XYZ response to white.
                xyz_weight: white.0,
                offset,
                matrix: matrices[n],
            });
        }
        Table::assemble(config, samples, sum, white_sum.0)
    }

    /// The frame's stratum matrices `raw`, made to sum to I.
    pub(super) fn correct(&self, raw: &[Mat3]) -> Vec<Mat3> {
        self.correct_with(self.scheme.correction, raw)
    }

    /// `raw` made to sum to I by `correction`.
    pub(super) fn correct_with(&self, correction: Correction, raw: &[Mat3]) -> Vec<Mat3> {
        let bins = raw.len();
        let total: Mat3 = raw.iter().copied().sum();
        let inverse = || total.inverse().unwrap_or(Mat3::IDENTITY);
        let residual: Vec<Mat3> = (0..bins).map(|n| raw[n] - self.bin_matrix[n]).collect();
        let spread = |n: usize, weight: &dyn Fn(usize, usize) -> f64| -> Mat3 {
            (0..bins).fold(raw[n], |acc, m| acc - residual[m] * weight(n, m))
        };
        match correction {
            Correction::Fixed => self.bin_matrix.clone(),
            Correction::Fitted if self.fitted_table().is_some() => {
                self.correct_with(Correction::Mean, raw)
            }
            Correction::Fitted => self.correct_with(Correction::Others, raw),
            Correction::Mean => {
                let others = self.correct_with(Correction::Others, raw);
                let right = self.correct_with(Correction::Right, raw);
                others
                    .iter()
                    .zip(&right)
                    .map(|(&a, &b)| (a + b) * 0.5)
                    .collect()
            }
            Correction::Right => {
                let inv = inverse();
                raw.iter().map(|k| *k * inv).collect()
            }
            Correction::Left => {
                let inv = inverse();
                raw.iter().map(|k| inv * *k).collect()
            }
            Correction::Shared => (0..bins)
                .map(|n| spread(n, &|n, _| self.share[n]))
                .collect(),
            Correction::Others => (0..bins)
                .map(|n| {
                    spread(n, &|n, m| {
                        if n == m {
                            0.0
                        } else {
                            self.share[n] / (1.0 - self.share[m])
                        }
                    })
                })
                .collect(),
            Correction::Neighbours => {
                let neighbours = |m: usize| -> Vec<usize> {
                    [m.checked_sub(1), (m + 1 < bins).then_some(m + 1)]
                        .into_iter()
                        .flatten()
                        .collect()
                };
                (0..bins)
                    .map(|n| {
                        spread(n, &|n, m| {
                            let around = neighbours(m);
                            if around.contains(&n) {
                                let total: f64 = around.iter().map(|&k| self.share[k]).sum();
                                self.share[n] / total
                            } else {
                                0.0
                            }
                        })
                    })
                    .collect()
            }
        }
    }
}
