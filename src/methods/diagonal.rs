//! The specification's method: K_n = M_XYZ→sRGB · Diag(W_n) · M_sRGB→XYZ.
//!
//! Each XYZ component of the input is spread over the samples in the shape of
//! that component's own matching function: W_n = CMF(λ_n)·w_n, normalised so
//! that Σ W_n = (1, 1, 1) and therefore Σ K_n = M_XYZ→sRGB · M_sRGB→XYZ ≈ I.

use crate::colour::matrix::Mat3;
use crate::colour::space::{SRGB_TO_XYZ, XYZ_TO_SRGB};
use crate::config::Config;
use crate::error::Error;
use crate::optics::dispersion::average_offset_distance;
use crate::sampling;
use crate::table::{Sample, Table};

/// Build the table of `config` (validated first) with the diagonal method.
pub fn generate(config: &Config) -> Result<Table, Error> {
    config.validate()?;
    let quadrature = sampling::place(config.mode, config.samples, config.min_nm, config.max_nm)?;

    let mut weights: Vec<[f64; 3]> = Vec::with_capacity(quadrature.len());
    let mut weight_sum = [0.0; 3];
    for q in &quadrature {
        let cmf = config.cmf.sample(q.wavelength_nm);
        let w = [cmf[0] * q.weight, cmf[1] * q.weight, cmf[2] * q.weight];
        for k in 0..3 {
            weight_sum[k] += w[k];
        }
        weights.push(w);
    }
    if config.correct {
        if let Some(k) = (0..3).find(|&k| weight_sum[k] <= 0.0 || !weight_sum[k].is_finite()) {
            return Err(Error::NoResponse {
                component: ["x̄", "ȳ", "z̄"][k],
                min: quadrature[0].wavelength_nm,
                max: quadrature[quadrature.len() - 1].wavelength_nm,
            });
        }
        // Multiplying by the reciprocal (not dividing) matches the reference tool's rounding.
        let correction = weight_sum.map(|s| 1.0 / s);
        for w in &mut weights {
            for k in 0..3 {
                w[k] *= correction[k];
            }
        }
        weight_sum = [0.0; 3];
        for w in &weights {
            for k in 0..3 {
                weight_sum[k] += w[k];
            }
        }
    }

    let mut sum = Mat3::ZERO;
    let mut samples = Vec::with_capacity(quadrature.len());
    for (index, (q, w)) in quadrature.iter().zip(&weights).enumerate() {
        let matrix = XYZ_TO_SRGB.sandwich_diagonal(*w, &SRGB_TO_XYZ);
        sum = sum + matrix;
        samples.push(Sample {
            index,
            wavelength_nm: q.wavelength_nm,
            weight: q.weight,
            xyz_weight: *w,
            offset: config.offset_at(q.wavelength_nm),
            matrix,
        });
    }
    let offsets: Vec<f64> = samples.iter().map(|s| s.offset).collect();
    let average_offset_distance =
        average_offset_distance(&offsets).expect("a validated table has at least three samples");
    Ok(Table {
        config: config.clone(),
        samples,
        sum,
        xyz_weight_sum: weight_sum,
        average_offset_distance,
    })
}
