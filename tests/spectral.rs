//! The spectral method, materials and temporal sequences against their promises.

use specgen::judge::eval::{self, EvalOptions, Observer, SceneSet, Truth};
use specgen::optics::materials;
use specgen::{Config, Mat3, Method, Mode, ReferenceLine, Table};

fn spectral(n: usize) -> Config {
    Config {
        material: Some("N-BK7".into()),
        ..Config::spectral(n)
    }
}

/// Mean CIEDE2000 of the frame average of `frames` on the judging scene at `spread`.
fn judged(frames: &[Table], spread: f64) -> f64 {
    let scene = eval::scene(SceneSet::Judging, eval::DEFAULT_PATCH_PX);
    let medium = materials::lookup("N-BK7").unwrap();
    let offsets = eval::medium_offsets(medium, &ReferenceLine::SodiumD.lines());
    Truth::new(&scene, &Observer::default(), &offsets, spread)
        .score(&scene, frames)
        .mean
}

#[test]
fn matrices_sum_to_the_identity_in_every_frame() {
    for n in [3, 4, 5, 8, 13, 32, 100] {
        for frames in [1, 3, 8] {
            let config = Config {
                frames,
                ..spectral(n)
            };
            let tables = specgen::generate_frames(&config).unwrap();
            assert_eq!(tables.len(), frames);
            for table in &tables {
                assert_eq!(table.samples.len(), n);
                let sum = table.samples.iter().fold(Mat3::ZERO, |a, s| a + s.matrix);
                assert!(
                    sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12,
                    "N = {n}: {sum:?}"
                );
                // The bins tile 380-780 nm and the samples ascend inside them.
                let width: f64 = table.samples.iter().map(|s| s.weight).sum();
                assert!((width - 400.0).abs() < 1e-9);
                let l: Vec<f64> = table.samples.iter().map(|s| s.wavelength_nm).collect();
                assert!(l.windows(2).all(|p| p[0] < p[1]), "{l:?}");
                assert!(l[0] > 380.0 && l[n - 1] < 780.0);
                let o = table.offsets();
                assert!(o.windows(2).all(|p| p[0] > p[1]), "offsets fall: {o:?}");
            }
        }
    }
}

#[test]
fn pure_red_stays_in_the_long_wavelengths() {
    // Split at 575 nm: the bins' red below and above it (the bin that straddles
    // 575 nm split there too), from the method's own integrand.
    let config = spectral(4);
    let response = specgen::methods::spectral::Response::new(&config).unwrap();
    let red = |above: bool| -> f64 {
        response
            .lambda
            .iter()
            .zip(&response.cell)
            .filter(|(l, _)| (**l > 575.0) == above)
            .map(|(_, k)| k.0[0][0])
            .sum()
    };
    let share = red(true) / (red(true) + red(false));
    assert!(share >= 0.95, "{share:.4} of red above 575 nm");
    // Counted by whole samples, each bin at its sample's wavelength.
    for n in [3, 4, 8, 16, 32, 100] {
        let table = specgen::generate(&spectral(n)).unwrap();
        let red = |above: bool| -> f64 {
            table
                .samples
                .iter()
                .filter(|s| (s.wavelength_nm > 575.0) == above)
                .map(|s| s.matrix.0[0][0])
                .sum()
        };
        let share = red(true) / (red(true) + red(false));
        assert!(
            share >= 0.95,
            "N = {n}: {share:.3} of red in samples above 575 nm"
        );
    }
    // The diagonal method, by contrast, sends about 15 % of red to the samples
    // below 575 nm: K0 and K1's red-to-red entries in the reference tool's
    // default output are 0.00581637 and 0.14291703.
    let diagonal = specgen::generate(&Config::default()).unwrap();
    let blue_red: f64 = diagonal
        .samples
        .iter()
        .filter(|s| s.wavelength_nm < 575.0)
        .map(|s| s.matrix.0[0][0])
        .sum();
    assert!((blue_red - 0.14873340).abs() < 1e-8, "{blue_red}");
}

#[test]
fn error_falls_as_n_grows_and_beats_the_diagonal_method() {
    let mut previous = f64::INFINITY;
    for n in [3, 4, 8, 16, 32] {
        let mean = judged(&[specgen::generate(&spectral(n)).unwrap()], 8.0);
        assert!(mean < previous, "N = {n}: {mean} after {previous}");
        previous = mean;
    }
    for n in [4, 8] {
        let report = eval::report(&spectral(n), &EvalOptions::default()).unwrap();
        for row in &report.rows {
            assert!(
                row.config.mean < row.diagonal_best.mean,
                "N = {n} at {} px: {} vs diagonal {}",
                row.spread_px,
                row.config.mean,
                row.diagonal_best.mean
            );
        }
    }
}

#[test]
fn frame_average_converges() {
    let mut previous = f64::INFINITY;
    for frames in [1, 2, 4, 16] {
        let tables = specgen::generate_frames(&Config {
            frames,
            ..spectral(4)
        })
        .unwrap();
        let mean = judged(&tables, 8.0);
        assert!(mean < previous, "{frames} frames: {mean} after {previous}");
        previous = mean;
    }
}

#[test]
fn one_frame_is_the_single_set() {
    for config in [spectral(4), spectral(9), Config::default()] {
        let single = specgen::generate(&config).unwrap();
        assert_eq!(specgen::generate_frames(&config).unwrap(), vec![single]);
    }
    // Frames differ from one another.
    let tables = specgen::generate_frames(&Config {
        frames: 4,
        ..spectral(4)
    })
    .unwrap();
    assert_ne!(tables[0].offsets(), tables[1].offsets());
}

#[test]
fn mode_and_range_do_not_restrict_the_spectral_method() {
    let reference = specgen::generate(&spectral(6)).unwrap();
    let other = Config {
        mode: Mode::Linear,
        min_nm: 500.0,
        max_nm: 510.0,
        ..spectral(6)
    };
    assert_eq!(
        specgen::generate(&other).unwrap().samples,
        reference.samples
    );
    // Fraunhofer's 3-or-4 rule is the diagonal method's only.
    assert!(
        specgen::generate(&Config {
            mode: Mode::Fraunhofer,
            ..spectral(7)
        })
        .is_ok()
    );
}

#[test]
fn helium_d_line_gives_zero_offset_at_587_56() {
    // glTF's reference: helium d 587.56 nm with hydrogen F 486.13 and C 656.27.
    let lines = ReferenceLine::HeliumD.lines();
    assert_eq!(
        (lines.reference, lines.f, lines.c),
        (587.56, 486.13, 656.27)
    );
    for config in [
        Config {
            reference_line: ReferenceLine::HeliumD,
            ..spectral(4)
        },
        Config {
            reference_line: ReferenceLine::HeliumD,
            material: None,
            ..Config::default()
        },
    ] {
        assert_eq!(config.offset_at(587.56).unwrap(), 0.0, "{config:?}");
        assert_ne!(config.offset_at(589.3).unwrap(), 0.0, "{config:?}");
    }
}

#[test]
fn material_offsets_follow_the_measured_dispersion() {
    let with = specgen::generate(&spectral(5)).unwrap();
    let without = specgen::generate(&Config {
        material: None,
        ..spectral(5)
    })
    .unwrap();
    assert_ne!(with.offsets(), without.offsets());
    // Diagonal too: the material replaces the Cauchy model at the same wavelengths.
    let config = Config {
        material: Some("diamond".into()),
        ..Config::default()
    };
    let table = specgen::generate(&config).unwrap();
    let diamond = materials::lookup("diamond").unwrap();
    for s in &table.samples {
        let expected = diamond.normalised_offset(s.wavelength_nm, &ReferenceLine::SodiumD.lines());
        assert_eq!(s.offset, expected);
    }
    assert!(
        specgen::generate(&Config {
            material: Some("unobtainium".into()),
            ..Config::default()
        })
        .is_err()
    );
}

#[test]
fn diagonal_frames_are_refused() {
    let err = specgen::generate_frames(&Config {
        frames: 2,
        ..Config::default()
    })
    .unwrap_err();
    assert!(matches!(
        err,
        specgen::Error::FramesNeedSpectral { frames: 2 }
    ));
    for frames in [0, specgen::MAX_FRAMES + 1] {
        let config = Config {
            frames,
            method: Method::Spectral,
            ..Config::default()
        };
        assert!(matches!(
            specgen::generate_frames(&config),
            Err(specgen::Error::FrameCount { .. })
        ));
    }
}

#[test]
fn the_fitted_basis_gives_other_matrices_that_still_sum_to_the_identity() {
    let mallett = specgen::generate(&spectral(6)).unwrap();
    let fitted = specgen::generate(&Config {
        basis: specgen::Basis::Fitted,
        ..spectral(6)
    })
    .unwrap();
    assert_eq!(fitted.config.basis, specgen::Basis::Fitted);
    assert_eq!(fitted.samples.len(), 6);
    let sum = fitted.samples.iter().fold(Mat3::ZERO, |a, s| a + s.matrix);
    assert!(sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12, "{sum:?}");
    for (f, m) in fitted.samples.iter().zip(&mallett.samples) {
        assert!(f.matrix.max_abs_diff(&m.matrix) > 1e-4, "K{}", f.index);
    }
    // The same scene scores differently, and both beat the diagonal method.
    let (a, b) = (judged(&[fitted], 8.0), judged(&[mallett], 8.0));
    assert!((a - b).abs() > 1e-3, "{a} vs {b}");
    let diagonal = judged(&[specgen::generate(&Config::default()).unwrap()], 8.0);
    assert!(a < diagonal && b < diagonal, "{a}, {b} vs {diagonal}");
}
