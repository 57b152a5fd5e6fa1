//! The result: per-sample wavelengths, weights, offsets and matrices.

use crate::colour::matrix::Mat3;
use crate::config::Config;
use serde::Serialize;

/// One wavelength sample of a table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sample {
    /// Position in the table, from 0.
    pub index: usize,
    /// Sample wavelength in nm.
    pub wavelength_nm: f64,
    /// Quadrature weight in nm (1 for Fraunhofer lines).
    pub weight: f64,
    /// The XYZ weight W_n = CMF(λ_n)·weight, after normalisation unless disabled.
    pub xyz_weight: [f64; 3],
    /// Normalised IOR offset: ior_n = n_ref + ((n_ref − 1)/V)·offset.
    pub offset: f64,
    /// K_n, row-major: `matrix[r][c]` is how much input channel c adds to output channel r.
    pub matrix: Mat3,
}

/// A complete set of constants for one configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table {
    /// The configuration that produced it.
    pub config: Config,
    /// The samples in order of increasing wavelength.
    pub samples: Vec<Sample>,
    /// Σ K_n (the identity to ~1e-7 when weights are normalised).
    pub sum: Mat3,
    /// Σ W_n ((1, 1, 1) when weights are normalised).
    pub xyz_weight_sum: [f64; 3],
    /// Mean |o_{n+1} − o_n| over consecutive samples.
    pub average_offset_distance: f64,
}

impl Table {
    /// The offsets in sample order.
    pub fn offsets(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.offset).collect()
    }

    /// Apply the table to N seen colours: Σ K_n · seen_n (no clamping).
    pub fn combine(&self, seen: &[[f64; 3]]) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (sample, colour) in self.samples.iter().zip(seen) {
            let part = sample.matrix.apply(*colour);
            for k in 0..3 {
                out[k] += part[k];
            }
        }
        out
    }
}
