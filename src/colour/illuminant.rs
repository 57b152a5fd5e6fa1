//! Standard illuminant spectra.

use crate::colour::data::d65::D65;
use crate::colour::interpolate::interpolate_row;

/// The wavelengths D65 is tabulated over, nm (colour-science's copy of the CIE
/// table stops at 780 nm rather than the CIE's 830 nm).
#[cfg(test)]
const D65_RANGE_NM: (f64, f64) = (300.0, 780.0);

/// CIE standard illuminant D65's relative spectral power at `lambda_nm` (100 at
/// 560 nm): the CIE's 5 nm table, linearly interpolated, zero outside
/// its 300–780 nm and for NaN.
///
/// Zero rather than a held end value so that an integral against an observer
/// that extends to 830 nm adds nothing that was not published.
pub(crate) fn d65(lambda_nm: f64) -> f64 {
    interpolate_row(&D65, lambda_nm).map_or(0.0, |row| row[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn published_values_at_the_nodes() {
        // CIE S 014-2 / CIE 015:2018, table of D65.
        assert_eq!(d65(560.0), 100.0);
        assert_eq!(d65(300.0), 0.0341);
        assert_eq!(d65(460.0), 117.812);
        assert_eq!(d65(555.0), 102.023);
        assert_eq!(d65(780.0), 63.3828);
    }

    #[test]
    fn range_and_interpolation() {
        assert_eq!((D65[0][0], D65[D65.len() - 1][0]), D65_RANGE_NM);
        assert!(D65.windows(2).all(|p| p[1][0] - p[0][0] == 5.0));
        assert_eq!(d65(299.9), 0.0);
        assert_eq!(d65(780.1), 0.0);
        assert_eq!(d65(f64::NAN), 0.0);
        assert!((d65(557.5) - 0.5 * (102.023 + 100.0)).abs() < 1e-12);
        assert!((d65(561.0) - (0.8 * 100.0 + 0.2 * d65(565.0))).abs() < 1e-12);
    }
}
