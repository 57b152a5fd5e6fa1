//! Properties over many random valid configurations.

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use specgen::{
    Cmf, Config, Diagonal, DispersionModel, Mat3, Method, Mode, ReferenceLine, WavelengthRange,
};

fn any_config() -> impl Strategy<Value = Config> {
    (
        3usize..=64,
        prop_oneof![
            Just(Mode::Fraunhofer),
            Just(Mode::Gaussian),
            Just(Mode::Linear)
        ],
        380.0f64..560.0,
        20.0f64..220.0,
        prop_oneof![Just(DispersionModel::Cauchy), Just(DispersionModel::Linear)],
        prop_oneof![
            Just(Cmf::Wyman),
            Just(Cmf::Cie1931Table5nm),
            Just(Cmf::Cie1931),
            Just(Cmf::Cie1964),
        ],
        prop_oneof![Just(ReferenceLine::SodiumD), Just(ReferenceLine::HeliumD)],
    )
        .prop_map(
            |(n, mode, min_nm, width, dispersion, cmf, reference_line)| Config {
                samples: if mode == Mode::Fraunhofer {
                    3 + n % 2
                } else {
                    n
                },
                method: Method::Diagonal(Diagonal {
                    mode,
                    range: WavelengthRange {
                        min_nm,
                        max_nm: (min_nm + width).min(780.0),
                    },
                    correct: true,
                }),
                dispersion,
                cmf,
                reference_line,
                ..Config::default()
            },
        )
}

/// The diagonal settings of a configuration of [`any_config`].
fn diagonal(config: &Config) -> Diagonal {
    match config.method {
        Method::Diagonal(d) => d,
        Method::Spectral(_) => panic!("any_config is diagonal"),
    }
}

/// `config` with its raw weights.
fn uncorrected(config: &Config) -> Config {
    Config {
        method: Method::Diagonal(Diagonal {
            correct: false,
            ..diagonal(config)
        }),
        ..config.clone()
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn normalised_matrices_sum_to_the_identity(config in any_config()) {
        let Ok(table) = specgen::generate(&config) else {
            // Only a range that misses a matching function entirely may be refused.
            let refused = matches!(specgen::generate(&config), Err(specgen::Error::NoResponse { .. }));
            prop_assert!(refused, "unexpected error for {:?}", config);
            return Ok(());
        };
        prop_assert_eq!(table.samples.len(), config.samples);
        let sum: Mat3 = table.samples.iter().map(|s| s.matrix).sum();
        // Σ W_n = (1, 1, 1), so Σ K_n is the product of the published sRGB
        // matrices, which misses the identity by their rounding (1.9e-7).
        let srgb = specgen::ColourSpace::Srgb.matrices();
        let product = srgb.xyz_to_rgb * srgb.rgb_to_xyz;
        prop_assert!(sum.max_abs_diff(&product) < 1e-14, "{:?}", sum);
        prop_assert!(sum.max_abs_diff(&Mat3::IDENTITY) < 2e-7, "{:?}", sum);
        prop_assert!(table.sum.max_abs_diff(&sum) < 1e-15);
        for k in 0..3 {
            prop_assert!((table.xyz_weight_sum[k] - 1.0).abs() < 1e-12);
        }
        // White in, white out (to the same rounding).
        let white = table.combine(&vec![specgen::Rgb([1.0; 3]); config.samples]);
        for (r, v) in white.0.iter().enumerate() {
            let want: f64 = product.0[r].iter().sum();
            prop_assert!((v - want).abs() < 1e-14, "{} vs {}", v, want);
            prop_assert!((v - 1.0).abs() < 2e-7);
        }
    }

    #[test]
    fn samples_ascend_and_lie_in_the_range(config in any_config()) {
        let table = specgen::generate(&uncorrected(&config)).unwrap();
        let l: Vec<f64> = table.samples.iter().map(|s| s.wavelength_nm).collect();
        prop_assert!(l.windows(2).all(|p| p[0] < p[1]));
        let d = diagonal(&config);
        if d.mode != Mode::Fraunhofer {
            prop_assert!(l[0] >= d.range.min_nm - 1e-9 && l[l.len() - 1] <= d.range.max_nm + 1e-9);
        }
    }

    #[test]
    fn offsets_fall_as_wavelength_rises(config in any_config()) {
        // Both models are normal dispersion: shorter wavelengths bend more.
        let table = specgen::generate(&uncorrected(&config)).unwrap();
        let o = table.offsets();
        prop_assert!(o.windows(2).all(|p| p[0] > p[1]), "{:?}", o);
        let mean: f64 = o.windows(2).map(|p| (p[1] - p[0]).abs()).sum::<f64>() / (o.len() - 1) as f64;
        prop_assert!((table.average_offset_distance - mean).abs() < 1e-15);
        // Monotone offsets: the mean step is the total span over the step count.
        prop_assert!((mean - (o[0] - o[o.len() - 1]) / (o.len() - 1) as f64).abs() < 1e-12);
    }

    #[test]
    fn uncorrected_weights_are_the_raw_quadrature(config in any_config()) {
        let raw = specgen::generate(&uncorrected(&config)).unwrap();
        let normalised = match specgen::generate(&config) {
            Ok(table) => table,
            // Only a range that misses a matching function may not be normalised.
            Err(specgen::Error::NoResponse { .. }) => return Ok(()),
            Err(e) => return Err(TestCaseError::fail(format!("{e} for {config:?}"))),
        };
        for (r, n) in raw.samples.iter().zip(&normalised.samples) {
            let cmf = config.cmf.sample(r.wavelength_nm).0;
            for k in 0..3 {
                prop_assert!((r.xyz_weight[k] - cmf[k] * r.weight).abs() < 1e-12);
                let scaled = r.xyz_weight[k] / raw.xyz_weight_sum[k];
                prop_assert!((scaled - n.xyz_weight[k]).abs() < 1e-12);
            }
        }
    }
}
