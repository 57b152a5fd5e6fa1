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
        Method::Spectral(_) => config.basis().expect("the spectral method has a basis"),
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
            let cmf = config.cmf().sample(l);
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
            // The cell where the running sum reaches the target (there is one: the
            // target is below the total). Where the sum meets the target exactly at a
            // cell's end, stopping there or at the next cell's start is the same edge.
            while let Some(&d) = density.get(cell) {
                if cumulative + d >= target {
                    break;
                }
                cumulative += d;
                cell += 1;
            }
            // Interpolate within the cell so edges move continuously with the target.
            let frac = density
                .get(cell)
                .map_or(1.0, |&d| (target - cumulative) / d);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Spectral;
    use crate::colour::working_space::ColourSpace;

    /// A response over the usual grid whose sensitivity and offset are given
    /// functions of λ (no matrices): quantiles and inverses worked out by hand.
    fn synthetic(sensitivity: impl Fn(f64) -> f64, offset: impl Fn(f64) -> f64) -> Response {
        let lambda: Vec<f64> = (0..4000).map(|i| 380.05 + 0.1 * i as f64).collect();
        Response {
            cell: vec![Mat3::ZERO; lambda.len()],
            white_xyz: vec![Xyz::default(); lambda.len()],
            sensitivity: lambda.iter().map(|&l| sensitivity(l)).collect(),
            offset: lambda.iter().map(|&l| offset(l)).collect(),
            lambda,
        }
    }

    fn close(a: f64, b: f64, tolerance: f64) -> bool {
        (a - b).abs() <= tolerance
    }

    #[test]
    fn the_basis_is_the_spectral_methods_own_or_the_spaces_best() {
        let mut config = Config::spectral(4);
        config.method = Method::Spectral(Spectral {
            basis: Some(Basis::Fitted),
            frames: 1,
        });
        assert_eq!(basis_of(&config), Basis::Fitted);
        let diagonal = Config {
            colour_space: ColourSpace::Rec2020,
            ..Config::default()
        };
        assert_eq!(basis_of(&diagonal), Basis::Mallett2019);
    }

    #[test]
    fn the_grid_is_4000_cells_of_a_tenth_of_a_nanometre() {
        let r = Response::new(&Config::spectral(4)).unwrap();
        assert_eq!(r.lambda.len(), 4000);
        assert!(close(r.lambda[0], 380.05, 1e-9));
        assert!(close(r.lambda[1] - r.lambda[0], 0.1, 1e-9));
        assert!(close(r.lambda[3999], 779.95, 1e-9));
        for field in [
            r.cell.len(),
            r.white_xyz.len(),
            r.sensitivity.len(),
            r.offset.len(),
        ] {
            assert_eq!(field, 4000);
        }
    }

    #[test]
    fn white_integrates_to_the_d65_white_point() {
        // CIE 1931 2° and D65 over 380–780 nm: the white point (0.95047, 1, 1.08883)
        // of CIE 15, Y normalised to 1.
        let r = Response::new(&Config::spectral(4)).unwrap();
        let white: Xyz = r.white_xyz.iter().copied().sum();
        assert!(close(white.0[1], 1.0, 1e-12), "{white:?}");
        assert!(close(white.0[0], 0.95047, 1e-3), "{white:?}");
        assert!(close(white.0[2], 1.08883, 1e-3), "{white:?}");
        // The sensitivity is x̄ + ȳ + z̄ of each cell: X + Y + Z in total.
        let total: f64 = r.sensitivity.iter().sum();
        assert!(close(total, 0.95047 + 1.0 + 1.08883, 2e-3), "{total}");
        let mid = 1700; // 550.05 nm
        let [x, y, z] = r.white_xyz[mid].0;
        assert!(close(r.sensitivity[mid], x + y + z, 1e-15));
        assert!(
            y > x && x > z,
            "at 550 nm ȳ > x̄ > z̄: {:?}",
            r.white_xyz[mid]
        );
    }

    #[test]
    fn each_cell_maps_a_colour_to_its_spectrum_seen_in_rgb() {
        // K_cell = rgb(cell) · b(λ)ᵀ: applied to white (Mallett–Yuksel's basis is a
        // partition of unity, b·(1, 1, 1) = 1) it gives the cell's RGB, and the
        // cells together reproduce the primaries to about 1e-3.
        let config = Config::spectral(4);
        let r = Response::new(&config).unwrap();
        let matrices = config.colour_space.matrices();
        for i in [0, 1234, 1700, 2700, 3999] {
            let rgb = matrices.rgb_of(r.white_xyz[i]).0;
            let seen = r.cell[i].apply([1.0; 3]);
            for k in 0..3 {
                assert!(close(seen[k], rgb[k], 1e-12), "cell {i}: {seen:?} {rgb:?}");
            }
            let b = Basis::Mallett2019
                .in_space(&crate::ColourSpace::Srgb)
                .at(r.lambda[i]);
            let red = r.cell[i].apply([1.0, 0.0, 0.0]);
            for k in 0..3 {
                assert!(close(red[k], rgb[k] * b[0], 1e-12), "cell {i}");
            }
        }
        let total: Mat3 = r.cell.iter().copied().sum();
        assert!(total.max_abs_diff(&Mat3::IDENTITY) < 2e-3, "{total:?}");
    }

    #[test]
    fn offsets_are_the_dispersion_normalised_to_f_and_c() {
        // Cauchy's model about sodium D: u(D) = 0, u(F) − u(C) = 1, at the
        // reference tool's lines (F 486.1, D 589.3, C 656.3 nm).
        let r = Response::new(&Config::spectral(4)).unwrap();
        let (f, d, c) = (486.1, 589.3, 656.3);
        assert!(close(r.offset_at_wavelength(d), 0.0, 1e-6));
        let fc = r.offset_at_wavelength(f) - r.offset_at_wavelength(c);
        assert!(close(fc, 1.0, 1e-6), "{fc}");
    }

    #[test]
    fn the_placement_density_is_sensitivity_and_slope_to_their_powers() {
        // w = 2 + λ/100, u = λ²/1000: du/dλ = λ/500 (central differences are
        // exact for a parabola; one-sided at the ends, off by half a cell).
        let r = synthetic(|l| 2.0 + l / 100.0, |l| -l * l / 1000.0);
        let w = r.placement_density(1.0, 0.0);
        let s = r.placement_density(0.0, 1.0);
        let ws = r.placement_density(0.5, 2.0);
        for i in [1, 1000, 2500, 3998] {
            let l = r.lambda[i];
            let (sens, slope) = (2.0 + l / 100.0, l / 500.0);
            assert!(close(w[i], sens, 1e-9), "{i}: {} {sens}", w[i]);
            assert!(close(s[i], slope, 1e-9), "{i}: {} {slope}", s[i]);
            assert!(close(ws[i], sens.sqrt() * slope * slope, 1e-9), "{i}");
        }
        assert!(close(s[0], (380.05 + 0.05) / 500.0, 1e-9), "{}", s[0]);
        assert!(close(s[3999], (779.95 - 0.05) / 500.0, 1e-9), "{}", s[3999]);
        // A cell that sees nothing keeps a positive density, so quantiles still move.
        let dark = synthetic(|l| if l < 500.0 { 0.0 } else { 1.0 }, |l| l);
        let d = dark.placement_density(1.0, 0.0);
        assert!(d[0] > 0.0 && d[0] < 1e-11, "{}", d[0]);
        assert!(close(d[3000], 1.0, 1e-9));
    }

    #[test]
    fn bin_edges_sit_at_equal_quantiles_of_the_density() {
        let flat = synthetic(|_| 1.0, |l| l);
        let edges = flat.bin_edges(4, 1.0, 0.0);
        for (edge, want) in edges.iter().zip([380.0, 480.0, 580.0, 680.0, 780.0]) {
            assert!(close(*edge, want, 1e-6), "{edges:?}");
        }
        // Three times the density past 580 nm: 800 in all, quarters at 580,
        // 580 + 200/3 and 580 + 400/3 nm.
        let step = synthetic(|l| if l < 580.0 { 1.0 } else { 3.0 }, |l| l);
        let edges = step.bin_edges(4, 1.0, 0.0);
        let want = [
            380.0,
            580.0,
            580.0 + 200.0 / 3.0,
            580.0 + 400.0 / 3.0,
            780.0,
        ];
        for (edge, want) in edges.iter().zip(want) {
            assert!(close(*edge, want, 1e-6), "{edges:?}");
        }
        // Within a cell the edge moves with the target: the eighths of 400 nm.
        let edges = flat.bin_edges(3, 1.0, 0.0);
        assert!(close(edges[1], 380.0 + 400.0 / 3.0, 1e-6), "{edges:?}");
        assert_eq!(flat.bin_edges(1, 1.0, 0.0), vec![380.0, 780.0]);
    }

    #[test]
    fn a_bin_collects_the_cells_whose_centres_it_holds() {
        let config = Config::spectral(3);
        let r = Response::new(&config).unwrap();
        // 500.05 nm is the centre of cell 1200: it starts the second bin.
        let edges = [380.0, 500.05, 600.0, 780.0];
        let table = r.table(&config, &edges);
        let sum = |lo: usize, hi: usize| -> Xyz { r.white_xyz[lo..hi].iter().copied().sum() };
        let bins = [sum(0, 1200), sum(1200, 2200), sum(2200, 4000)];
        for (sample, want) in table.samples.iter().zip(bins) {
            for k in 0..3 {
                assert!(close(sample.xyz_weight[k], want.0[k], 1e-12), "{sample:?}");
            }
        }
        let white: Xyz = r.white_xyz.iter().copied().sum();
        for k in 0..3 {
            assert!(close(table.xyz_weight_sum[k], white.0[k], 1e-12));
        }
        // The weights are the bins' widths, the indices their order.
        let widths = [120.05, 99.95, 180.0];
        for (n, (sample, width)) in table.samples.iter().zip(widths).enumerate() {
            assert_eq!(sample.index, n);
            assert!(close(sample.weight, width, 1e-9));
        }
    }

    #[test]
    fn the_matrices_are_the_bins_integrals_corrected_to_the_identity() {
        let config = Config::spectral(3);
        let r = Response::new(&config).unwrap();
        let edges = [380.0, 480.0, 580.0, 780.0];
        let table = r.table(&config, &edges);
        let total: Mat3 = r.cell.iter().copied().sum();
        let correction = total.inverse().unwrap();
        let cells = [(0, 1000), (1000, 2000), (2000, 4000)];
        let mut sum = Mat3::ZERO;
        for (sample, (lo, hi)) in table.samples.iter().zip(cells) {
            let bin: Mat3 = r.cell[lo..hi].iter().copied().sum();
            assert!(sample.matrix.max_abs_diff(&(bin * correction)) < 1e-12);
            sum += sample.matrix;
        }
        assert!(sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12, "{sum:?}");
        assert!(table.sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12);
        // Uncorrected, the bins would miss the identity by the basis's residual.
        assert!(total.max_abs_diff(&Mat3::IDENTITY) > 1e-6);
    }

    #[test]
    fn a_bins_offset_is_its_sensitivity_weighted_mean() {
        // u = λ and w = 1 below 500 nm, 3 above: the bin 450–550 has mean
        // (50·475 + 150·525)/200 = 512.5 nm, and its sample sits where u is that.
        let config = Config::spectral(3);
        let mut r = Response::new(&config).unwrap();
        let other = synthetic(|l| if l < 500.0 { 1.0 } else { 3.0 }, |l| l);
        r.sensitivity = other.sensitivity;
        r.offset = other.offset;
        let table = r.table(&config, &[380.0, 450.0, 550.0, 780.0]);
        let s = &table.samples[1];
        assert!(close(s.offset, 512.5, 1e-6), "{s:?}");
        assert!(close(s.wavelength_nm, 512.55, 1e-6), "{s:?}");
        // A bin without cells takes the offset at its middle.
        let table = r.table(&config, &[380.0, 500.0, 500.0, 780.0]);
        assert!(
            close(table.samples[1].offset, 500.0, 1e-9),
            "{:?}",
            table.samples[1]
        );
        assert!(close(table.samples[1].wavelength_nm, 500.0, 1e-9));
        // Given wavelengths are kept, with the offset read there.
        // A bin that sees nothing takes the offset at its middle too.
        let dark = synthetic(
            |l| {
                if (600.0..700.0).contains(&l) {
                    0.0
                } else {
                    1.0
                }
            },
            |l| l,
        );
        r.sensitivity = dark.sensitivity;
        let table = r.table(&config, &[380.0, 600.0, 700.0, 780.0]);
        assert!(
            close(table.samples[1].offset, 650.0, 1e-9),
            "{:?}",
            table.samples[1]
        );
        // Cells past the last edge belong to the last bin.
        let short = r.table(&config, &[380.0, 450.0, 550.0, 700.0]);
        let white: Xyz = r.white_xyz[1700..].iter().copied().sum();
        for k in 0..3 {
            assert!(close(short.samples[2].xyz_weight[k], white.0[k], 1e-12));
        }
        let placed = r.table_at(
            &config,
            &[380.0, 450.0, 550.0, 780.0],
            Some(&[400.0, 470.0, 600.0]),
        );
        for (s, l) in placed.samples.iter().zip([400.0, 470.0, 600.0]) {
            assert_eq!(s.wavelength_nm, l);
            assert!(close(s.offset, l, 1e-9), "{s:?}");
        }
    }

    #[test]
    fn sensitivity_quantiles_split_a_bins_sensitivity() {
        let flat = synthetic(|_| 1.0, |l| l);
        assert!(close(
            flat.sensitivity_quantile(400.0, 500.0, 0.25),
            425.0,
            1e-9
        ));
        assert!(close(
            flat.sensitivity_quantile(400.0, 500.0, 0.0),
            400.0,
            1e-9
        ));
        assert!(close(
            flat.sensitivity_quantile(400.0, 500.0, 1.0),
            500.0,
            1e-9
        ));
        // Weighted 1 : 3 about 450 nm: a quarter of the bin's sensitivity lies below 450.
        let step = synthetic(|l| if l < 450.0 { 1.0 } else { 3.0 }, |l| l);
        assert!(close(
            step.sensitivity_quantile(400.0, 500.0, 0.25),
            450.0,
            1e-9
        ));
        assert!(close(
            step.sensitivity_quantile(400.0, 500.0, 0.625),
            475.0,
            1e-9
        ));
        // A cell centred on the upper bound is not the bin's: 1000 cells, not 1001.
        assert!(close(
            flat.sensitivity_quantile(400.0, 500.05, 0.5),
            450.0,
            1e-9
        ));
        assert!(close(
            flat.sensitivity_quantile(400.05, 500.0, 0.0),
            400.05,
            1e-9
        ));
        // Nothing seen: the middle of the bin.
        let dark = synthetic(|l| if l < 600.0 { 0.0 } else { 1.0 }, |l| l);
        assert!(close(
            dark.sensitivity_quantile(400.0, 500.0, 0.5),
            450.0,
            1e-9
        ));
        // Cells of zero sensitivity before the first seen one are passed over.
        assert!(close(
            dark.sensitivity_quantile(550.0, 650.0, 0.5),
            625.0,
            1e-9
        ));
    }

    #[test]
    fn offsets_and_wavelengths_invert_each_other() {
        let rising = synthetic(|_| 1.0, |l| l / 100.0);
        assert!(close(rising.offset_at_wavelength(512.34), 5.1234, 1e-12));
        // Past the first and last centres u is held.
        assert!(close(rising.offset_at_wavelength(380.0), 3.8005, 1e-12));
        assert!(close(rising.offset_at_wavelength(780.0), 7.7995, 1e-12));
        assert!(close(rising.offset_at_wavelength(779.97), 7.7995, 1e-12));
        assert!(close(
            rising.wavelength_at_offset(5.1234, 500.0, 520.0),
            512.34,
            1e-9
        ));
        let falling = synthetic(|_| 1.0, |l| -l / 100.0);
        assert!(close(
            falling.wavelength_at_offset(-5.1234, 500.0, 520.0),
            512.34,
            1e-9
        ));
        // An offset outside u's range there: the nearer end.
        assert!(close(
            rising.wavelength_at_offset(9.0, 500.0, 520.0),
            520.0,
            1e-9
        ));
        assert!(close(
            falling.wavelength_at_offset(-9.0, 500.0, 520.0),
            520.0,
            1e-9
        ));
        assert!(close(
            rising.wavelength_at_offset(1.0, 500.0, 520.0),
            500.0,
            1e-9
        ));
        // The grid's nearest centre to an offset, within the bounds.
        assert!(close(
            rising.wavelength_of_offset(5.1234, 500.0, 520.0),
            512.35,
            1e-9
        ));
        assert!(close(
            rising.wavelength_of_offset(9.0, 500.0, 520.0),
            519.95,
            1e-9
        ));
        assert!(close(
            rising.wavelength_of_offset(5.0, 500.05, 500.05),
            500.05,
            1e-9
        ));
        assert!(close(
            rising.wavelength_of_offset(5.0, 500.06, 500.07),
            500.065,
            1e-9
        ));
        // Two centres equally near: the shorter wavelength.
        let mut steps = synthetic(|_| 1.0, |_| 0.0);
        for (i, u) in steps.offset.iter_mut().enumerate() {
            *u = i as f64;
        }
        let between = steps.wavelength_of_offset(500.5, 380.0, 780.0);
        assert!(close(between, 430.05, 1e-9), "{between}");
    }
}
