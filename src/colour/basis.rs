//! Spectral upsampling: a reflectance spectrum for a linear-sRGB colour.
//!
//! Mallett & Yuksel, "Spectral Primary Decomposition for Rendering with sRGB
//! Reflectance" (EGSR 2019), give three non-negative spectra b_r, b_g, b_b that
//! sum to 1 at every wavelength. A linear-sRGB colour c in [0, 1]³ becomes the
//! reflectance ρ(λ) = c_r·b_r(λ) + c_g·b_g(λ) + c_b·b_b(λ), which is itself in
//! [0, 1], and white (1, 1, 1) becomes the perfect reflector. The basis is fitted
//! so that ρ, lit by D65 and seen by the CIE 1931 2° observer, reproduces c.

use crate::colour::colorimetry::Colorimetry;
use crate::colour::data::mallett2019::MALLETT2019_SRGB;
use crate::colour::grid::VisibleGrid;
use crate::colour::interpolate::interpolate_row;
use crate::colour::observer::Cmf;
use crate::colour::space::XYZ_TO_SRGB;
use crate::colour::spectra;
use serde::Serialize;
use std::sync::OnceLock;

/// Which spectral-upsampling basis reads a linear-sRGB colour as a spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Basis {
    /// Mallett & Yuksel (2019): smooth, non-negative, a partition of unity that
    /// keeps red in the long wavelengths. The default.
    Mallett2019,
    /// The least-squares basis fitted to the training reflectances ([`fitted`]):
    /// the best linear estimate of measured spectra, not confined to [0, 1].
    Fitted,
}

impl Basis {
    /// Every basis, in the order `--help` lists them.
    pub const ALL: [Basis; 2] = [Basis::Mallett2019, Basis::Fitted];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Basis::Fitted => "fitted",
            Basis::Mallett2019 => "mallett2019",
        }
    }

    /// (b_r, b_g, b_b) at `lambda_nm`.
    pub fn at(self, lambda_nm: f64) -> [f64; 3] {
        match self {
            Basis::Fitted => fitted_at(lambda_nm),
            Basis::Mallett2019 => mallett2019(lambda_nm),
        }
    }
}

/// The wavelengths the basis is tabulated over, nm.
pub const MALLETT2019_RANGE_NM: (f64, f64) = (380.0, 780.0);

/// (b_r, b_g, b_b) at `lambda_nm`: the published 5 nm table, linearly
/// interpolated, zero outside [`MALLETT2019_RANGE_NM`] and for NaN.
pub fn mallett2019(lambda_nm: f64) -> [f64; 3] {
    interpolate_row(&MALLETT2019_SRGB, lambda_nm).map_or([0.0; 3], |r| [r[1], r[2], r[3]])
}

/// The reflectance at `lambda_nm` of the linear-sRGB colour `rgb` under the
/// Mallett–Yuksel basis.
pub fn mallett2019_reflectance(rgb: [f64; 3], lambda_nm: f64) -> f64 {
    let b = mallett2019(lambda_nm);
    rgb[0] * b[0] + rgb[1] * b[1] + rgb[2] * b[2]
}

/// The best linear estimate of a measured reflectance from its linear sRGB,
/// wavelength by wavelength, at 1 nm over 380–780 nm.
///
/// At each λ, b(λ) minimises Σ_i (ρ_i(λ) − b(λ)·c_i)² over the training spectra
/// ([`spectra::training_sets`]), c_i their linear sRGB under D65 (CIE 1931 2°),
/// subject to b(λ)·(1, 1, 1) = 1 so that white is the perfect reflector and
/// grey stays flat. Then ∫ CMF·D65·bᵀ maps c back to itself for every training
/// colour on average, and the partial integrals over any band, which are what
/// a dispersed edge shows, are the least-squares best that any linear map from
/// RGB can give. Not confined to [0, 1]: it is an estimator, not a reflectance.
pub fn fitted() -> &'static [[f64; 3]] {
    static BASIS: OnceLock<Vec<[f64; 3]>> = OnceLock::new();
    BASIS.get_or_init(fit_basis)
}

/// [`fitted`] at `lambda_nm`, linearly interpolated, zero outside 380–780 nm.
pub fn fitted_at(lambda_nm: f64) -> [f64; 3] {
    let table = fitted();
    let x = lambda_nm - VisibleGrid::FIRST_NM as f64;
    if !(0.0..=(table.len() - 1) as f64).contains(&x) {
        return [0.0; 3];
    }
    let i = (x.floor() as usize).min(table.len() - 2);
    let t = x - i as f64;
    let (a, b) = (table[i], table[i + 1]);
    [0, 1, 2].map(|k| a[k] * (1.0 - t) + b[k] * t)
}

fn fit_basis() -> Vec<[f64; 3]> {
    let colorimetry = Colorimetry::new(Cmf::Cie1931);
    let last = VisibleGrid::LAST_NM as f64;
    let samples: Vec<(Vec<f64>, [f64; 3])> = spectra::training_sets()
        .iter()
        .flat_map(|set| set.iter())
        .map(|r| {
            let values = r.resample(VisibleGrid::FIRST_NM as f64, last, 1.0);
            let rgb = XYZ_TO_SRGB.apply(colorimetry.xyz(&values));
            (values, rgb)
        })
        .collect();
    // Normal equations: A = Σ c cᵀ is shared by every wavelength.
    let mut a = [[0.0; 3]; 3];
    for (_, c) in &samples {
        for r in 0..3 {
            for k in 0..3 {
                a[r][k] += c[r] * c[k];
            }
        }
    }
    let a_inv = crate::Mat3(a)
        .inverse()
        .expect("the training colours span RGB");
    let ones = a_inv.apply([1.0; 3]);
    let ones_norm = ones[0] + ones[1] + ones[2];
    (0..VisibleGrid::LEN)
        .map(|i| {
            let mut g = [0.0; 3];
            for (values, c) in &samples {
                for k in 0..3 {
                    g[k] += c[k] * values[i];
                }
            }
            let free = a_inv.apply(g);
            // Lagrange step onto b·(1, 1, 1) = 1.
            let excess = (1.0 - (free[0] + free[1] + free[2])) / ones_norm;
            [0, 1, 2].map(|k| free[k] + excess * ones[k])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_is_a_partition_of_unity_in_the_unit_interval() {
        for row in MALLETT2019_SRGB {
            let b = mallett2019(row[0]);
            assert_eq!(b, [row[1], row[2], row[3]]);
            // The published table sums to 1 within 1e-5 (its fit's tolerance).
            assert!(
                (b.iter().sum::<f64>() - 1.0).abs() < 2e-5,
                "{}: {b:?}",
                row[0]
            );
            assert!(
                b.iter().all(|v| (0.0..=1.0).contains(v)),
                "{}: {b:?}",
                row[0]
            );
        }
    }

    #[test]
    fn range_spacing_and_published_values() {
        let (first, last) = (
            MALLETT2019_SRGB[0],
            MALLETT2019_SRGB[MALLETT2019_SRGB.len() - 1],
        );
        assert_eq!((first[0], last[0]), MALLETT2019_RANGE_NM);
        assert!(
            MALLETT2019_SRGB
                .windows(2)
                .all(|p| p[1][0] - p[0][0] == 5.0)
        );
        assert_eq!(
            mallett2019(380.0),
            [0.327457413827055, 0.331861713085874, 0.340680791548052]
        );
        assert_eq!(mallett2019(379.9), [0.0; 3]);
        assert_eq!(mallett2019(780.1), [0.0; 3]);
        assert_eq!(mallett2019(f64::NAN), [0.0; 3]);
    }

    #[test]
    fn primaries_peak_in_their_own_band() {
        let peak = |k: usize| {
            let row = MALLETT2019_SRGB
                .iter()
                .max_by(|a, b| a[k + 1].total_cmp(&b[k + 1]));
            row.unwrap()[0]
        };
        assert!(peak(0) > 600.0, "red peaks at {}", peak(0));
        assert!(
            (500.0..=580.0).contains(&peak(1)),
            "green peaks at {}",
            peak(1)
        );
        assert!(peak(2) < 480.0, "blue peaks at {}", peak(2));
    }

    #[test]
    fn white_is_the_perfect_reflector() {
        for lambda in (380..=780).map(f64::from) {
            let rho = mallett2019_reflectance([1.0; 3], lambda);
            assert!((rho - 1.0).abs() < 2e-5, "{lambda}: {rho}");
            assert!((mallett2019_reflectance([0.5; 3], lambda) - 0.5 * rho).abs() < 1e-15);
        }
    }
}
