//! Spectral upsampling: a reflectance spectrum for a linear-sRGB colour.
//!
//! Mallett & Yuksel, "Spectral Primary Decomposition for Rendering with sRGB
//! Reflectance" (EGSR 2019), give three non-negative spectra b_r, b_g, b_b that
//! sum to 1 at every wavelength. A linear-sRGB colour c in [0, 1]³ becomes the
//! reflectance ρ(λ) = c_r·b_r(λ) + c_g·b_g(λ) + c_b·b_b(λ), which is itself in
//! [0, 1], and white (1, 1, 1) becomes the perfect reflector. The basis is fitted
//! so that ρ, lit by D65 and seen by the CIE 1931 2° observer, reproduces c.

use crate::choice::choice;
use crate::colour::colorimetry::Colorimetry;
use crate::colour::data::mallett2019::MALLETT2019_SRGB;
use crate::colour::grid::VisibleGrid;
use crate::colour::interpolate::interpolate_row;
use crate::colour::matrix::Mat3;
use crate::colour::observer::Cmf;
use crate::colour::spectra;
use crate::colour::value::{Rgb, Xyz};
use crate::colour::working_space::ColourSpace;
use std::sync::OnceLock;

choice! {
    /// Which spectral-upsampling basis reads a colour as a spectrum.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum Basis {
        /// Mallett & Yuksel (2019): smooth, non-negative, a partition of unity that
        /// keeps red in the long wavelengths. The default. Built for sRGB: in another
        /// working space a colour is first converted to linear sRGB (the conjugated
        /// basis), so a colour outside sRGB becomes a spectrum with negative parts.
        Mallett2019 = "mallett2019",
        /// The least-squares basis fitted to the training reflectances (`fitted`):
        /// the best linear estimate of measured spectra, not confined to [0, 1].
        /// Built for sRGB, conjugated into other spaces like [`Basis::Mallett2019`].
        Fitted = "fitted",
        /// Three smooth bands built for the working space (`GamutBands`): a
        /// non-negative partition of unity whose edges are fitted so that each band's
        /// colour in the space comes as close as it can to that primary's unit vector.
        Gamut = "gamut",
    }
}

impl Basis {
    /// The spectral method's most accurate basis in `space`, as measured with
    /// `specgen eval` (docs/colour-spaces.md gives the figures): the Mallett–Yuksel
    /// basis, read through the space's conversion from sRGB, in every space so far.
    pub(crate) fn default_for(_space: &ColourSpace) -> Basis {
        Basis::Mallett2019
    }

    /// (b_r, b_g, b_b) at `lambda_nm`, for linear sRGB.
    #[cfg(test)]
    pub(crate) fn at(self, lambda_nm: f64) -> [f64; 3] {
        self.in_space(&ColourSpace::Srgb).at(lambda_nm)
    }

    /// The basis reading colours of `space` (which must be valid).
    pub(crate) fn in_space(self, space: &ColourSpace) -> SpaceBasis {
        let kind = match self {
            Basis::Gamut => SpaceBasisKind::Gamut(GamutBands::fit(space)),
            srgb_basis => SpaceBasisKind::Srgb {
                basis: srgb_basis,
                // ρ = b·c_sRGB = b·(A⁻¹ c): the row b(λ) times A⁻¹.
                to_srgb: (!space.is_srgb()).then(|| space.matrices().rgb_to_srgb),
            },
        };
        SpaceBasis { kind }
    }
}

/// A [`Basis`] in the coordinates of one working space: (b_r, b_g, b_b)(λ)
/// with ρ(λ) = b(λ)·c for a colour c of that space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SpaceBasis {
    kind: SpaceBasisKind,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum SpaceBasisKind {
    /// An sRGB basis, conjugated when the space is not sRGB.
    Srgb {
        basis: Basis,
        to_srgb: Option<Mat3>,
    },
    Gamut(GamutBands),
}

impl SpaceBasis {
    /// (b_r, b_g, b_b) at `lambda_nm`.
    pub(crate) fn at(&self, lambda_nm: f64) -> [f64; 3] {
        match &self.kind {
            SpaceBasisKind::Srgb { basis, to_srgb } => {
                let b = match basis {
                    Basis::Fitted => fitted_at(lambda_nm),
                    _ => mallett2019(lambda_nm),
                };
                match to_srgb {
                    None => b,
                    Some(m) => [0, 1, 2].map(|c| (0..3).map(|k| b[k] * m.at(k, c)).sum()),
                }
            }
            SpaceBasisKind::Gamut(bands) => bands.at(lambda_nm),
        }
    }
}

/// Three bands that partition the visible range smoothly:
///
/// ```text
/// b_b(λ) = 1 − σ((λ − λ_bg)/w),  b_r(λ) = σ((λ − λ_gr)/w),  b_g = 1 − b_b − b_r
/// ```
///
/// with σ the logistic function. Each is in [0, 1], they sum to 1 (white is the
/// perfect reflector, grey stays flat), and every transition takes the same
/// width `GamutBands::WIDTH_NM` (10-90 % over 4.4·w), so the spectra are as
/// smooth as measured LED and filter edges. The two edges λ_bg < λ_gr are
/// fitted per space: they minimise Σ_k ‖RGB(b_k) − e_k‖², each band's colour
/// (lit by D65, CIE 1931 2°, converted into the space) against that primary's
/// unit vector. A wider gamut moves the edges apart from the green band's
/// centre less than it narrows what each band must reach, so its bands are
/// more saturated than sRGB's; no smooth spectrum reaches primaries on the
/// spectral locus (Rec.2020) or outside it (ACES), so the fit is a best
/// approach, and the spectral method divides out what remains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct GamutBands {
    /// Blue-green edge λ_bg, nm.
    pub(crate) blue_green_nm: f64,
    /// Green-red edge λ_gr, nm.
    pub(crate) green_red_nm: f64,
}

impl GamutBands {
    /// The logistic width w of both edges, nm.
    pub(crate) const WIDTH_NM: f64 = 10.0;

    /// (b_r, b_g, b_b) at `lambda_nm`; zero outside 380–780 nm and for NaN.
    pub(crate) fn at(&self, lambda_nm: f64) -> [f64; 3] {
        let (lo, hi) = VisibleGrid::RANGE_NM;
        if !(lo..=hi).contains(&lambda_nm) {
            return [0.0; 3];
        }
        let (rise_g, rise_r) = (
            Self::rise(lambda_nm, self.blue_green_nm),
            Self::rise(lambda_nm, self.green_red_nm),
        );
        [rise_r, rise_g - rise_r, 1.0 - rise_g]
    }

    /// σ((λ − edge)/w): 0 well below the edge, ½ on it, 1 well above.
    fn rise(lambda_nm: f64, edge_nm: f64) -> f64 {
        1.0 / (1.0 + (-(lambda_nm - edge_nm) / Self::WIDTH_NM).exp())
    }

    /// The bands fitted to `space`'s primaries (see [`GamutBands`]). A named
    /// space's fit is kept for the life of the process: the search integrates
    /// a few thousand candidate bands, and every table, eval and preview of that
    /// space and basis asks for it again.
    pub(crate) fn fit(space: &ColourSpace) -> GamutBands {
        static NAMED: [OnceLock<GamutBands>; ColourSpace::NAMED.len()] =
            [const { OnceLock::new() }; ColourSpace::NAMED.len()];
        match ColourSpace::NAMED.iter().position(|named| named == space) {
            Some(i) => *NAMED[i].get_or_init(|| Self::search(space)),
            None => Self::search(space),
        }
    }

    /// The least-miss edges for `space`, by a coarse grid search refined three
    /// times around its best point.
    ///
    /// Every band is a difference of rises (b_r = σ_gr, b_g = σ_bg − σ_gr,
    /// b_b = 1 − σ_bg), so each band's XYZ is one of R(e) = Σ w(λ)·σ((λ − e)/w)
    /// at the two edges, or the total: a grid of n × n edge pairs integrates
    /// 2n rises rather than n² band sets.
    fn search(space: &ColourSpace) -> GamutBands {
        let colorimetry = Colorimetry::new(Cmf::Cie1931);
        let matrices = space.matrices();
        let (lo, hi) = VisibleGrid::RANGE_NM;
        let seen: Vec<(f64, Xyz)> = colorimetry
            .weights
            .iter()
            .enumerate()
            .map(|(i, &w)| (VisibleGrid::wavelength(i), w))
            .filter(|(lambda, _)| (lo..=hi).contains(lambda))
            .collect();
        let total: Xyz = seen.iter().map(|&(_, w)| w).sum();
        let rise_xyz = |edge: f64| -> Xyz {
            seen.iter()
                .map(|&(lambda, w)| w * Self::rise(lambda, edge))
                .sum()
        };
        // Σ_k ‖RGB(b_k) − e_k‖² from the rises at the two edges.
        let cost = |rise_bg: Xyz, rise_gr: Xyz| {
            let xyz = [rise_gr, rise_bg - rise_gr, total - rise_bg];
            (0..3)
                .map(|k| {
                    let rgb = matrices.rgb_of(xyz[k]).0;
                    (0..3)
                        .map(|j| (rgb[j] - if j == k { 1.0 } else { 0.0 }).powi(2))
                        .sum::<f64>()
                })
                .sum::<f64>()
        };
        // A coarse grid, then finer ones around the best point.
        let mut best = (f64::INFINITY, 480.0, 580.0);
        let grid = |centre: (f64, f64), half: f64, step: f64, best: &mut (f64, f64, f64)| {
            let steps = (2.0 * half / step).round() as i32;
            let edges = |centre: f64| -> Vec<(f64, Xyz)> {
                (0..=steps)
                    .map(|i| centre - half + f64::from(i) * step)
                    .map(|edge| (edge, rise_xyz(edge)))
                    .collect()
            };
            let greens_reds = edges(centre.1);
            for (bg, rise_bg) in edges(centre.0) {
                for &(gr, rise_gr) in &greens_reds {
                    // Crossed edges would make the green band negative.
                    if gr <= bg {
                        continue;
                    }
                    let c = cost(rise_bg, rise_gr);
                    if c < best.0 {
                        *best = (c, bg, gr);
                    }
                }
            }
        };
        grid((500.0, 580.0), 100.0, 4.0, &mut best);
        for (half, step) in [(4.0, 0.5), (0.5, 0.05), (0.05, 0.005)] {
            let centre = (best.1, best.2);
            grid(centre, half, step, &mut best);
        }
        GamutBands {
            blue_green_nm: best.1,
            green_red_nm: best.2,
        }
    }
}

/// The wavelengths the basis is tabulated over, nm.
#[cfg(test)]
const MALLETT2019_RANGE_NM: (f64, f64) = (380.0, 780.0);

/// (b_r, b_g, b_b) at `lambda_nm`: the published 5 nm table, linearly
/// interpolated, zero outside 380–780 nm and for NaN.
pub(crate) fn mallett2019(lambda_nm: f64) -> [f64; 3] {
    interpolate_row(&MALLETT2019_SRGB, lambda_nm).map_or([0.0; 3], |r| [r[1], r[2], r[3]])
}

/// The reflectance at `lambda_nm` of the linear-sRGB colour `rgb` under the
/// Mallett–Yuksel basis.
#[cfg(test)]
fn mallett2019_reflectance(rgb: [f64; 3], lambda_nm: f64) -> f64 {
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
pub(crate) fn fitted() -> &'static [[f64; 3]] {
    static BASIS: OnceLock<Vec<[f64; 3]>> = OnceLock::new();
    BASIS.get_or_init(fit_basis)
}

/// [`fitted`] at `lambda_nm`, linearly interpolated, zero outside 380–780 nm.
pub(crate) fn fitted_at(lambda_nm: f64) -> [f64; 3] {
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
    // The training colours in linear sRGB, the space the basis is fitted in.
    let srgb = ColourSpace::Srgb.matrices();
    let samples: Vec<(Vec<f64>, Rgb)> = spectra::training_sets()
        .iter()
        .flat_map(|set| set.iter())
        .map(|r| {
            let values = r.resample(VisibleGrid::FIRST_NM as f64, last, 1.0);
            let rgb = srgb.rgb_of(colorimetry.xyz(&values));
            (values, rgb)
        })
        .collect();
    // Normal equations: A = Σ c cᵀ is shared by every wavelength.
    let a: Mat3 = samples.iter().map(|(_, c)| Mat3::outer(c.0, c.0)).sum();
    let a_inv = a.inverse().expect("the training colours span RGB");
    let ones = a_inv.apply([1.0; 3]);
    let ones_norm = ones[0] + ones[1] + ones[2];
    (0..VisibleGrid::LEN)
        .map(|i| {
            let g: Rgb = samples.iter().map(|(values, c)| *c * values[i]).sum();
            let free = a_inv.apply(g.0);
            // Lagrange step onto b·(1, 1, 1) = 1.
            let excess = (1.0 - (free[0] + free[1] + free[2])) / ones_norm;
            [0, 1, 2].map(|k| free[k] + excess * ones[k])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Σ_k ‖RGB(b_k) − e_k‖² in `space`, each band integrated as a
    /// reflectance at 1 nm: how far the bands' colours are from the unit vectors.
    fn unit_vector_miss(bands: &GamutBands, space: &ColourSpace, colorimetry: &Colorimetry) -> f64 {
        let to_rgb = space.matrices().xyz_to_rgb;
        (0..3)
            .map(|k| {
                let r: Vec<f64> = (380..=780).map(|l| bands.at(f64::from(l))[k]).collect();
                let c = to_rgb.apply(colorimetry.xyz(&r).0);
                (0..3)
                    .map(|j| (c[j] - f64::from(u8::from(j == k))).powi(2))
                    .sum::<f64>()
            })
            .sum::<f64>()
    }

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

    #[test]
    fn the_srgb_basis_reads_the_published_table_between_its_rows() {
        let at550 = [0.00640057277462412, 0.973351115544369, 0.0202483113888087];
        let at555 = [0.00744952868340878, 0.972261079731725, 0.0202893914512066];
        assert_eq!(Basis::Mallett2019.at(550.0), at550);
        let mid = Basis::Mallett2019.at(552.5);
        for k in 0..3 {
            assert!((mid[k] - (at550[k] + at555[k]) / 2.0).abs() < 1e-15);
        }
    }

    #[test]
    fn another_space_reads_its_colours_through_the_published_conversion_to_srgb() {
        // Display P3 to linear sRGB, from the CSS Color 4 matrices (D65 both);
        // specgen's XYZ to sRGB is the reference tool's (Lindbloom's, rounded to
        // 7 digits), 5e-4 from CSS's, while no conjugation would be 0.05 off.
        let p3_to_srgb = [
            [1.2249401762805598, -0.22494017628055996, 0.0],
            [-0.04205695470968816, 1.042056954709688, 0.0],
            [
                -0.019637554590334432,
                -0.07863604555063188,
                1.0982736001409663,
            ],
        ];
        for basis in [Basis::Mallett2019, Basis::Fitted] {
            let p3 = basis.in_space(&ColourSpace::DisplayP3);
            let srgb = basis.in_space(&ColourSpace::Srgb);
            for lambda in [450.0, 550.0, 612.5] {
                let b = srgb.at(lambda);
                assert_eq!(b, basis.at(lambda));
                // ρ = b·c_sRGB = b·(M c_P3): column c of the P3 basis is b·M[.][c].
                let expected: [f64; 3] =
                    [0, 1, 2].map(|c| (0..3).map(|k| b[k] * p3_to_srgb[k][c]).sum());
                let got = p3.at(lambda);
                for c in 0..3 {
                    assert!(
                        (got[c] - expected[c]).abs() < 2e-3,
                        "{basis:?} {lambda}: {got:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_fitted_basis_estimates_the_training_spectra_better_than_mallett() {
        // It is their least-squares estimate under b·(1, 1, 1) = 1, a constraint
        // the Mallett–Yuksel table meets to 2e-5: its residual must be smaller.
        let colorimetry = Colorimetry::new(Cmf::Cie1931);
        let srgb = ColourSpace::Srgb.matrices();
        let residual = |basis: Basis| {
            let mut sum = 0.0;
            for r in spectra::training_sets().iter().flat_map(|set| set.iter()) {
                let values = r.resample(380.0, 780.0, 1.0);
                let c = srgb.rgb_of(colorimetry.xyz(&values)).0;
                for (i, rho) in values.iter().enumerate().step_by(5) {
                    let b = basis.at(380.0 + i as f64);
                    sum += (rho - (b[0] * c[0] + b[1] * c[1] + b[2] * c[2])).powi(2);
                }
            }
            sum
        };
        let (fitted, mallett) = (residual(Basis::Fitted), residual(Basis::Mallett2019));
        assert!(fitted < 0.9 * mallett, "{fitted} against {mallett}");
        // Tabulated at 1 nm over 380–780 nm, zero past either end.
        assert_eq!(Basis::Fitted.at(380.0), super::fitted()[0]);
        assert_eq!(Basis::Fitted.at(780.0), super::fitted()[400]);
        let (a, b) = (super::fitted()[120], super::fitted()[121]);
        let mid = Basis::Fitted.at(500.25);
        for k in 0..3 {
            assert!(
                (mid[k] - (0.75 * a[k] + 0.25 * b[k])).abs() < 1e-15,
                "{mid:?}"
            );
        }
        for outside in [379.5, 780.5, 781.0, 782.0, f64::NAN] {
            assert_eq!(Basis::Fitted.at(outside), [0.0; 3], "{outside}");
        }
        for lambda in [380.0, 500.0, 780.0] {
            let b = Basis::Fitted.at(lambda);
            assert!(
                (b.iter().sum::<f64>() - 1.0).abs() < 1e-12,
                "{lambda}: {b:?}"
            );
        }
    }

    #[test]
    fn gamut_bands_are_logistic_edges_that_sum_to_one() {
        let bands = GamutBands {
            blue_green_nm: 480.0,
            green_red_nm: 580.0,
        };
        // At the blue-green edge: b_b = ½, b_r = σ(−100/10) = 1/(1 + e¹⁰).
        let tail = 1.0 / (1.0 + 22026.465794806718);
        let b = bands.at(480.0);
        let expected = [tail, 0.5 - tail, 0.5];
        for k in 0..3 {
            assert!((b[k] - expected[k]).abs() < 1e-15, "{b:?}");
        }
        let b = bands.at(580.0);
        assert!(
            (b[0] - 0.5).abs() < 1e-15 && (b[2] - tail).abs() < 1e-15,
            "{b:?}"
        );
        assert_eq!(bands.at(379.0), [0.0; 3]);
        assert_eq!(bands.at(f64::NAN), [0.0; 3]);
        assert!(bands.at(780.0)[0] > 0.999);
        let space = Basis::Gamut.in_space(&ColourSpace::Srgb);
        assert_eq!(
            space.at(530.0),
            GamutBands::fit(&ColourSpace::Srgb).at(530.0)
        );
    }

    #[test]
    fn each_named_space_keeps_its_own_fit() {
        for space in ColourSpace::NAMED {
            let fresh = GamutBands::search(&space);
            assert_eq!(GamutBands::fit(&space), fresh, "{space:?}");
            assert_eq!(GamutBands::fit(&space), fresh, "{space:?}");
        }
        // A custom space is fitted afresh; with Rec.2020's primaries it is
        // Rec.2020 (sRGB's matrices are the reference tool's rounded ones, not
        // its primaries' own).
        let custom = ColourSpace::Custom(ColourSpace::Rec2020.primaries());
        assert_eq!(
            GamutBands::fit(&custom),
            GamutBands::fit(&ColourSpace::Rec2020)
        );
        let fits: Vec<GamutBands> = ColourSpace::NAMED.iter().map(GamutBands::fit).collect();
        assert!(fits.windows(2).all(|w| w[0] != w[1]), "{fits:?}");
    }

    #[test]
    fn gamut_bands_are_fitted_to_the_least_miss_of_the_unit_vectors() {
        // The miss is computed apart from the fit's own cost.
        let colorimetry = Colorimetry::new(Cmf::Cie1931);
        let miss = |space: &ColourSpace, bg: f64, gr: f64| {
            let bands = GamutBands {
                blue_green_nm: bg,
                green_red_nm: gr,
            };
            unit_vector_miss(&bands, space, &colorimetry)
        };
        for space in [ColourSpace::Srgb, ColourSpace::Rec2020] {
            let fit = GamutBands::fit(&space);
            let best = miss(&space, fit.blue_green_nm, fit.green_red_nm);
            for step in [0.005, 0.05, 1.0, 10.0] {
                for (dbg, dgr) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
                    let other = miss(&space, fit.blue_green_nm + dbg, fit.green_red_nm + dgr);
                    assert!(
                        best <= other + 1e-12,
                        "{space:?} {fit:?} moved ({dbg}, {dgr})"
                    );
                }
            }
        }
    }

    #[test]
    fn gamut_bands_are_a_smooth_non_negative_partition_of_unity() {
        let adobe_rgb_d50 = ColourSpace::Custom(crate::colour::working_space::Primaries {
            rgb: [[0.64, 0.33], [0.21, 0.71], [0.15, 0.06]],
            white: [0.3457, 0.3585],
        });
        for space in ColourSpace::NAMED.into_iter().chain([adobe_rgb_d50]) {
            let bands = GamutBands::fit(&space);
            assert!(
                430.0 < bands.blue_green_nm && bands.blue_green_nm < bands.green_red_nm,
                "{bands:?}"
            );
            assert!(bands.green_red_nm < 650.0, "{bands:?}");
            let basis = Basis::Gamut.in_space(&space);
            for l in (380..=780).map(f64::from) {
                let b = basis.at(l);
                assert!(b.iter().all(|v| (0.0..=1.0).contains(v)), "{l}: {b:?}");
                assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            }
        }
        // Each band's colour comes closer to its unit vector in Rec.2020 than the
        // sRGB fit's bands do there.
        let observer = Colorimetry::new(Cmf::Cie1931);
        let miss = |fit_for: ColourSpace| {
            unit_vector_miss(&GamutBands::fit(&fit_for), &ColourSpace::Rec2020, &observer)
        };
        assert!(miss(ColourSpace::Rec2020) < miss(ColourSpace::Srgb));
    }
}
