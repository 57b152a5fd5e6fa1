//! The specification's method: K_n = M_XYZ→RGB · Diag(W_n) · M_RGB→XYZ.
//!
//! Each XYZ component of the input is spread over the samples in the shape of
//! that component's own matching function: W_n = CMF(λ_n)·w_n, normalised so
//! that Σ W_n = (1, 1, 1) and therefore Σ K_n = M_XYZ→RGB · M_RGB→XYZ ≈ I.
//!
//! The RGB is the configuration's working space ([`crate::colour::working_space`]):
//! M_RGB→XYZ is its normalised primary matrix, and for a white other than D65
//! the XYZ are D65-relative (M_XYZ→RGB = NPM⁻¹ · Bradford(D65 → white)), so
//! that the operator is the sRGB one seen through the space's conversion from
//! sRGB. For sRGB the matrices are the reference tool's rounded ones.

use crate::colour::matrix::Mat3;
use crate::config::Config;
use crate::error::Error;
use crate::optics::dispersion::average_offset_distance;
use crate::sampling;
use crate::table::{Sample, Table};

/// The least share of a matching function's integral over 380–780 nm the
/// samples must see for its weights to be normalised: below it Σ K_n = I would
/// come from dividing by next to nothing, amplifying the rounding of the tail.
pub const MIN_RESPONSE: f64 = 1e-6;

/// ∫ x̄, ȳ, z̄ over the visible grid (1 nm steps), nm.
fn visible_integral(cmf: crate::colour::observer::Cmf) -> [f64; 3] {
    use crate::colour::grid::VisibleGrid;
    let mut total = [0.0; 3];
    for i in 0..VisibleGrid::LEN {
        let v = cmf.sample(VisibleGrid::wavelength(i));
        for k in 0..3 {
            total[k] += v[k];
        }
    }
    total
}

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
        let visible = visible_integral(config.cmf);
        if let Some(k) = (0..3)
            .find(|&k| !weight_sum[k].is_finite() || weight_sum[k] <= MIN_RESPONSE * visible[k])
        {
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

    let (to_rgb, to_xyz) = (config.colour_space.from_xyz(), config.colour_space.to_xyz());
    let mut sum = Mat3::ZERO;
    let mut samples = Vec::with_capacity(quadrature.len());
    for (index, (q, w)) in quadrature.iter().zip(&weights).enumerate() {
        let matrix = to_rgb.sandwich_diagonal(*w, &to_xyz);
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
