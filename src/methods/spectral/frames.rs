//! Temporal sequences of the spectral method: each frame samples one stratum of
//! every bin, and the frame average tends to the per-nanometre limit.

use super::basis_of;
use super::placement::{Placement, exponents_for};
use super::response::{Response, STEP_NM};
use crate::colour::grid::VisibleGrid;
use crate::colour::matrix::Mat3;
use crate::colour::value::Xyz;
use crate::config::Config;
use crate::error::Error;
use crate::methods::{Method, Spectral};
use crate::table::{Sample, Table};

/// How the frames of a temporal sequence are built. `--frames` uses
/// [`FrameScheme::DEFAULT`]; the others are kept so that it can be measured
/// against them (`cargo run --release --example fit_frames`).
///
/// Every scheme keeps the default bins. Over the M frames each bin is cut into
/// M strata ([`Strata`]) and frame f samples stratum slot(f, n) of bin n
/// ([`Order`]), so the M frames together visit every stratum of every bin once.
/// Sampled at its stratum's sensitivity-weighted mean offset, with the matrix
/// M·∫_stratum CMF·D65·bᵀ / ∫ȳ·D65 (the stratum's share of the bin, scaled to
/// stand for the whole bin), a frame's matrices no longer sum to I; the
/// [`Correction`] restores Σ_n K_{f,n} = I in every frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FrameScheme {
    /// How a bin is cut into strata.
    pub strata: Strata,
    /// Which stratum each frame samples in each bin.
    pub order: Order,
    /// How each frame's matrices are made to sum to I.
    pub correction: Correction,
}

/// How a bin is cut into M strata.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Strata {
    /// Equal shares of the observer sensitivity (x̄ + ȳ + z̄)·D65: every stratum
    /// matrix has about the bin's weight, only its colour changes.
    Sensitivity,
    /// Equal widths in nm.
    Width,
    /// Equal shares of the placement density w^α·|du/dλ|^β with the exponents
    /// of N·M bins (the fitted exponents): the strata of all frames together are
    /// laid out as the bins of one N·M table would be.
    Density,
}

impl Strata {
    /// Every way of cutting a bin.
    pub const ALL: [Strata; 3] = [Strata::Sensitivity, Strata::Width, Strata::Density];
}

/// Which stratum frame f samples in bin n: the rank of a low-discrepancy value
/// x_n(f) among x_n(0), …, x_n(M − 1), so that every bin visits every stratum
/// once per cycle and any run of consecutive frames is spread over the bin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Order {
    /// The van der Corput sequence, the same stratum in every bin.
    Shared,
    /// Van der Corput, rotated in bin n by n times the golden ratio.
    Rotated,
    /// Kronecker sequences x_n(f) = ½ + f·α_n mod 1, α_n the powers of the
    /// generalised golden ratio of dimension N (Roberts' R_N sequence).
    Golden,
    /// Van der Corput with an independent nested (Owen) scramble per bin.
    Scrambled,
}

impl Order {
    /// Every order.
    pub const ALL: [Order; 4] = [
        Order::Shared,
        Order::Rotated,
        Order::Golden,
        Order::Scrambled,
    ];
}

/// How a frame's matrices are made to sum to I.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Correction {
    /// The bins' own matrices in every frame (only the sample moves, to the
    /// stratum's centre quantile): no correction is needed, the frame average
    /// cannot follow the colour's change across a bin.
    Fixed,
    /// K_{f,n} · (Σ_m K_{f,m})⁻¹.
    Right,
    /// (Σ_m K_{f,m})⁻¹ · K_{f,n}.
    Left,
    /// Each bin takes its sensitivity share s_n of the frame's residual.
    Shared,
    /// The residual of bin m (its stratum matrix less its bin matrix) is spread
    /// over the other bins in proportion to their shares, never over bin m
    /// itself: bin m's matrix then follows its stratum exactly.
    Others,
    /// As [`Correction::Others`], but only over bin m's neighbours.
    Neighbours,
}

impl FrameScheme {
    /// What `--frames M > 1` uses (chosen on the training scene).
    pub const DEFAULT: FrameScheme = FrameScheme {
        strata: Strata::Sensitivity,
        order: Order::Golden,
        correction: Correction::Others,
    };

    /// The scheme of earlier versions: fixed matrices, moving samples.
    pub const FIXED: FrameScheme = FrameScheme {
        strata: Strata::Sensitivity,
        order: Order::Shared,
        correction: Correction::Fixed,
    };
}

/// The per-nanometre limit of `config`'s basis ([`basis_of`]) and observer:
/// one bin, with its own matrix and offset, per nanometre of 380–780 nm (what
/// the method tends to as N grows).
pub fn per_nanometre(config: &Config) -> Result<Table, Error> {
    let config = Config {
        method: Method::Spectral(Spectral {
            basis: basis_of(config),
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
pub fn generate_frame_with(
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
    let slots: Vec<usize> = (0..config.samples)
        .map(|n| sequence.slot(n, frame % frames))
        .collect();
    Ok(sequence.frame(config, &slots))
}

/// Every frame of `config`'s temporal sequence ([`Method::frames`] tables).
pub(crate) fn generate_frames(config: &Config) -> Result<Vec<Table>, Error> {
    generate_frames_with(config, FrameScheme::DEFAULT)
}

/// Every frame of `config`'s temporal sequence built with `scheme`.
pub fn generate_frames_with(config: &Config, scheme: FrameScheme) -> Result<Vec<Table>, Error> {
    config.validate()?;
    let response = Response::new(config)?;
    let placement = Placement::default_for(&response, config.samples);
    let frames = config.method.frames();
    if frames <= 1 {
        return Ok(vec![response.table_at(
            config,
            &placement.edges,
            placement.wavelengths.as_deref(),
        )]);
    }
    let sequence = Sequence::new(&response, &placement.edges, frames, scheme);
    let slots = sequence.all_slots();
    Ok((0..frames)
        .map(|f| {
            let frame: Vec<usize> = slots.iter().map(|bin| bin[f]).collect();
            sequence.frame(config, &frame)
        })
        .collect())
}

/// Running sums of the response over the grid cells, read at fractional cell
/// positions t ∈ [0, cells] (the cell's content spread evenly over its width).
struct Cumulative {
    weight: Vec<f64>,
    weighted_offset: Vec<f64>,
    matrix: Vec<Mat3>,
    white: Vec<Xyz>,
}

impl Cumulative {
    fn new(response: &Response) -> Cumulative {
        let n = response.lambda.len();
        let mut c = Cumulative {
            weight: Vec::with_capacity(n + 1),
            weighted_offset: Vec::with_capacity(n + 1),
            matrix: Vec::with_capacity(n + 1),
            white: Vec::with_capacity(n + 1),
        };
        let (mut w, mut wu, mut m, mut white) = (0.0, 0.0, Mat3::ZERO, Xyz::default());
        for i in 0..=n {
            c.weight.push(w);
            c.weighted_offset.push(wu);
            c.matrix.push(m);
            c.white.push(white);
            if i < n {
                let s = response.sensitivity[i].max(0.0);
                w += s;
                wu += s * response.offset[i];
                m += response.cell[i];
                white += response.white_xyz[i];
            }
        }
        c
    }

    fn cells(&self) -> usize {
        self.weight.len() - 1
    }

    /// The cell holding position `t` and how far into it `t` lies.
    fn split(&self, t: f64) -> (usize, f64) {
        let i = (t.floor().max(0.0) as usize).min(self.cells() - 1);
        (i, (t - i as f64).clamp(0.0, 1.0))
    }

    fn weight_at(&self, t: f64) -> f64 {
        running_at(&self.weight, t)
    }

    fn weighted_offset_at(&self, t: f64) -> f64 {
        let (i, f) = self.split(t);
        self.weighted_offset[i] + f * (self.weighted_offset[i + 1] - self.weighted_offset[i])
    }

    fn matrix_at(&self, t: f64) -> Mat3 {
        let (i, f) = self.split(t);
        self.matrix[i] + (self.matrix[i + 1] - self.matrix[i]) * f
    }

    fn white_at(&self, t: f64) -> Xyz {
        let (i, f) = self.split(t);
        self.white[i] + (self.white[i + 1] - self.white[i]) * f
    }
}

/// A running sum over the grid cells (`sum[i]` = Σ of cells before i) at the
/// fractional position t.
fn running_at(sum: &[f64], t: f64) -> f64 {
    let cells = sum.len() - 1;
    let i = (t.floor().max(0.0) as usize).min(cells - 1);
    let f = (t - i as f64).clamp(0.0, 1.0);
    sum[i] + f * (sum[i + 1] - sum[i])
}

/// The position at which the running sum `sum` reaches `target`.
fn position_of(sum: &[f64], target: f64) -> f64 {
    let cells = sum.len() - 1;
    let i = sum.partition_point(|&w| w <= target).clamp(1, cells) - 1;
    let cell = sum[i + 1] - sum[i];
    if cell > 0.0 {
        i as f64 + ((target - sum[i]) / cell).clamp(0.0, 1.0)
    } else {
        i as f64
    }
}

/// The strata and matrices of one temporal sequence.
struct Sequence<'a> {
    response: &'a Response,
    cumulative: Cumulative,
    scheme: FrameScheme,
    frames: usize,
    /// Bin edges, nm, and as grid positions.
    edges: Vec<f64>,
    edge_t: Vec<f64>,
    /// (Σ over all cells)⁻¹: the single table's residual correction.
    correction: Mat3,
    /// Each bin's matrix K_n, corrected.
    bin_matrix: Vec<Mat3>,
    /// Each bin's share of the sensitivity.
    share: Vec<f64>,
    /// Low-discrepancy generators of [`Order::Golden`], one per bin.
    alpha: Vec<f64>,
    /// The running sum that cuts the strata: sensitivity, width or density.
    cut: Vec<f64>,
}

impl<'a> Sequence<'a> {
    fn new(response: &'a Response, edges: &[f64], frames: usize, scheme: FrameScheme) -> Self {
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
    fn order_value(&self, n: usize, f: usize) -> f64 {
        match self.scheme.order {
            Order::Shared => van_der_corput(f as u32),
            Order::Rotated => (van_der_corput(f as u32) + n as f64 * GOLDEN).fract(),
            Order::Golden => (0.5 + f as f64 * self.alpha[n]).fract(),
            Order::Scrambled => {
                let seed = hash(n as u32 ^ 0x9e37_79b9);
                f64::from(owen_scramble(f as u32, seed).reverse_bits()) / 4_294_967_296.0
            }
        }
    }

    /// The stratum of bin `n` that frame `f` samples.
    fn slot(&self, n: usize, f: usize) -> usize {
        let x = self.order_value(n, f);
        (0..self.frames)
            .filter(|&j| {
                let y = self.order_value(n, j);
                y < x || (y == x && j < f)
            })
            .count()
    }

    /// `slots[n][f]`: every frame's stratum of every bin.
    fn all_slots(&self) -> Vec<Vec<usize>> {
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

    /// Stratum `slot` of bin `n`, as grid positions.
    fn stratum(&self, n: usize, slot: usize) -> (f64, f64) {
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

    fn nm(t: f64) -> f64 {
        VisibleGrid::RANGE_NM.0 + t * STEP_NM
    }

    /// The frame whose bin n samples stratum `slots[n]`.
    fn frame(&self, config: &Config, slots: &[usize]) -> Table {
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
    fn correct(&self, raw: &[Mat3]) -> Vec<Mat3> {
        let bins = raw.len();
        let total: Mat3 = raw.iter().copied().sum();
        let inverse = || total.inverse().unwrap_or(Mat3::IDENTITY);
        let residual: Vec<Mat3> = (0..bins).map(|n| raw[n] - self.bin_matrix[n]).collect();
        let spread = |n: usize, weight: &dyn Fn(usize, usize) -> f64| -> Mat3 {
            (0..bins).fold(raw[n], |acc, m| acc - residual[m] * weight(n, m))
        };
        match self.scheme.correction {
            Correction::Fixed => self.bin_matrix.clone(),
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

/// The golden ratio's fractional part, (√5 − 1)/2.
const GOLDEN: f64 = 0.618_033_988_749_894_8;

/// Roberts' generators of the R_d sequence, d = `dims`: α_n = φ_d^−(n+1), φ_d the
/// positive root of x^(d+1) = x + 1.
fn golden_generators(dims: usize) -> Vec<f64> {
    let d = dims as i32;
    let mut phi: f64 = 2.0;
    for _ in 0..64 {
        phi -= (phi.powi(d + 1) - phi - 1.0) / ((d + 1) as f64 * phi.powi(d) - 1.0);
    }
    (0..dims)
        .map(|n| phi.powi(-(n as i32 + 1)).fract())
        .collect()
}

/// The base-2 radical inverse of `i`, in [0, 1).
fn van_der_corput(i: u32) -> f64 {
    f64::from(i.reverse_bits()) / 4_294_967_296.0
}

/// A 32-bit integer hash (Wellons' lowbias32).
fn hash(mut x: u32) -> u32 {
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
fn owen_scramble(mut x: u32, seed: u32) -> u32 {
    x = x.wrapping_add(seed);
    x ^= x.wrapping_mul(0x6c50_b47c);
    x ^= x.wrapping_mul(0xb82f_1e52);
    x ^= x.wrapping_mul(0xc7af_e638);
    x ^= x.wrapping_mul(0x8d22_f6e6);
    x
}
