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
use crate::colour::value::Weights;
use crate::config::Config;
use crate::error::Error;
use crate::methods::{Diagonal, Method};
use crate::sampling;
use crate::table::{Sample, Table};

/// The least share of a matching function's integral over 380–780 nm the
/// samples must see for its weights to be normalised: below it Σ K_n = I would
/// come from dividing by next to nothing, amplifying the rounding of the tail.
pub(crate) const MIN_RESPONSE: f64 = 1e-6;

/// ∫ x̄, ȳ, z̄ over the visible grid (1 nm steps), nm.
fn visible_integral(cmf: crate::colour::observer::Cmf) -> Weights {
    use crate::colour::grid::VisibleGrid;
    (0..VisibleGrid::LEN)
        .map(|i| Weights(cmf.sample(VisibleGrid::wavelength(i)).0))
        .sum()
}

/// The first component whose samples see at most [`MIN_RESPONSE`] of its
/// matching function's visible integral (or a non-finite sum), if any.
fn unresponsive(weight_sum: Weights, visible: Weights) -> Option<usize> {
    let (weight_sum, visible) = (weight_sum.0, visible.0);
    (0..3).find(|&k| !weight_sum[k].is_finite() || weight_sum[k] <= MIN_RESPONSE * visible[k])
}

/// Build the table of `config` (validated first) with the diagonal method
/// (its default settings when `config` names another method).
pub(crate) fn generate(config: &Config) -> Result<Table, Error> {
    config.validate()?;
    let settings = match config.method {
        Method::Diagonal(d) => d,
        Method::Spectral(_) => Diagonal::default(),
    };
    let quadrature = sampling::place(settings.mode, config.samples, settings.range)?;

    let mut weights: Vec<Weights> = quadrature
        .iter()
        .map(|q| Weights(config.cmf().sample(q.wavelength_nm).0) * q.weight)
        .collect();
    let mut weight_sum: Weights = weights.iter().copied().sum();
    if settings.correct {
        if let Some(k) = unresponsive(weight_sum, visible_integral(config.cmf())) {
            return Err(Error::NoResponse {
                component: ["x̄", "ȳ", "z̄"][k],
                min: quadrature[0].wavelength_nm,
                max: quadrature[quadrature.len() - 1].wavelength_nm,
            });
        }
        // Multiplying by the reciprocal (not dividing) matches the reference tool's rounding.
        let correction = Weights(weight_sum.0.map(|s| 1.0 / s));
        for w in &mut weights {
            *w = *w * correction;
        }
        weight_sum = weights.iter().copied().sum();
    }

    // The reference tool's rounded pair for sRGB (see `SpaceMatrices`).
    let matrices = config.colour_space.matrices();
    let (to_rgb, to_xyz) = (matrices.xyz_to_rgb, matrices.rgb_to_xyz);
    let mut sum = Mat3::ZERO;
    let mut samples = Vec::with_capacity(quadrature.len());
    for (index, (q, w)) in quadrature.iter().zip(&weights).enumerate() {
        let matrix = to_rgb.sandwich_diagonal(w.0, &to_xyz);
        sum += matrix;
        samples.push(Sample {
            index,
            wavelength_nm: q.wavelength_nm,
            weight: q.weight,
            xyz_weight: w.0,
            offset: config.offset_at(q.wavelength_nm),
            matrix,
        });
    }
    Ok(Table::assemble(config, samples, sum, weight_sum.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colour::observer::Cmf;
    use crate::colour::space::{SRGB_TO_XYZ, XYZ_TO_SRGB};
    use crate::emit::{EmitOptions, Format, emit};
    use crate::optics::dispersion::DispersionModel;
    use crate::sampling::{Mode, WavelengthRange};

    /// `samples` evenly spaced samples over `min_nm..max_nm`.
    fn linear(samples: usize, min_nm: f64, max_nm: f64, correct: bool) -> Config {
        Config {
            samples,
            method: Method::Diagonal(Diagonal {
                mode: Mode::Linear,
                range: WavelengthRange { min_nm, max_nm },
                correct,
            }),
            ..Config::default()
        }
    }

    /// The reference tool's output (Google Filament's `tools/specgen`), as
    /// `tests/data/reference/index.json` lists it.
    #[test]
    fn reproduces_the_reference_tool_byte_for_byte() {
        let n5_linear = Config {
            dispersion: DispersionModel::Linear,
            ..linear(5, 400.0, 700.0, true)
        };
        let n8_lut = Config {
            cmf: Some(Cmf::Cie1931Table5nm),
            ..Config::diagonal(8, Mode::Gaussian)
        };
        let cases = [
            (
                Config::default(),
                Format::Text,
                include_str!(
                    "../../tests/data/reference/n4-fraunhofer-420-680-cauchy-analytic-correct.text"
                ),
            ),
            (
                Config::default(),
                Format::Glsl,
                include_str!(
                    "../../tests/data/reference/n4-fraunhofer-420-680-cauchy-analytic-correct.glsl"
                ),
            ),
            (
                Config::default(),
                Format::Cpp,
                include_str!(
                    "../../tests/data/reference/n4-fraunhofer-420-680-cauchy-analytic-correct.cpp"
                ),
            ),
            (
                n8_lut,
                Format::Glsl,
                include_str!(
                    "../../tests/data/reference/n8-gaussian-420-680-cauchy-lut-correct.glsl"
                ),
            ),
            (
                n5_linear,
                Format::Text,
                include_str!(
                    "../../tests/data/reference/n5-linear-400-700-linear-analytic-correct.text"
                ),
            ),
        ];
        for (config, format, want) in cases {
            let table = generate(&config).unwrap();
            assert_eq!(
                emit(&table, format, EmitOptions::default()),
                want,
                "{config:?}"
            );
        }
    }

    #[test]
    fn the_matrices_sum_to_the_product_of_the_srgb_matrices() {
        // Σ W_n = (1, 1, 1), so Σ K_n = M_XYZ→sRGB · M_sRGB→XYZ, which differs
        // from the identity by the rounding of the published matrices.
        let product = XYZ_TO_SRGB * SRGB_TO_XYZ;
        let residual = product.max_abs_diff(&Mat3::IDENTITY);
        assert!(residual > 1.8e-7 && residual < 1.9e-7, "{residual}");
        for (samples, mode) in [
            (3, Mode::Fraunhofer),
            (8, Mode::Gaussian),
            (17, Mode::Linear),
        ] {
            let table = generate(&Config::diagonal(samples, mode)).unwrap();
            let sum = table.xyz_weight_sum;
            assert!(sum.iter().all(|w| (w - 1.0).abs() < 1e-15), "{sum:?}");
            let sum: Mat3 = table.samples.iter().map(|s| s.matrix).sum();
            assert_eq!(sum, table.sum);
            assert!(sum.max_abs_diff(&product) < 1e-15, "N = {samples}");
            // Each matrix is the sandwich of its own weights.
            for s in &table.samples {
                let m = XYZ_TO_SRGB.sandwich_diagonal(s.xyz_weight, &SRGB_TO_XYZ);
                assert_eq!(s.matrix, m);
            }
        }
    }

    #[test]
    fn uncorrected_weights_are_the_observer_times_the_quadrature() {
        let config = linear(5, 400.0, 700.0, false);
        let table = generate(&config).unwrap();
        for s in &table.samples {
            assert_eq!(s.weight, 75.0);
            let cmf = config.cmf().sample(s.wavelength_nm);
            assert_eq!(s.xyz_weight, (cmf * 75.0).0);
        }
        let Weights(sum) = table.samples.iter().map(|s| Weights(s.xyz_weight)).sum();
        assert_eq!(table.xyz_weight_sum, sum);
        // The Wyman fit integrates to about 106.9 (ȳ) over 400-700 nm at 75 nm steps.
        assert!(sum.iter().all(|&s| s > 50.0 && s < 150.0), "{sum:?}");
    }

    #[test]
    fn the_visible_integrals_are_equal_energy_white() {
        // CIE 1931 scales x̄, ȳ and z̄ so that the equal-energy illuminant E has
        // X = Y = Z, and Σ ȳ over the 1 nm table's 360–830 nm is 106.857 (CIE
        // 015:2018); 380–780 nm leaves out under 0.01 of it.
        let Weights([x, y, z]) = visible_integral(Cmf::Cie1931);
        assert!((y - 106.857).abs() < 0.01, "∫ȳ = {y}");
        assert!(
            (x / y - 1.0).abs() < 1e-3 && (z / y - 1.0).abs() < 1e-3,
            "{x} {y} {z}"
        );
    }

    #[test]
    fn the_response_threshold_is_a_millionth_of_the_visible_integral() {
        let visible = Weights([100.0, 200.0, 300.0]);
        let at = |sum: [f64; 3]| unresponsive(Weights(sum), visible);
        assert_eq!(at([1.01e-4, 2.02e-4, 3.03e-4]), None);
        assert_eq!(at([0.99e-4, 2.02e-4, 3.03e-4]), Some(0));
        assert_eq!(at([1.01e-4, 2.02e-4, 2.97e-4]), Some(2));
        assert_eq!(at([1.01e-4, 1.98e-4, 3.03e-4]), Some(1));
        assert_eq!(at([f64::NAN, 1.0, 1.0]), Some(0));
        assert_eq!(at([1.0, f64::INFINITY, 1.0]), Some(1));
    }

    #[test]
    fn a_range_without_response_is_refused_when_normalising() {
        let config = Config {
            cmf: Some(Cmf::Cie1931Table5nm),
            ..linear(4, 700.0, 780.0, true)
        };
        assert!(matches!(
            generate(&config),
            Err(Error::NoResponse {
                component: "z̄",
                min: 700.0,
                max: 780.0
            })
        ));
        let raw = generate(&Config {
            cmf: Some(Cmf::Cie1931Table5nm),
            ..linear(4, 700.0, 780.0, false)
        })
        .unwrap();
        assert_eq!(raw.xyz_weight_sum[2], 0.0);
    }
}
