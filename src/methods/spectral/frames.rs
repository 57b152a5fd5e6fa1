//! Temporal sequences of the spectral method: each frame samples one stratum of
//! every bin, and the frame average tends to the per-nanometre limit.

use super::basis_of;
use super::placement::{Placement, exponents_for};
use super::response::{Response, STEP_NM};
use crate::choice::Choice;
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
    /// A table of every bin's stratum in every frame, fitted through the TAA
    /// model on the training scene for M = 16 at N = 4 and 8 (below): which
    /// strata of different bins share a frame, and the order a bin visits
    /// its strata in, change what an engine's exponential history and its
    /// 3×3 clip see. The same as `Golden` for every other N and M.
    Fitted,
}

/// The tables of [`Order::Fitted`], each for the M = 16 frames of its N
/// bins: `table[n][f]` is the stratum bin n samples in frame f. The search
/// starts from [`Order::Golden`] with each bin's sequence started t frames
/// later and, or, mirrored in the bin (coordinate descent over every bin's
/// 2·M choices), then swaps the strata of two frames within one bin wherever
/// that lowers the mean log error at 2, 8 and 32 px through the TAA model
/// (α = 0.1, variance clip γ = 1, the `lattice` tile) and keeps the box
/// average at every spread at most the start's, all on the training scene:
/// `cargo run --release --example fit_strata -- swaps PASSES N`, a further
/// pass of swaps (`polish`) that also weighs the flicker at 8 px, and one
/// more with the frames' matrices corrected as [`Correction::Fitted`] does.
const FITTED_SLOTS: [&[[u8; FITTED_FRAMES]]; 2] = [&SLOTS_4, &SLOTS_8];

/// The number of frames of every table of [`FITTED_SLOTS`].
const FITTED_FRAMES: usize = 16;

/// N = 4: three passes of swaps (`fit_strata -- swaps 3 4`), one pass with
/// the flicker weighed in (`fit_strata -- polish 1 4 1000`), then one more
/// with every frame built with [`Correction::Fitted`] (`fit_strata -- polish
/// 1 4 1000 1000 1 1`).
#[rustfmt::skip]
const SLOTS_4: [[u8; FITTED_FRAMES]; 4] = [
    [14,  5, 10,  2, 15,  6,  7, 11,  1, 13,  4, 12,  3,  9,  8,  0],
    [11,  3, 12,  8, 15,  4,  7, 13,  2, 10,  1,  9,  5,  0,  6, 14],
    [13,  5,  1,  8,  6,  4, 12, 15,  3, 10,  0,  9, 11,  2,  7, 14],
    [ 4,  7, 13, 10,  8,  2, 15,  1,  3, 12,  6, 11,  0,  9, 14,  5],
];

/// N = 8: one pass of swaps (`fit_strata -- swaps 1 8`), one pass with the
/// flicker weighed in (`fit_strata -- polish 1 8 1000`), then one more with
/// every frame built with [`Correction::Fitted`] (`fit_strata -- polish 1 8
/// 1000 1000 1 1`).
#[rustfmt::skip]
const SLOTS_8: [[u8; FITTED_FRAMES]; 8] = [
    [15,  7,  5,  4,  0, 12,  8,  9,  3, 13,  1,  6, 11,  2, 14, 10],
    [12,  0, 10,  7,  1, 11, 13,  9,  3,  6,  8,  4, 15,  5, 14,  2],
    [ 9,  0, 14,  2,  8,  7,  5, 13,  1, 10,  3, 15,  6,  4, 11, 12],
    [ 3,  2, 14,  4, 10,  7, 12,  6,  1,  8,  5, 15,  9,  0, 11, 13],
    [ 7,  0, 14,  4, 12, 15,  1,  5,  8,  3,  6, 13, 11,  2,  9, 10],
    [ 1,  4, 10,  8, 15,  0, 13,  9,  2,  5, 11,  7, 12,  3,  6, 14],
    [ 3,  5, 13,  7, 15,  1, 11,  0,  9, 10,  2, 12,  6, 14,  4,  8],
    [ 3, 11,  5, 10, 14,  4,  8,  1,  9, 13,  6,  2, 15,  0, 12,  7],
];

impl Order {
    /// Every order.
    pub const ALL: [Order; 5] = [
        Order::Shared,
        Order::Rotated,
        Order::Golden,
        Order::Scrambled,
        Order::Fitted,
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
    /// The mean of [`Correction::Others`] and [`Correction::Right`]: half of
    /// the residual spread over the other bins, half taken out by the inverse
    /// of the frame's sum. Through an engine's TAA it lowers the fitted tables'
    /// error at 8 and 32 px and their flicker below either correction alone
    /// (at 2 px it lies between the two); with the plain sequence it is no
    /// gain at every size (N = 4 and 6 × 16 lose box average at 32 and 2 px).
    Mean,
    /// [`Correction::Mean`] at the N and M that [`Order::Fitted`] has tables
    /// for (M = 16, N = 4 and 8), [`Correction::Others`] at every other. The
    /// weight ½ was the best of seven mixes of Others and Right through the TAA
    /// model on the training scene, errors and flicker together, for N = 8
    /// and the second best for N = 4 (`fit_strata -- mix 0 N`).
    Fitted,
}

impl Choice for Correction {
    const ALL: &'static [Correction] = &[
        Correction::Fixed,
        Correction::Right,
        Correction::Left,
        Correction::Shared,
        Correction::Others,
        Correction::Neighbours,
        Correction::Mean,
        Correction::Fitted,
    ];

    fn name(self) -> &'static str {
        match self {
            Correction::Fixed => "fixed",
            Correction::Right => "right",
            Correction::Left => "left",
            Correction::Shared => "shared",
            Correction::Others => "others",
            Correction::Neighbours => "neighbours",
            Correction::Mean => "mean",
            Correction::Fitted => "fitted",
        }
    }
}

impl FrameScheme {
    /// What `--frames M > 1` uses (chosen on the training scene).
    pub const DEFAULT: FrameScheme = FrameScheme {
        strata: Strata::Sensitivity,
        order: Order::Fitted,
        correction: Correction::Fitted,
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
/// searching orders that no [`Order`] generates. `None` takes `scheme`'s own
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
            Order::Golden | Order::Fitted => (0.5 + f as f64 * self.alpha[n]).fract(),
            Order::Scrambled => {
                let seed = hash(n as u32 ^ 0x9e37_79b9);
                van_der_corput(owen_scramble(f as u32, seed))
            }
        }
    }

    /// `slots[n][f]`: every frame's stratum of every bin.
    fn all_slots(&self) -> Vec<Vec<usize>> {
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
    fn fitted_table(&self) -> Option<&'static [[u8; FITTED_FRAMES]]> {
        let bins = self.edges.len() - 1;
        FITTED_SLOTS
            .iter()
            .find(|table| table.len() == bins && self.frames == FITTED_FRAMES)
            .copied()
    }

    /// Every bin's strata under [`Order::Fitted`], where fitted.
    fn fitted_slots(&self) -> Option<Vec<Vec<usize>>> {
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
        self.correct_with(self.scheme.correction, raw)
    }

    /// `raw` made to sum to I by `correction`.
    fn correct_with(&self, correction: Correction, raw: &[Mat3]) -> Vec<Mat3> {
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

/// The golden ratio's fractional part, (√5 − 1)/2.
const GOLDEN: f64 = 0.618_033_988_749_894_8;

/// Roberts' generators of the R_d sequence, d = `dims`: α_n = φ_d^−(n+1), φ_d the
/// positive root of x^(d+1) = x + 1, found as Roberts does by the fixed point
/// φ ← (1 + φ)^(1/(d+1)) (the map's slope is below 0.31 from 2 down to the root,
/// so 64 steps reach it to the last bit).
fn golden_generators(dims: usize) -> Vec<f64> {
    let mut phi: f64 = 2.0;
    for _ in 0..64 {
        phi = (1.0 + phi).powf(1.0 / (dims + 1) as f64);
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

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn running_sums_are_read_linearly_within_a_cell() {
        let sum = [0.0, 1.0, 3.0, 6.0];
        assert_eq!(running_at(&sum, 1.5), 2.0);
        assert_eq!(running_at(&sum, 2.25), 3.75);
        assert_eq!(running_at(&sum, -1.0), 0.0);
        assert_eq!(running_at(&sum, 3.0), 6.0);
        assert_eq!(running_at(&sum, 5.0), 6.0);
        assert_eq!(position_of(&sum, 2.0), 1.5);
        assert_eq!(position_of(&sum, 3.75), 2.25);
        assert_eq!(position_of(&sum, 0.0), 0.0);
        assert_eq!(position_of(&sum, 0.5), 0.5);
        assert_eq!(position_of(&sum, 6.0), 3.0);
        assert_eq!(position_of(&sum, 7.0), 3.0);
        assert_eq!(position_of(&sum, -1.0), 0.0);
        // A cell that adds nothing is not crossed.
        assert_eq!(position_of(&[0.0, 1.0, 1.0], 1.5), 1.0);
        assert_eq!(position_of(&[0.0, 1.0, 1.0, 2.0], 1.5), 2.5);
    }

    #[test]
    fn the_cumulative_sums_spread_a_cell_evenly_over_its_width() {
        let config = with_frames(4, 1);
        let mut response = Response::new(&config).unwrap();
        for (i, s) in response.sensitivity.iter_mut().enumerate() {
            *s = if i == 10 { -1.0 } else { 2.0 };
        }
        for (i, u) in response.offset.iter_mut().enumerate() {
            *u = i as f64;
        }
        let c = Cumulative::new(&response);
        assert_eq!(c.cells(), 4000);
        // A negative sensitivity counts as none.
        assert_eq!(c.weight_at(10.0), 20.0);
        assert_eq!(c.weight_at(11.0), 20.0);
        assert_eq!(c.weight_at(12.5), 23.0);
        assert_eq!(c.weight_at(4000.0), 2.0 * 3999.0);
        // Σ w·u over cells 0 and 1, then half of cell 2.
        assert_eq!(c.weighted_offset_at(2.5), 2.0 + 0.5 * 4.0);
        let m = c.matrix_at(1.5);
        let want = response.cell[0] + response.cell[1] * 0.5;
        assert!(m.max_abs_diff(&want) < 1e-15);
        let w = c.white_at(1.25);
        let want = response.white_xyz[0] + response.white_xyz[1] * 0.25;
        for k in 0..3 {
            assert!(close(w.0[k], want.0[k], 1e-15));
        }
        assert_eq!(c.split(-2.0), (0, 0.0));
        assert_eq!(c.split(3.75), (3, 0.75));
        assert_eq!(c.split(4000.0), (3999, 1.0));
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
