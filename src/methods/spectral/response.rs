//! The spectral method's integrand on a fine wavelength grid: each cell's
//! contribution to K, its response to white, its sensitivity and its offset.

use crate::colour::basis::Basis;
use crate::colour::grid::VisibleGrid;
use crate::colour::illuminant;
use crate::colour::matrix::Mat3;
use crate::colour::value::Xyz;
use crate::config::Config;
use crate::error::Error;
use crate::methods::Method;
use crate::table::{Sample, Table};

/// The basis that reads `config`'s colours as spectra: the spectral method's
/// own; for the diagonal method, which reads none, the best one in its working
/// space (`Basis::default_for`), as its per-nanometre limit uses.
pub fn basis_of(config: &Config) -> Basis {
    match config.method {
        Method::Spectral(spectral) => spectral.basis,
        Method::Diagonal(_) => Basis::default_for(&config.colour_space),
    }
}

/// Integration step, nm. Fine enough that bin edges move continuously.
pub(crate) const STEP_NM: f64 = 0.1;

/// The method's integrand on a fine wavelength grid, for one configuration.
#[derive(Debug, Clone)]
pub struct Response {
    /// Grid-cell centres, nm.
    pub lambda: Vec<f64>,
    /// Each cell's contribution to K: M·CMF·D65·bᵀ·Δλ / ∫ȳ·D65 (sums to ≈ I).
    pub cell: Vec<Mat3>,
    /// Each cell's XYZ response to white (ρ = 1), normalised so Y sums to 1.
    pub white_xyz: Vec<Xyz>,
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
        // The working space's RGB, and the basis reading that RGB as a spectrum.
        let matrices = config.colour_space.matrices();
        let basis = basis_of(config).in_space(&config.colour_space);
        let mut y_norm = 0.0;
        let mut raw = Vec::with_capacity(cells);
        for &l in &lambda {
            let cmf = config.cmf.sample(l);
            let e = illuminant::d65(l);
            y_norm += cmf.0[1] * e * STEP_NM;
            raw.push((cmf * e * STEP_NM, basis.at(l)));
        }
        let mut cell = Vec::with_capacity(cells);
        let mut white_xyz = Vec::with_capacity(cells);
        let mut sensitivity = Vec::with_capacity(cells);
        for (xyz, b) in &raw {
            let xyz = Xyz(xyz.0.map(|v| v / y_norm));
            let rgb = matrices.rgb_of(xyz);
            cell.push(Mat3::outer(rgb.0, *b));
            white_xyz.push(xyz);
            let [x, y, z] = xyz.0;
            sensitivity.push(x + y + z);
        }
        let offset = lambda.iter().map(|&l| config.offset_at(l)).collect();
        Ok(Response {
            lambda,
            cell,
            white_xyz,
            sensitivity,
            offset,
        })
    }

    /// Placement density p = w^α·|du/dλ|^β per cell.
    pub(crate) fn placement_density(&self, alpha: f64, beta: f64) -> Vec<f64> {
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
        let mut white = vec![Xyz::default(); bins];
        let mut weight_sum = vec![0.0; bins];
        let mut offset_sum = vec![0.0; bins];
        let mut bin = 0;
        for (i, &l) in self.lambda.iter().enumerate() {
            while bin + 1 < bins && l >= edges[bin + 1] {
                bin += 1;
            }
            matrices[bin] += self.cell[i];
            white[bin] += self.white_xyz[i];
            weight_sum[bin] += self.sensitivity[i];
            offset_sum[bin] += self.sensitivity[i] * self.offset[i];
        }
        // Divide out the basis's residual so that Σ K_n = I exactly.
        let total: Mat3 = matrices.iter().copied().sum();
        let correction = total.inverse().unwrap_or(Mat3::IDENTITY);
        let mut samples = Vec::with_capacity(bins);
        let mut sum = Mat3::ZERO;
        let mut white_sum = Xyz::default();
        for n in 0..bins {
            let matrix = matrices[n] * correction;
            sum += matrix;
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
            white_sum += white[n];
            samples.push(Sample {
                index: n,
                wavelength_nm,
                weight: edges[n + 1] - edges[n],
                // The table's serialised weights: the bin's XYZ response to white.
                xyz_weight: white[n].0,
                offset,
                matrix,
            });
        }
        Table::assemble(config, samples, sum, white_sum.0)
    }

    /// The wavelength in [lo, hi) below which fraction `q` of the bin's observer
    /// sensitivity lies.
    pub(crate) fn sensitivity_quantile(&self, lo: f64, hi: f64, q: f64) -> f64 {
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
    pub(crate) fn offset_at_wavelength(&self, l: f64) -> f64 {
        let x = ((l - VisibleGrid::RANGE_NM.0) / STEP_NM - 0.5)
            .clamp(0.0, (self.offset.len() - 1) as f64);
        let i = (x.floor() as usize).min(self.offset.len() - 2);
        let t = x - i as f64;
        self.offset[i] * (1.0 - t) + self.offset[i + 1] * t
    }

    /// The wavelength in `[lo, hi]` at which the interpolated u equals `offset`
    /// (the nearer end when it lies outside u's range there; u is monotone).
    pub(crate) fn wavelength_at_offset(&self, offset: f64, lo: f64, hi: f64) -> f64 {
        let (ulo, uhi) = (self.offset_at_wavelength(lo), self.offset_at_wavelength(hi));
        let falling = ulo >= uhi;
        let (mut a, mut b) = (lo, hi);
        for _ in 0..48 {
            let mid = 0.5 * (a + b);
            if (self.offset_at_wavelength(mid) > offset) == falling {
                a = mid;
            } else {
                b = mid;
            }
        }
        0.5 * (a + b)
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
