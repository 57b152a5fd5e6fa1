//! Where the wavelength samples go and what quadrature weight each carries,
//! and the low-discrepancy sequences that spread samples over frames and
//! pixels: radical inverses (van der Corput, Halton), Owen scrambling,
//! Roberts' R_d, interleaved gradient noise and the Bayer matrix.

pub(crate) mod bayer;
pub(crate) mod ign;
pub(crate) mod owen;
pub(crate) mod quadrature;
pub(crate) mod radical_inverse;
pub(crate) mod roberts;

use crate::choice::choice;
use crate::error::Error;
use quadrature::gauss_legendre;
use serde::Serialize;

choice! {
    /// How the sample wavelengths are placed.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum Mode {
        /// The Fraunhofer lines F, (e,) D, C with unit weights: 3 or 4 samples, range ignored.
        Fraunhofer = "fraunhofer",
        /// Gauss–Legendre nodes and weights mapped onto the range.
        Gaussian = "gaussian",
        /// Evenly spaced samples from the minimum to the maximum, both included.
        Linear = "linear",
    }
}

impl Mode {
    /// Whether the mode reads the wavelength range.
    pub(crate) fn uses_range(self) -> bool {
        !matches!(self, Mode::Fraunhofer)
    }
}

/// The wavelengths the gaussian and linear modes sample, nm.
/// [`WavelengthRange::default`] is the reference tool's, 420–680 nm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WavelengthRange {
    /// Shortest wavelength, nm.
    pub min_nm: f64,
    /// Longest wavelength, nm.
    pub max_nm: f64,
}

impl Default for WavelengthRange {
    fn default() -> Self {
        WavelengthRange {
            min_nm: 420.0,
            max_nm: 680.0,
        }
    }
}

/// One sample wavelength and its quadrature weight (nm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub(crate) struct Quadrature {
    /// Sample wavelength in nanometres.
    pub wavelength_nm: f64,
    /// Quadrature weight in nanometres (1 for the Fraunhofer lines).
    pub weight: f64,
}

/// Fraunhofer F (hydrogen, 486.1 nm), e (mercury, 546.1 nm), D (sodium, 589.3 nm)
/// and C (hydrogen, 656.3 nm), as the reference tool rounds them.
pub(crate) const FRAUNHOFER_F: f64 = 486.1;
/// Fraunhofer e line (mercury), nm.
pub(crate) const FRAUNHOFER_E: f64 = 546.1;
/// Fraunhofer D line (sodium doublet centre), nm.
pub(crate) const FRAUNHOFER_D: f64 = 589.3;
/// Fraunhofer C line (hydrogen), nm.
pub(crate) const FRAUNHOFER_C: f64 = 656.3;

/// The samples of `mode` for `n` samples over `range`.
pub(crate) fn place(
    mode: Mode,
    n: usize,
    range: WavelengthRange,
) -> Result<Vec<Quadrature>, Error> {
    match mode {
        Mode::Fraunhofer => fraunhofer(n),
        Mode::Gaussian => Ok(gaussian(n, range.min_nm, range.max_nm)),
        Mode::Linear => Ok(linear(n, range.min_nm, range.max_nm)),
    }
}

/// F, D, C for three samples; F, e, D, C for four; unit weights.
pub(crate) fn fraunhofer(n: usize) -> Result<Vec<Quadrature>, Error> {
    let lines: &[f64] = match n {
        3 => &[FRAUNHOFER_F, FRAUNHOFER_D, FRAUNHOFER_C],
        4 => &[FRAUNHOFER_F, FRAUNHOFER_E, FRAUNHOFER_D, FRAUNHOFER_C],
        _ => return Err(Error::FraunhoferCount { got: n }),
    };
    Ok(lines
        .iter()
        .map(|&wavelength_nm| Quadrature {
            wavelength_nm,
            weight: 1.0,
        })
        .collect())
}

/// Gauss–Legendre: λ = ½(max − min)·x + ½(max + min), w = ½(max − min)·g.
pub(crate) fn gaussian(n: usize, min_nm: f64, max_nm: f64) -> Vec<Quadrature> {
    let (x, g) = gauss_legendre(n);
    let half_width = 0.5 * (max_nm - min_nm);
    let centre = 0.5 * (max_nm + min_nm);
    x.iter()
        .zip(&g)
        .map(|(&x, &g)| Quadrature {
            wavelength_nm: half_width * x + centre,
            weight: half_width * g,
        })
        .collect()
}

/// λ_i = min + i·(max − min)/(n − 1), each weighted by the spacing.
pub(crate) fn linear(n: usize, min_nm: f64, max_nm: f64) -> Vec<Quadrature> {
    let spacing = (max_nm - min_nm) / (n as f64 - 1.0);
    (0..n)
        .map(|i| Quadrature {
            wavelength_nm: min_nm + i as f64 * spacing,
            weight: spacing,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Choice;

    #[test]
    fn linear_includes_both_ends() {
        let s = linear(5, 400.0, 700.0);
        let l: Vec<f64> = s.iter().map(|q| q.wavelength_nm).collect();
        assert_eq!(l, vec![400.0, 475.0, 550.0, 625.0, 700.0]);
        assert!(s.iter().all(|q| q.weight == 75.0));
    }

    #[test]
    fn gaussian_weights_sum_to_the_width() {
        let s = gaussian(8, 420.0, 680.0);
        let total: f64 = s.iter().map(|q| q.weight).sum();
        assert!((total - 260.0).abs() < 1e-10);
        assert!(
            s.iter()
                .all(|q| q.wavelength_nm > 420.0 && q.wavelength_nm < 680.0)
        );
    }

    #[test]
    fn fraunhofer_has_two_line_sets() {
        assert_eq!(fraunhofer(3).unwrap().len(), 3);
        assert_eq!(fraunhofer(4).unwrap()[1].wavelength_nm, 546.1);
        assert_eq!(fraunhofer(5), Err(Error::FraunhoferCount { got: 5 }));
    }

    #[test]
    fn fraunhofer_lines_are_the_published_wavelengths() {
        // The spectral lines in air as SCHOTT's optical glass catalogue lists
        // them: hydrogen F (Hβ) 486.1327 nm, mercury e 546.0740 nm, the sodium
        // D doublet's centre 589.2938 nm and hydrogen C (Hα) 656.2725 nm; the
        // reference tool rounds them to 0.1 nm.
        let published = [486.1327, 546.0740, 589.2938, 656.2725];
        let four = fraunhofer(4).unwrap();
        for (q, line) in four.iter().zip(published) {
            assert!((q.wavelength_nm - line).abs() < 0.05, "{q:?}");
            assert_eq!(q.weight, 1.0);
        }
        let three: Vec<f64> = fraunhofer(3)
            .unwrap()
            .iter()
            .map(|q| q.wavelength_nm)
            .collect();
        assert_eq!(three, [FRAUNHOFER_F, FRAUNHOFER_D, FRAUNHOFER_C]);
        assert_eq!(fraunhofer(2), Err(Error::FraunhoferCount { got: 2 }));
    }

    #[test]
    fn three_gaussian_samples_over_the_default_range() {
        // The 3-point rule's nodes 0, ±√(3/5) and weights 8/9, 5/9 (Abramowitz &
        // Stegun 25.4.29) mapped onto 420-680 nm: centre 550, half-width 130.
        let range = WavelengthRange::default();
        assert_eq!((range.min_nm, range.max_nm), (420.0, 680.0));
        let s = place(Mode::Gaussian, 3, range).unwrap();
        let r = 130.0 * (0.6f64).sqrt();
        let expected = [
            (550.0 - r, 650.0 / 9.0),
            (550.0, 1040.0 / 9.0),
            (550.0 + r, 650.0 / 9.0),
        ];
        for (q, (l, w)) in s.iter().zip(expected) {
            assert!(
                (q.wavelength_nm - l).abs() < 1e-9 && (q.weight - w).abs() < 1e-9,
                "{q:?}"
            );
        }
    }

    #[test]
    fn each_mode_places_its_own_samples() {
        let range = WavelengthRange {
            min_nm: 400.0,
            max_nm: 700.0,
        };
        assert_eq!(
            place(Mode::Linear, 5, range).unwrap(),
            linear(5, 400.0, 700.0)
        );
        assert_eq!(
            place(Mode::Gaussian, 5, range).unwrap(),
            gaussian(5, 400.0, 700.0)
        );
        assert_eq!(
            place(Mode::Fraunhofer, 4, range).unwrap(),
            fraunhofer(4).unwrap()
        );
        assert!(place(Mode::Fraunhofer, 6, range).is_err());
        let names: Vec<_> = Mode::ALL
            .iter()
            .map(|m| (m.name(), m.uses_range()))
            .collect();
        assert_eq!(
            names,
            [("fraunhofer", false), ("gaussian", true), ("linear", true)]
        );
    }
}
