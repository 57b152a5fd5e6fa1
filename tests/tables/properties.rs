//! Properties over many random valid configurations.

use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::TestCaseError;
use specgen::{
    Basis, Choice, Cmf, ColourSpace, Config, Diagonal, DispersionModel, Mat3, Method, MethodKind,
    Mode, ReferenceLine, Spectral, WavelengthRange,
};

/// A value of a closed set, drawn from all of it.
fn any<T: Choice + std::fmt::Debug>() -> impl Strategy<Value = T> {
    select(T::ALL)
}

/// The settings of either method, every closed set drawn from its `ALL`.
fn any_method() -> impl Strategy<Value = Method> {
    (
        any::<MethodKind>(),
        any::<Mode>(),
        380.0f64..560.0,
        20.0f64..220.0,
        any::<Basis>(),
        1usize..=3,
    )
        .prop_map(|(kind, mode, min_nm, width, basis, frames)| match kind {
            MethodKind::Diagonal => Method::Diagonal(Diagonal {
                mode,
                range: WavelengthRange {
                    min_nm,
                    max_nm: (min_nm + width).min(780.0),
                },
                correct: true,
            }),
            MethodKind::Spectral => Method::Spectral(Spectral {
                basis: Some(basis),
                frames,
            }),
        })
}

fn any_config() -> impl Strategy<Value = Config> {
    (
        3usize..=64,
        any_method(),
        any::<DispersionModel>(),
        any::<Cmf>(),
        any::<ReferenceLine>(),
        select(ColourSpace::NAMED.as_slice()),
    )
        .prop_map(
            |(n, method, dispersion, cmf, reference_line, colour_space)| Config {
                samples: match method {
                    Method::Diagonal(d) if d.mode == Mode::Fraunhofer => 3 + n % 2,
                    _ => n,
                },
                method,
                dispersion,
                cmf: Some(cmf),
                reference_line,
                colour_space,
                ..Config::default()
            },
        )
}

/// The diagonal settings of a configuration, if it is diagonal.
fn diagonal(config: &Config) -> Option<Diagonal> {
    match config.method {
        Method::Diagonal(d) => Some(d),
        Method::Spectral(_) => None,
    }
}

/// `config` with its raw weights (the spectral method has no other).
fn uncorrected(config: &Config) -> Config {
    match diagonal(config) {
        Some(d) => Config {
            method: Method::Diagonal(Diagonal {
                correct: false,
                ..d
            }),
            ..config.clone()
        },
        None => config.clone(),
    }
}

/// The table of `config`, or `None` where it may be refused: a diagonal range
/// that misses a matching function entirely or leaves the observer's table
/// (the 2015 observers start at 390 nm), or a spectral method given an
/// observer whose table does not cover 380-780 nm.
fn generated(config: &Config) -> Result<Option<specgen::Table>, TestCaseError> {
    match specgen::generate(config) {
        Ok(table) => Ok(Some(table)),
        Err(specgen::Error::NoResponse { .. } | specgen::Error::RangeOutsideTable { .. })
            if diagonal(config).is_some() =>
        {
            Ok(None)
        }
        Err(specgen::Error::ObserverTooNarrow { .. }) if diagonal(config).is_none() => Ok(None),
        Err(e) => Err(TestCaseError::fail(format!("{e} for {config:?}"))),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn normalised_matrices_sum_to_the_identity(config in any_config()) {
        let Some(table) = generated(&config)? else { return Ok(()) };
        prop_assert_eq!(table.samples.len(), config.samples);
        let sum: Mat3 = table.samples.iter().map(|s| s.matrix).sum();
        prop_assert!(table.sum.max_abs_diff(&sum) < 1e-15);
        // The diagonal method's Σ W_n = (1, 1, 1), so its Σ K_n is the product
        // of the space's matrices, which misses the identity by their rounding
        // (1.9e-7 for the published sRGB ones).
        let space = config.colour_space.matrices();
        let product = space.xyz_to_rgb * space.rgb_to_xyz;
        if diagonal(&config).is_some() {
            prop_assert!(sum.max_abs_diff(&product) < 1e-14, "{:?}", sum);
            for k in 0..3 {
                prop_assert!((table.xyz_weight_sum[k] - 1.0).abs() < 1e-12);
            }
        }
        prop_assert!(sum.max_abs_diff(&Mat3::IDENTITY) < 2e-7, "{:?}", sum);
        // White in, white out (to the same rounding).
        let white = table.combine(&vec![specgen::Rgb([1.0; 3]); config.samples]);
        for (r, v) in white.0.iter().enumerate() {
            let want: f64 = sum.0[r].iter().sum();
            prop_assert!((v - want).abs() < 1e-14, "{} vs {}", v, want);
            prop_assert!((v - 1.0).abs() < 2e-7);
        }
    }

    #[test]
    fn samples_ascend_and_lie_in_the_range(config in any_config()) {
        let Some(table) = generated(&uncorrected(&config))? else { return Ok(()) };
        let l: Vec<f64> = table.samples.iter().map(|s| s.wavelength_nm).collect();
        prop_assert!(l.windows(2).all(|p| p[0] < p[1]), "{:?}", l);
        let range = match diagonal(&config) {
            Some(d) if d.mode == Mode::Fraunhofer => None,
            Some(d) => Some((d.range.min_nm, d.range.max_nm)),
            // The spectral method integrates the visible, 380-780 nm.
            None => Some((380.0, 780.0)),
        };
        if let Some((min, max)) = range {
            prop_assert!(l[0] >= min - 1e-9 && l[l.len() - 1] <= max + 1e-9, "{:?}", l);
        }
    }

    #[test]
    fn offsets_fall_as_wavelength_rises(config in any_config()) {
        // Both models are normal dispersion: shorter wavelengths bend more.
        let Some(table) = generated(&uncorrected(&config))? else { return Ok(()) };
        let o = table.offsets();
        prop_assert!(o.windows(2).all(|p| p[0] > p[1]), "{:?}", o);
        let mean: f64 = o.windows(2).map(|p| (p[1] - p[0]).abs()).sum::<f64>() / (o.len() - 1) as f64;
        prop_assert!((table.average_offset_distance - mean).abs() < 1e-15);
        // Monotone offsets: the mean step is the total span over the step count.
        prop_assert!((mean - (o[0] - o[o.len() - 1]) / (o.len() - 1) as f64).abs() < 1e-12);
    }

    #[test]
    fn uncorrected_weights_are_the_raw_quadrature(config in any_config()) {
        // The spectral method's weights are not a quadrature of the observer.
        if diagonal(&config).is_none() {
            return Ok(());
        }
        let Some(raw) = generated(&uncorrected(&config))? else { return Ok(()) };
        let Some(normalised) = generated(&config)? else { return Ok(()) };
        for (r, n) in raw.samples.iter().zip(&normalised.samples) {
            let cmf = config.cmf().sample(r.wavelength_nm).0;
            for k in 0..3 {
                prop_assert!((r.xyz_weight[k] - cmf[k] * r.weight).abs() < 1e-12);
                let scaled = r.xyz_weight[k] / raw.xyz_weight_sum[k];
                prop_assert!((scaled - n.xyz_weight[k]).abs() < 1e-12);
            }
        }
    }
}
