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
