//! How the index of refraction varies with wavelength, expressed as the
//! normalised offset the shader scales by (n_ref − 1)/V:
//!
//! ```text
//! ior(λ) = n_ref + ((n_ref − 1) / V) · offset(λ)
//! ```
//!
//! Every model gives offset(λ_ref) = 0 and offset(λ_F) − offset(λ_C) = 1, which
//! is what makes the Abbe number V = (n_ref − 1)/(n_F − n_C) come out right.

use crate::choice::choice;
use crate::sampling::{FRAUNHOFER_C, FRAUNHOFER_D, FRAUNHOFER_F};
use serde::Serialize;

choice! {
    /// Analytic dispersion models for the offsets.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum DispersionModel {
        /// Cauchy's n(λ) = A + B/λ²: offset = (1/λ² − 1/λ_ref²)/(1/λ_F² − 1/λ_C²).
        Cauchy = "cauchy",
        /// n(λ) = A + Bλ: offset = (λ − λ_ref)/(λ_F − λ_C).
        Linear = "linear",
    }
}

impl DispersionModel {
    /// The normalised offset at `lambda_nm` relative to `lines`.
    pub(crate) fn offset(self, lambda_nm: f64, lines: &ReferenceLines) -> f64 {
        match self {
            DispersionModel::Linear => (lambda_nm - lines.reference) / (lines.f - lines.c),
            DispersionModel::Cauchy => {
                let term =
                    1.0 / (lambda_nm * lambda_nm) - 1.0 / (lines.reference * lines.reference);
                let scale = 1.0 / (lines.f * lines.f) - 1.0 / (lines.c * lines.c);
                term / scale
            }
        }
    }
}

/// The wavelengths the Abbe number and the base IOR refer to, in nm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReferenceLines {
    /// Where the base IOR is measured (offset 0).
    pub reference: f64,
    /// Short end of the Abbe number's F–C interval.
    pub f: f64,
    /// Long end of the Abbe number's F–C interval.
    pub c: f64,
}

/// The reference tool's lines: sodium D 589.3 nm, hydrogen F 486.1 and C 656.3 nm
/// (Abbe number V_D).
pub(crate) const LINES_SODIUM_D: ReferenceLines = ReferenceLines {
    reference: FRAUNHOFER_D,
    f: FRAUNHOFER_F,
    c: FRAUNHOFER_C,
};

/// glTF `KHR_materials_dispersion`'s lines: helium d 587.56 nm, F 486.13 and
/// C 656.27 nm (Abbe number V_d; glTF's `dispersion` = 20/V_d).
pub(crate) const LINES_HELIUM_D: ReferenceLines = ReferenceLines {
    reference: 587.56,
    f: 486.13,
    c: 656.27,
};

/// The mean distance between consecutive offsets, mean |o_{n+1} − o_n|.
/// `None` for fewer than two offsets.
pub(crate) fn average_offset_distance(offsets: &[f64]) -> Option<f64> {
    if offsets.len() < 2 {
        return None;
    }
    let total: f64 = offsets.windows(2).map(|p| (p[1] - p[0]).abs()).sum();
    Some(total / (offsets.len() - 1) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Choice;

    #[test]
    fn offsets_are_normalised_to_the_lines() {
        for lines in [LINES_SODIUM_D, LINES_HELIUM_D] {
            for &model in DispersionModel::ALL {
                assert_eq!(model.offset(lines.reference, &lines), 0.0);
                let span = model.offset(lines.f, &lines) - model.offset(lines.c, &lines);
                assert!((span - 1.0).abs() < 1e-12, "{model:?}: {span}");
            }
        }
    }

    #[test]
    fn average_distance_of_a_ramp() {
        assert_eq!(
            average_offset_distance(&[1.0, 0.5, 0.0, -1.0]),
            Some(2.0 / 3.0)
        );
        // Two offsets already have one distance between them.
        assert_eq!(average_offset_distance(&[0.25, -0.5]), Some(0.75));
        assert_eq!(average_offset_distance(&[1.0]), None);
        assert_eq!(average_offset_distance(&[]), None);
    }
}
