//! Where the bins of the spectral method go: the fitted placements for small N,
//! quantiles of a placement density beyond.

use super::response::Response;
use crate::methods::spectral_fit::{EXPONENTS, FITTED};

/// Largest N with a fitted placement in [`FITTED`]; larger N use the density rule.
pub const FITTED_MAX_SAMPLES: usize = 8;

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
    pub(crate) fn default_for(response: &Response, n: usize) -> Placement {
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
pub(crate) fn exponents_for(n: usize) -> (f64, f64) {
    let distance = |size: usize| (n as f64 / size as f64).ln().abs();
    EXPONENTS
        .iter()
        .min_by(|a, b| distance(a.0).total_cmp(&distance(b.0)))
        .map_or((0.5, 0.25), |&(_, alpha, beta)| (alpha, beta))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    #[test]
    fn a_size_takes_the_exponents_of_the_nearest_fitted_size_by_ratio() {
        // EXPONENTS: 12 (½, ¼), 16 (½, 0), 24 (¼, ¼), 32 (½, ¼), 64 (¼, ¼). The
        // boundaries are the geometric means: √(12·16) = 13.9, √(16·24) = 19.6,
        // √(24·32) = 27.7, √(32·64) = 45.3.
        let cases = [
            (9, (0.5, 0.25)),
            (13, (0.5, 0.25)),
            (14, (0.5, 0.0)), // as far from 12 as from 16 in nm, nearer 16 by ratio
            (16, (0.5, 0.0)),
            (19, (0.5, 0.0)),
            (20, (0.25, 0.25)),
            (27, (0.25, 0.25)),
            (28, (0.5, 0.25)),
            (45, (0.5, 0.25)),
            (46, (0.25, 0.25)),
            (1000, (0.25, 0.25)),
        ];
        for (n, want) in cases {
            assert_eq!(exponents_for(n), want, "N = {n}");
        }
    }

    #[test]
    fn small_sizes_take_the_fitted_placement_and_larger_ones_the_density() {
        let config = Config::spectral(8);
        let response = Response::new(&config).unwrap();
        let fitted = Placement::default_for(&response, 8);
        assert_eq!(fitted.edges.len(), 9);
        assert_eq!(fitted.edges[1], 433.30);
        assert_eq!(fitted.wavelengths.as_ref().unwrap()[0], 423.55);
        let density = Placement::default_for(&response, 16);
        assert_eq!(density.wavelengths, None);
        assert_eq!(density.edges, response.bin_edges(16, 0.5, 0.0));
        assert_eq!(density.edges.len(), 17);
    }
}
