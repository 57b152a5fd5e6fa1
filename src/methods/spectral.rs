//! The spectral method: bins that partition the visible range.
//!
//! The linear-sRGB input `c` is read as the reflectance spectrum ρ(λ) = b(λ)·c
//! through a spectral-upsampling basis b (by default Mallett & Yuksel's 2019
//! basis, [`crate::colour::basis`]), lit by D65. Sample n stands for bin n of a partition of 380–780 nm and gets
//!
//! ```text
//! K_n = M_XYZ→sRGB · ∫_bin n CMF(λ)·D65(λ)·b(λ)ᵀ dλ / ∫ ȳ(λ)·D65(λ) dλ
//! ```
//!
//! so that a pixel's colour is the observer's response to the spectrum, bin by
//! bin, each bin seen through its own refraction. Σ K_n is the basis's
//! reproduction of the sRGB primaries (the identity to about 1e-3); the small
//! residual is divided out on the right, so Σ K_n = I exactly. As the bins get
//! narrower the approximation converges to a spectral render of the upsampled
//! spectrum, unlike the diagonal method, whose error stops falling.
//!
//! Placement ([`Placement::default_for`]): for N up to [`FITTED_MAX_SAMPLES`]
//! the bin edges and sample wavelengths are the fitted ones of [`FITTED`];
//! for larger N the edges sit at equal quantiles of a placement density
//! p(λ) = w(λ)^α · |du/dλ|^β, with w = (x̄ + ȳ + z̄)·D65 the observer's
//! sensitivity and u the normalised dispersion (many narrow bins where the eye
//! is sensitive and where the refraction changes fastest), and each bin's offset
//! is the w-weighted mean of u over the bin. Both were fitted on the training
//! scene of [`crate::judge::eval`]: `cargo run --release --example fit_spectral --
//! --write` regenerates `spectral_fit.rs`. A sample's reported wavelength is
//! where u takes its offset.
//!
//! Temporal sequences ([`generate_frame`]) keep the bins and move each sample
//! through its bin from frame to frame.
//!
//! `--mode`, `--min` and `--max` do not apply: the bins always cover 380–780 nm.

use crate::colour::grid::VisibleGrid;
use crate::colour::illuminant;
use crate::colour::matrix::Mat3;
use crate::colour::space::XYZ_TO_SRGB;
use crate::config::Config;
use crate::error::Error;
use crate::optics::dispersion::average_offset_distance;
use crate::table::{Sample, Table};

/// Integration step, nm. Fine enough that bin edges move continuously.
const STEP_NM: f64 = 0.1;

pub use super::spectral_fit::{EXPONENTS, FITTED};

/// Largest N with a fitted placement in [`FITTED`]; larger N use the density rule.
pub const FITTED_MAX_SAMPLES: usize = 8;

/// The method's integrand on a fine wavelength grid, for one configuration.
#[derive(Debug, Clone)]
pub struct Response {
    /// Grid-cell centres, nm.
    pub lambda: Vec<f64>,
    /// Each cell's contribution to K: M·CMF·D65·bᵀ·Δλ / ∫ȳ·D65 (sums to ≈ I).
    pub cell: Vec<Mat3>,
    /// Each cell's XYZ response to white (ρ = 1), normalised so Y sums to 1.
    pub white_xyz: Vec<[f64; 3]>,
    /// Observer sensitivity w = (x̄ + ȳ + z̄)·D65 per cell (unnormalised).
    pub sensitivity: Vec<f64>,
    /// Normalised IOR offset u(λ) per cell.
    pub offset: Vec<f64>,
}

impl Response {
    /// Tabulate the integrand for `config`'s observer and dispersion.
    pub fn new(config: &Config) -> Result<Response, Error> {
        let cells =
            ((VisibleGrid::RANGE_NM.1 - VisibleGrid::RANGE_NM.0) / STEP_NM).round() as usize;
        let lambda: Vec<f64> = (0..cells)
            .map(|i| VisibleGrid::RANGE_NM.0 + (i as f64 + 0.5) * STEP_NM)
            .collect();
        let mut y_norm = 0.0;
        let mut raw = Vec::with_capacity(cells);
        for &l in &lambda {
            let cmf = config.cmf.sample(l);
            let e = illuminant::d65(l);
            y_norm += cmf[1] * e * STEP_NM;
            raw.push((cmf.map(|v| v * e * STEP_NM), config.basis.at(l)));
        }
        let mut cell = Vec::with_capacity(cells);
        let mut white_xyz = Vec::with_capacity(cells);
        let mut sensitivity = Vec::with_capacity(cells);
        for (xyz, b) in &raw {
            let xyz = xyz.map(|v| v / y_norm);
            let rgb = XYZ_TO_SRGB.apply(xyz);
            let mut m = [[0.0; 3]; 3];
            for r in 0..3 {
                for c in 0..3 {
                    m[r][c] = rgb[r] * b[c];
                }
            }
            cell.push(Mat3(m));
            white_xyz.push(xyz);
            sensitivity.push(xyz[0] + xyz[1] + xyz[2]);
        }
        let offset = lambda
            .iter()
            .map(|&l| config.offset_at(l))
            .collect::<Result<_, _>>()?;
        Ok(Response {
            lambda,
            cell,
            white_xyz,
            sensitivity,
            offset,
        })
    }

    /// Placement density p = w^α·|du/dλ|^β per cell.
    fn placement_density(&self, alpha: f64, beta: f64) -> Vec<f64> {
        let n = self.lambda.len();
        (0..n)
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
                let slope =
                    ((self.offset[b] - self.offset[a]) / (self.lambda[b] - self.lambda[a])).abs();
                self.sensitivity[i].max(0.0).powf(alpha) * slope.powf(beta) + 1e-12
            })
            .collect()
    }

    /// Bin edges (N + 1 values, 380 and 780 at the ends) at equal quantiles of the
    /// placement density.
    pub fn bin_edges(&self, bins: usize, alpha: f64, beta: f64) -> Vec<f64> {
        let density = self.placement_density(alpha, beta);
        let total: f64 = density.iter().sum();
        let mut edges = vec![VisibleGrid::RANGE_NM.0];
        let mut cumulative = 0.0;
        let mut cell = 0;
        for k in 1..bins {
            let target = k as f64 / bins as f64 * total;
            while cell < density.len() && cumulative + density[cell] < target {
                cumulative += density[cell];
                cell += 1;
            }
            // Interpolate within the cell so edges move continuously with the target.
            let frac = if cell < density.len() {
                (target - cumulative) / density[cell]
            } else {
                1.0
            };
            let edge = VisibleGrid::RANGE_NM.0 + (cell as f64 + frac.clamp(0.0, 1.0)) * STEP_NM;
            edges.push(edge.max(*edges.last().expect("edges start non-empty")));
        }
        edges.push(VisibleGrid::RANGE_NM.1);
        edges
    }

    /// The table of `config` for bins with the given `edges` (ascending, N + 1 values).
    pub fn table(&self, config: &Config, edges: &[f64]) -> Table {
        self.table_at(config, edges, None)
    }

    /// As [`Response::table`], but with each bin's sample placed at the given
    /// wavelength (one per bin) instead of at the bin's weighted-mean offset.
    pub fn table_at(&self, config: &Config, edges: &[f64], wavelengths: Option<&[f64]>) -> Table {
        let bins = edges.len() - 1;
        let mut matrices = vec![Mat3::ZERO; bins];
        let mut white = vec![[0.0; 3]; bins];
        let mut weight_sum = vec![0.0; bins];
        let mut offset_sum = vec![0.0; bins];
        let mut bin = 0;
        for (i, &l) in self.lambda.iter().enumerate() {
            while bin + 1 < bins && l >= edges[bin + 1] {
                bin += 1;
            }
            matrices[bin] = matrices[bin] + self.cell[i];
            for k in 0..3 {
                white[bin][k] += self.white_xyz[i][k];
            }
            weight_sum[bin] += self.sensitivity[i];
            offset_sum[bin] += self.sensitivity[i] * self.offset[i];
        }
        // Divide out the basis's residual so that Σ K_n = I exactly.
        let total = matrices.iter().fold(Mat3::ZERO, |acc, m| acc + *m);
        let correction = total.inverse().unwrap_or(Mat3::IDENTITY);
        let mut samples = Vec::with_capacity(bins);
        let mut sum = Mat3::ZERO;
        let mut white_sum = [0.0; 3];
        for n in 0..bins {
            let matrix = matrices[n] * correction;
            sum = sum + matrix;
            let (offset, wavelength_nm) = match wavelengths {
                Some(w) => (self.offset_at_wavelength(w[n]), w[n]),
                None => {
                    let offset = if weight_sum[n] > 0.0 {
                        offset_sum[n] / weight_sum[n]
                    } else {
                        self.offset_at_wavelength(0.5 * (edges[n] + edges[n + 1]))
                    };
                    (
                        offset,
                        self.wavelength_of_offset(offset, edges[n], edges[n + 1]),
                    )
                }
            };
            for k in 0..3 {
                white_sum[k] += white[n][k];
            }
            samples.push(Sample {
                index: n,
                wavelength_nm,
                weight: edges[n + 1] - edges[n],
                xyz_weight: white[n],
                offset,
                matrix,
            });
        }
        let offsets: Vec<f64> = samples.iter().map(|s| s.offset).collect();
        Table {
            config: config.clone(),
            average_offset_distance: average_offset_distance(&offsets).unwrap_or(0.0),
            samples,
            sum,
            xyz_weight_sum: white_sum,
        }
    }

    /// The wavelength in [lo, hi) below which fraction `q` of the bin's observer
    /// sensitivity lies.
    pub fn sensitivity_quantile(&self, lo: f64, hi: f64, q: f64) -> f64 {
        let cells: Vec<(f64, f64)> = self
            .lambda
            .iter()
            .zip(&self.sensitivity)
            .filter(|(l, _)| **l >= lo && **l < hi)
            .map(|(l, w)| (*l, w.max(0.0)))
            .collect();
        let total: f64 = cells.iter().map(|c| c.1).sum();
        let mut below = 0.0;
        for &(l, w) in &cells {
            if below + w >= q * total && w > 0.0 {
                // Within the cell, where the running sum crosses the target.
                let t = (q * total - below) / w;
                return (l + (t - 0.5) * STEP_NM).clamp(lo, hi);
            }
            below += w;
        }
        0.5 * (lo + hi)
    }

    /// u at `l`, interpolated between cell centres.
    fn offset_at_wavelength(&self, l: f64) -> f64 {
        let x = ((l - VisibleGrid::RANGE_NM.0) / STEP_NM - 0.5)
            .clamp(0.0, (self.offset.len() - 1) as f64);
        let i = (x.floor() as usize).min(self.offset.len() - 2);
        let t = x - i as f64;
        self.offset[i] * (1.0 - t) + self.offset[i + 1] * t
    }

    /// The wavelength in `[lo, hi]` where u is closest to `offset` (u is monotone).
    fn wavelength_of_offset(&self, offset: f64, lo: f64, hi: f64) -> f64 {
        let mut best = (f64::INFINITY, 0.5 * (lo + hi));
        for (i, &l) in self.lambda.iter().enumerate() {
            if l >= lo && l <= hi {
                let d = (self.offset[i] - offset).abs();
                if d < best.0 {
                    best = (d, l);
                }
            }
        }
        best.1
    }
}

/// A layout of bins: N + 1 ascending edges from 380 to 780 nm and, optionally,
/// the wavelength of each bin's sample (otherwise its weighted-mean offset).
#[derive(Debug, Clone, PartialEq)]
pub struct Placement {
    /// Bin edges, nm.
    pub edges: Vec<f64>,
    /// Sample wavelength of each bin, nm.
    pub wavelengths: Option<Vec<f64>>,
}

impl Placement {
    /// The default placement for `n` bins: the fitted one for small N
    /// ([`FITTED`]), otherwise equal quantiles of the placement density.
    pub fn default_for(response: &Response, n: usize) -> Placement {
        match FITTED.iter().find(|(size, _, _)| *size == n) {
            Some((_, edges, wavelengths)) => Placement {
                edges: edges.to_vec(),
                wavelengths: Some(wavelengths.to_vec()),
            },
            None => Placement {
                edges: {
                    let (alpha, beta) = exponents_for(n);
                    response.bin_edges(n, alpha, beta)
                },
                wavelengths: None,
            },
        }
    }
}

/// The placement exponents (α, β) for `n` bins: those fitted for the nearest
/// size in [`EXPONENTS`], nearness measured by ratio.
pub fn exponents_for(n: usize) -> (f64, f64) {
    let distance = |size: usize| (n as f64 / size as f64).ln().abs();
    EXPONENTS
        .iter()
        .min_by(|a, b| distance(a.0).total_cmp(&distance(b.0)))
        .map_or((0.5, 0.25), |&(_, alpha, beta)| (alpha, beta))
}

/// Build the table of `config` (validated first) with the spectral method and
/// the default placement.
pub fn generate(config: &Config) -> Result<Table, Error> {
    generate_frame(config, 0)
}

/// Frame `frame` of `config`'s temporal sequence.
///
/// Every frame keeps the default bins, so each K_n, Σ K_n = I and the flat
/// regions of an image are the same in every frame and never flicker. What
/// moves is where each bin's sample sits: in frame m of M it is at quantile
/// (slot(m) + ½)/M of the bin's observer sensitivity w = (x̄ + ȳ + z̄)·D65, with
/// the slots visited in radical-inverse order so that every prefix of the
/// sequence is spread over the bin. Averaged over the frames, each bin's colour
/// is then seen at offsets distributed as its wavelengths' are, which is what
/// a spectral render does; one frame is the single-set table exactly.
pub fn generate_frame(config: &Config, frame: usize) -> Result<Table, Error> {
    config.validate()?;
    let response = Response::new(config)?;
    let placement = Placement::default_for(&response, config.samples);
    if config.frames <= 1 {
        return Ok(response.table_at(config, &placement.edges, placement.wavelengths.as_deref()));
    }
    let q = frame_quantile(frame, config.frames);
    let wavelengths: Vec<f64> = placement
        .edges
        .windows(2)
        .map(|bin| response.sensitivity_quantile(bin[0], bin[1], q))
        .collect();
    Ok(response.table_at(config, &placement.edges, Some(&wavelengths)))
}

/// The within-bin quantile of frame `m` of `frames`: `frames` evenly spaced
/// values in (0, 1), visited in an order that keeps every prefix of the sequence
/// spread out (bit-reversed for powers of two).
pub fn frame_quantile(m: usize, frames: usize) -> f64 {
    let slot = radical_inverse_slot(m % frames.max(1), frames.max(1));
    (slot as f64 + 0.5) / frames.max(1) as f64
}

/// A permutation of 0..count: slot of index `i` in van der Corput order.
fn radical_inverse_slot(i: usize, count: usize) -> usize {
    let mut order: Vec<(f64, usize)> = (0..count)
        .map(|j| {
            let (mut x, mut f, mut k) = (0.0, 0.5, j);
            while k > 0 {
                x += f * (k & 1) as f64;
                k >>= 1;
                f *= 0.5;
            }
            (x, j)
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    // order[slot] = index whose radical inverse ranks `slot`; invert it.
    order.iter().position(|&(_, j)| j == i).expect("i < count")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_quantiles_visit_evenly_spaced_slots_in_radical_inverse_order() {
        let quantiles = |frames: usize| -> Vec<f64> {
            (0..frames).map(|m| frame_quantile(m, frames)).collect()
        };
        assert_eq!(quantiles(1), [0.5]);
        assert_eq!(quantiles(2), [0.25, 0.75]);
        // Radical inverses of 0, 1, 2 are 0, ½, ¼: slots 0, 2, 1 of three.
        assert_eq!(quantiles(3), [1.0 / 6.0, 5.0 / 6.0, 0.5]);
        // Powers of two are bit-reversed: slots 0, 2, 1, 3 and 0, 4, 2, 6, 1, 5, 3, 7.
        assert_eq!(quantiles(4), [0.125, 0.625, 0.375, 0.875]);
        let eighths: Vec<f64> = [0, 4, 2, 6, 1, 5, 3, 7]
            .iter()
            .map(|&s| (s as f64 + 0.5) / 8.0)
            .collect();
        assert_eq!(quantiles(8), eighths);
        // Five: radical inverses 0, ½, ¼, ¾, ⅛ rank 0, 3, 2, 4, 1.
        assert_eq!(quantiles(5), [0.1, 0.7, 0.5, 0.9, 0.3]);
        // The frame counter wraps, and no frames reads as one.
        assert_eq!(frame_quantile(9, 4), frame_quantile(1, 4));
        assert_eq!(frame_quantile(0, 0), 0.5);
    }
}
