//! Colour matching functions (CMFs): the observer's response x̄, ȳ, z̄ to each wavelength.

use crate::choice::choice;
use crate::colour::data::cie1931_1nm::CIE1931_2DEG_1NM;
use crate::colour::data::cie1931_5nm::CIE1931_2DEG_5NM;
use crate::colour::data::cie1964_1nm::CIE1964_10DEG_1NM;
use crate::colour::data::cie2015_2deg_1nm::CIE2015_2DEG_1NM;
use crate::colour::data::cie2015_10deg_1nm::CIE2015_10DEG_1NM;
use crate::colour::interpolate::interpolate_row;
use crate::colour::value::Xyz;

choice! {
    /// Which colour matching functions weight the samples.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum Cmf {
        /// The multi-lobe piecewise-Gaussian fit of the CIE 1931 2° observer by
        /// Wyman, Sloan & Shirley, "Simple Analytic Approximations to the CIE XYZ
        /// Color Matching Functions", JCGT 2(2), 2013. Smooth and defined everywhere.
        Wyman = "wyman",
        /// The CIE 1931 2° table at 5 nm over 380–780 nm, linearly interpolated,
        /// zero outside.
        Cie1931Table5nm = "cie1931-5nm",
        /// The CIE 1931 2° standard observer at 1 nm over 360–830 nm (CIE 015:2018).
        Cie1931 = "cie1931",
        /// The CIE 1964 10° supplementary standard observer at 1 nm over 360–830 nm
        /// (CIE 015:2018), for stimuli wider than about 4° of visual field.
        Cie1964 = "cie1964",
        /// The CIE 2015 2° observer at 1 nm over 390–830 nm: the XYZ colour matching
        /// functions CIE 170-2:2015 derives from the CIE 2006 cone fundamentals.
        Cie2015TwoDegree = "cie2015-2",
        /// The CIE 2015 10° observer at 1 nm over 390–830 nm (CIE 170-2:2015).
        Cie2015TenDegree = "cie2015-10",
    }
}

impl Cmf {
    /// The wavelength range a tabulated observer covers; `None` for analytic fits.
    pub(crate) fn table_range(self) -> Option<(f64, f64)> {
        self.table().map(|t| (t[0][0], t[t.len() - 1][0]))
    }

    /// x̄, ȳ, z̄ at `lambda_nm`: the XYZ of unit spectral radiance there.
    pub fn sample(self, lambda_nm: f64) -> Xyz {
        Xyz(match self.table() {
            None => wyman_1931(lambda_nm),
            Some(table) => interpolate(table, lambda_nm),
        })
    }

    /// The tabulated rows (λ, x̄, ȳ, z̄); `None` for analytic fits.
    fn table(self) -> Option<&'static [[f64; 4]]> {
        match self {
            Cmf::Wyman => None,
            Cmf::Cie1931Table5nm => Some(&CIE1931_2DEG_5NM),
            Cmf::Cie1931 => Some(&CIE1931_2DEG_1NM),
            Cmf::Cie1964 => Some(&CIE1964_10DEG_1NM),
            Cmf::Cie2015TwoDegree => Some(&CIE2015_2DEG_1NM),
            Cmf::Cie2015TenDegree => Some(&CIE2015_10DEG_1NM),
        }
    }
}

/// One lobe of the Wyman–Sloan–Shirley fit: a Gaussian with a different width
/// on each side of its peak.
fn lobe(lambda: f64, mu: f64, sigma_below: f64, sigma_above: f64) -> f64 {
    let sigma = if lambda < mu {
        sigma_below
    } else {
        sigma_above
    };
    let t = (lambda - mu) / sigma;
    (-0.5 * t * t).exp()
}

/// The multi-lobe fit of the CIE 1931 2° observer (JCGT 2(2), 2013, eq. 2–4),
/// with the coefficients rounded as in the paper's listing.
fn wyman_1931(lambda: f64) -> [f64; 3] {
    let x = 1.056 * lobe(lambda, 599.8, 37.9, 31.0) + 0.362 * lobe(lambda, 442.0, 16.0, 26.7)
        - 0.065 * lobe(lambda, 501.1, 20.4, 26.2);
    let y = 0.821 * lobe(lambda, 568.8, 46.9, 40.5) + 0.286 * lobe(lambda, 530.9, 16.3, 31.1);
    let z = 1.217 * lobe(lambda, 437.0, 11.8, 36.0) + 0.681 * lobe(lambda, 459.0, 26.0, 13.8);
    [x, y, z]
}

/// Linear interpolation in a table of ascending (λ, x̄, ȳ, z̄) rows; zero outside it.
fn interpolate(table: &[[f64; 4]], lambda: f64) -> [f64; 3] {
    match interpolate_row(table, lambda) {
        Some(row) => [row[1], row[2], row[3]],
        None => [0.0; 3],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Choice;

    #[test]
    fn table_is_exact_at_its_nodes_and_zero_outside() {
        assert_eq!(
            Cmf::Cie1931Table5nm.sample(555.0).0,
            [0.5120501, 1.0, 0.005749999]
        );
        assert_eq!(
            Cmf::Cie1931Table5nm.sample(380.0).0,
            [0.001368, 0.000039, 0.006450001]
        );
        assert_eq!(
            Cmf::Cie1931Table5nm.sample(780.0).0,
            [4.150994e-5, 1.499e-5, 0.0]
        );
        assert_eq!(Cmf::Cie1931Table5nm.sample(379.9).0, [0.0; 3]);
        assert_eq!(Cmf::Cie1931Table5nm.sample(780.1).0, [0.0; 3]);
        let mid = Cmf::Cie1931Table5nm.sample(557.5).0;
        assert!((mid[0] - 0.5 * (0.5120501 + 0.5945)).abs() < 1e-15);
    }

    #[test]
    fn wyman_fit_follows_the_table() {
        // The fit's published error is a few per cent of the peak; check it tracks the table.
        for lambda in (400..=700).step_by(5) {
            let error =
                Cmf::Wyman.sample(lambda as f64) - Cmf::Cie1931Table5nm.sample(lambda as f64);
            assert!(
                error.0.iter().all(|e| e.abs() < 0.06),
                "{lambda} nm: {error:?}"
            );
        }
        let peak = Cmf::Wyman.sample(555.0).0[1];
        assert!((peak - 1.0).abs() < 0.01, "ȳ(555) = {peak}");
    }

    #[test]
    fn names_and_ranges() {
        let names: Vec<_> = Cmf::ALL.iter().map(|c| c.name()).collect();
        assert_eq!(
            names,
            [
                "wyman",
                "cie1931-5nm",
                "cie1931",
                "cie1964",
                "cie2015-2",
                "cie2015-10"
            ]
        );
        for &cmf in Cmf::ALL {
            let json = serde_json::to_string(&cmf).unwrap();
            assert_eq!(json, format!("\"{}\"", cmf.name()));
        }
        assert_eq!(Cmf::Wyman.table_range(), None);
        assert_eq!(Cmf::Cie1931Table5nm.table_range(), Some((380.0, 780.0)));
        assert_eq!(Cmf::Cie1931.table_range(), Some((360.0, 830.0)));
        assert_eq!(Cmf::Cie1964.table_range(), Some((360.0, 830.0)));
        assert_eq!(Cmf::Cie2015TwoDegree.table_range(), Some((390.0, 830.0)));
        assert_eq!(Cmf::Cie2015TenDegree.table_range(), Some((390.0, 830.0)));
    }

    #[test]
    fn tables_are_evenly_spaced_ascending_1nm() {
        for cmf in &Cmf::ALL[2..] {
            let table = cmf.table().unwrap();
            for pair in table.windows(2) {
                assert_eq!(pair[1][0] - pair[0][0], 1.0, "{cmf:?} at {}", pair[0][0]);
            }
        }
    }

    #[test]
    fn cie1931_1nm_matches_the_5nm_table_at_its_nodes() {
        for row in CIE1931_2DEG_5NM {
            assert_eq!(Cmf::Cie1931.sample(row[0]).0, [row[1], row[2], row[3]]);
        }
    }

    #[test]
    fn published_values_at_the_nodes() {
        // CIE 015:2018 tables: ȳ peaks at 1 at 555 nm (2°) and 557 nm (10°).
        assert_eq!(Cmf::Cie1931.sample(555.0).0, [0.5120501, 1.0, 0.005749999]);
        assert_eq!(Cmf::Cie1931.sample(599.0).0[0], 1.0629096);
        assert_eq!(
            Cmf::Cie1931.sample(360.0).0,
            [0.0001299, 3.917e-06, 0.0006061]
        );
        assert_eq!(Cmf::Cie1964.sample(555.0).0, [0.616053, 0.99911, 0.001091]);
        assert_eq!(Cmf::Cie1964.sample(557.0).0[1], 1.0);
        assert_eq!(Cmf::Cie1964.sample(595.0).0[0], 1.1343);
        assert_eq!(Cmf::Cie1964.sample(600.0).0[0], 1.12399);
        // CIE 170-2:2015 (CVRL): ȳ peaks just under 1 at 556 nm.
        assert_eq!(Cmf::Cie2015TwoDegree.sample(556.0).0[1], 0.999993);
        assert_eq!(Cmf::Cie2015TwoDegree.sample(599.0).0[0], 1.151326);
        assert_eq!(Cmf::Cie2015TenDegree.sample(556.0).0[1], 0.999944);
        assert_eq!(Cmf::Cie2015TenDegree.sample(595.0).0[0], 1.160477);
        assert_eq!(Cmf::Cie2015TwoDegree.sample(389.9).0, [0.0; 3]);
        assert_eq!(Cmf::Cie1964.sample(830.1).0, [0.0; 3]);
        assert_eq!(Cmf::Cie1931.sample(f64::NAN).0, [0.0; 3]);
    }

    #[test]
    fn peaks_where_published() {
        // Every wavelength where the channel takes its largest tabulated value.
        let peaks = |cmf: Cmf, k: usize| {
            let table = cmf.table().unwrap();
            let top = table.iter().map(|r| r[k + 1]).fold(f64::MIN, f64::max);
            let at: Vec<f64> = table
                .iter()
                .filter(|r| r[k + 1] == top)
                .map(|r| r[0])
                .collect();
            (top, at)
        };
        assert_eq!(peaks(Cmf::Cie1931, 1), (1.0, vec![555.0]));
        assert_eq!(peaks(Cmf::Cie1964, 1), (1.0, vec![557.0]));
        assert_eq!(peaks(Cmf::Cie2015TwoDegree, 1), (0.999993, vec![556.0]));
        assert_eq!(peaks(Cmf::Cie1931, 0), (1.0629096, vec![599.0]));
        // The 10° x̄ is flat at its top to the table's five digits.
        assert_eq!(peaks(Cmf::Cie1964, 0), (1.1343, vec![595.0, 596.0]));
        assert_eq!(peaks(Cmf::Cie1931, 2), (1.7829682, vec![446.0]));
    }

    #[test]
    fn cie2015_equal_energy_white_is_achromatic() {
        // CIE 170-2 scales x̄ and z̄ so that the equal-energy spectrum has x = y = 1/3.
        for cmf in [Cmf::Cie2015TwoDegree, Cmf::Cie2015TenDegree] {
            let Xyz(sum) = cmf
                .table()
                .unwrap()
                .iter()
                .map(|row| Xyz([row[1], row[2], row[3]]))
                .sum();
            for k in [0, 2] {
                assert!((sum[k] / sum[1] - 1.0).abs() < 1e-6, "{cmf:?}: {sum:?}");
            }
        }
    }

    #[test]
    fn interpolates_linearly_between_1nm_rows() {
        let (a, b) = (Cmf::Cie1964.sample(500.0), Cmf::Cie1964.sample(501.0));
        let error = Cmf::Cie1964.sample(500.25) - (a * 0.75 + b * 0.25);
        assert!(error.0.iter().all(|e| e.abs() < 1e-15), "{error:?}");
    }
}
