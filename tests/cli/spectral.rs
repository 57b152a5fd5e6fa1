//! The spectral method, materials and temporal sequences against their promises.

use specgen::Material;
use specgen::experimental::spectral;
use specgen::judge::Observer;
use specgen::judge::eval::{self, EvalOptions};
use specgen::judge::experimental::Scene;
use specgen::judge::experimental::Truth;
use specgen::judge::{DEFAULT_PATCH_PX, SceneSet, medium_offsets};
use specgen::{Config, Mat3, Method, Mode, ReferenceLine, Spectral, Table};

fn spectral(n: usize) -> Config {
    Config {
        material: Material::find("N-BK7").ok(),
        ..Config::spectral(n)
    }
}

/// [`spectral`] with `frames` per-frame sets.
fn with_frames(n: usize, frames: usize) -> Config {
    Config {
        method: Method::Spectral(Spectral {
            frames,
            ..Spectral::default()
        }),
        ..spectral(n)
    }
}

/// Mean CIEDE2000 of the frame average of `frames` on the judging scene at `spread`.
fn judged(frames: &[Table], spread: f64) -> f64 {
    let scene = Scene::standard(SceneSet::Judging, DEFAULT_PATCH_PX);
    let medium = Material::find("N-BK7").unwrap();
    let offsets = medium_offsets(medium, &ReferenceLine::SodiumD.lines());
    Truth::new(&scene, &Observer::default(), &offsets, spread)
        .score(&scene, frames)
        .mean
}

#[test]
fn matrices_sum_to_the_identity_in_every_frame() {
    for n in [3, 4, 5, 8, 13, 32, 100] {
        for frames in [1, 3, 8] {
            let config = with_frames(n, frames);
            let tables = specgen::generate_frames(&config).unwrap();
            assert_eq!(tables.len(), frames);
            for table in &tables {
                assert_eq!(table.samples.len(), n);
                let sum: Mat3 = table.samples.iter().map(|s| s.matrix).sum();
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
    let response = specgen::experimental::spectral::Response::new(&config).unwrap();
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

/// Mean CIEDE2000 of the frame average of `frames` on the training scene at `spread`.
fn trained(frames: &[Table], spread: f64) -> f64 {
    let scene = Scene::standard(SceneSet::Training, DEFAULT_PATCH_PX);
    let medium = Material::find("N-BK7").unwrap();
    let offsets = medium_offsets(medium, &ReferenceLine::SodiumD.lines());
    Truth::new(&scene, &Observer::default(), &offsets, spread)
        .score(&scene, frames)
        .mean
}

#[test]
fn frame_average_converges_to_the_per_nanometre_limit() {
    // The plain sequence: the default's fitted M = 16 tables (below) are
    // fitted for an engine's TAA and fall out of line.
    use spectral::{Correction, FrameScheme, Order};
    let plain = FrameScheme {
        order: Order::Golden,
        correction: Correction::Others,
        ..FrameScheme::DEFAULT
    };
    for n in [4, 8] {
        let limit = trained(&[spectral::per_nanometre(&spectral(n)).unwrap()], 8.0);
        let mut previous = f64::INFINITY;
        let mut last = 0.0;
        for frames in [1, 2, 4, 16, 64] {
            let tables = spectral::generate_frames_with(&with_frames(n, frames), plain).unwrap();
            let mean = trained(&tables, 8.0);
            assert!(
                mean < previous,
                "N = {n}, {frames} frames: {mean} after {previous}"
            );
            previous = mean;
            last = mean;
        }
        // Measured: N = 4 reaches 0.880 and N = 8 0.777 against a limit of 0.764.
        assert!(
            last < 1.16 * limit,
            "N = {n}: 64 frames {last}, limit {limit}"
        );
        // The fitted M = 16 table's box average stays at most the plain
        // sequence's at every spread. Measured at 8 px: N = 4 0.867 against
        // 1.006 (below the plain 64 frames' 0.880), N = 8 0.790 against 0.821.
        let fitted = specgen::generate_frames(&with_frames(n, 16)).unwrap();
        let same = spectral::generate_frames_with(&with_frames(n, 16), plain).unwrap();
        for spread in [2.0, 8.0, 32.0] {
            let (f, p) = (trained(&fitted, spread), trained(&same, spread));
            assert!(f <= p, "N = {n} at {spread} px: fitted {f}, plain {p}");
        }
    }
}

#[test]
fn frame_matrices_average_to_the_bin_matrices() {
    // Each bin visits each of its M strata once per cycle and the Others
    // correction only moves residuals between bins, so the frames' matrices
    // average to the bin's whole integral (the single table's, which counts
    // whole 0.1 nm cells). The default takes half of each frame's residual out
    // multiplicatively at M = 16 for N = 4 and 8 (`Correction::Fitted`): its
    // average then strays further, as measured below.
    use spectral::{Correction, FrameScheme};
    let others = FrameScheme {
        correction: Correction::Others,
        ..FrameScheme::DEFAULT
    };
    let worst = |n: usize, frames: usize, scheme: FrameScheme| -> f64 {
        let single = specgen::generate(&spectral(n)).unwrap();
        let tables = spectral::generate_frames_with(&with_frames(n, frames), scheme).unwrap();
        // Frames differ in their matrices, not only in their offsets.
        assert!(
            tables[0].samples[0]
                .matrix
                .max_abs_diff(&tables[1].samples[0].matrix)
                > 1e-3
        );
        single
            .samples
            .iter()
            .enumerate()
            .map(|(k, bin)| {
                let mean = tables.iter().fold(Mat3::ZERO, |a, t| {
                    a + Mat3(t.samples[k].matrix.0.map(|r| r.map(|v| v / frames as f64)))
                });
                mean.max_abs_diff(&bin.matrix)
            })
            .fold(0.0, f64::max)
    };
    for n in [4, 8, 16] {
        for frames in [3, 16] {
            let w = worst(n, frames, others);
            assert!(w < 2e-3, "N = {n}, M = {frames}: {w}");
            let fitted = n != 16 && frames == 16;
            let d = worst(n, frames, FrameScheme::DEFAULT);
            if fitted {
                // Measured: 0.0177 (N = 4) and 0.0399 (N = 8), the largest
                // entry's difference; Others keeps within 0.0009.
                assert!((1e-2..5e-2).contains(&d), "N = {n}, M = {frames}: {d}");
            } else {
                assert_eq!(d, w, "N = {n}, M = {frames}");
            }
        }
    }
}

#[test]
fn every_scheme_keeps_the_identity_and_the_single_frame() {
    use spectral::{Correction, FrameScheme, Order, Strata};
    let single = specgen::generate(&spectral(5)).unwrap();
    for strata in Strata::ALL {
        for order in Order::ALL {
            for &correction in <Correction as specgen::Choice>::ALL {
                let scheme = FrameScheme {
                    strata,
                    order,
                    correction,
                };
                let one = spectral::generate_frames_with(&spectral(5), scheme).unwrap();
                assert_eq!(one, vec![single.clone()], "{scheme:?}");
                let config = with_frames(5, 6);
                let tables = spectral::generate_frames_with(&config, scheme).unwrap();
                for (f, table) in tables.iter().enumerate() {
                    let sum: Mat3 = table.samples.iter().map(|s| s.matrix).sum();
                    assert!(
                        sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12,
                        "{scheme:?} frame {f}"
                    );
                }
            }
        }
    }
}

#[test]
fn one_frame_is_the_single_set() {
    for config in [spectral(4), spectral(9), Config::default()] {
        let single = specgen::generate(&config).unwrap();
        assert_eq!(
            specgen::generate_frames(&config).unwrap().into_tables(),
            vec![single]
        );
    }
    // Frames differ from one another.
    let tables = specgen::generate_frames(&with_frames(4, 4)).unwrap();
    assert_ne!(tables[0].offsets(), tables[1].offsets());
    // generate_frame(config, f) is frame f of generate_frames.
    let config = with_frames(7, 5);
    let all = specgen::generate_frames(&config).unwrap();
    for (f, table) in all.iter().enumerate() {
        assert_eq!(&specgen::generate_frame(&config, f).unwrap(), table);
    }
}

#[test]
fn eval_reports_the_curve_the_flicker_and_the_limit() {
    let config = with_frames(4, 8);
    let options = EvalOptions {
        scene: SceneSet::Training,
        ..EvalOptions::default()
    };
    let report = eval::report(&config, &options).unwrap();
    let single = eval::report(&spectral(4), &options).unwrap();
    for (row, one) in report.rows.iter().zip(&single.rows) {
        let frames: Vec<usize> = row.convergence.iter().map(|p| p.frames).collect();
        assert_eq!(frames, [1, 2, 4, 8]);
        assert_eq!(row.convergence[0].stats, one.config);
        assert_eq!(row.convergence[3].stats, row.config);
        assert_eq!(row.limit, one.limit);
        assert!(row.limit.mean < row.config.mean && row.config.mean < one.config.mean);
        let flicker = row.flicker.unwrap();
        assert!(0.0 < flicker.mean && flicker.mean <= flicker.p99 && flicker.p99 <= flicker.max);
        assert!(one.convergence.is_empty() && one.flicker.is_none());
    }
    assert_eq!(eval::curve_frames(1), [1]);
    assert_eq!(eval::curve_frames(12), [1, 2, 4, 8, 12]);
    assert_eq!(eval::curve_frames(16), [1, 2, 4, 8, 16]);
}

#[test]
fn flicker_is_zero_for_identical_frames_and_the_fast_render_is_exact() {
    let scene = Scene::standard(SceneSet::Judging, DEFAULT_PATCH_PX);
    let medium = Material::find("N-BK7").unwrap();
    let offsets = medium_offsets(medium, &ReferenceLine::SodiumD.lines());
    // One observer for the whole test: building it integrates the CMF table.
    let observer = Observer::default();
    let truth = Truth::new(&scene, &observer, &offsets, 8.0);
    let table = specgen::generate(&spectral(4)).unwrap();
    let flicker = truth.flicker(&scene, &[table.clone(), table.clone()]);
    assert!(flicker.max < 1e-9, "{flicker:?}");
    // The render through running sums against a direct sum over the samples.
    let frames = specgen::generate_frames(&with_frames(5, 3)).unwrap();
    let fast = truth.render(&scene, &frames);
    for (px, rgb) in fast.iter().enumerate() {
        let x = px as f64 + 0.5;
        let mut direct = specgen::Rgb::default();
        for t in &frames {
            for s in &t.samples {
                let p = (x + 8.0 * s.offset).rem_euclid(scene.width() as f64);
                let patch = &scene.patches[(p / scene.patch_px as f64) as usize];
                let c = specgen::ColourSpace::Srgb
                    .matrices()
                    .xyz_to_rgb
                    .apply(observer.xyz(&patch.reflectance).0);
                direct += specgen::Rgb(s.matrix.apply(c)) * (1.0 / 3.0);
            }
        }
        let error = *rgb - direct;
        assert!(error.0.iter().all(|e| e.abs() < 1e-12), "pixel {px}");
    }
}

#[test]
fn the_fraunhofer_count_is_the_diagonal_methods_rule_only() {
    assert!(specgen::generate(&spectral(7)).is_ok());
    assert!(specgen::generate(&Config::diagonal(7, Mode::Fraunhofer)).is_err());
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
        assert_eq!(config.offset_at(587.56), 0.0, "{config:?}");
        assert_ne!(config.offset_at(589.3), 0.0, "{config:?}");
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
        material: Material::find("diamond").ok(),
        ..Config::default()
    };
    let table = specgen::generate(&config).unwrap();
    let diamond = Material::find("diamond").unwrap();
    for s in &table.samples {
        let expected = diamond.normalised_offset(s.wavelength_nm, &ReferenceLine::SodiumD.lines());
        assert_eq!(s.offset, expected);
    }
    assert_eq!(
        Material::find("unobtainium"),
        Err(specgen::Error::UnknownMaterial {
            name: "unobtainium".into()
        })
    );
}

#[test]
fn frame_counts_outside_the_range_are_refused() {
    // 1024 frames is the most accepted.
    for frames in [0, 1025] {
        assert!(matches!(
            specgen::generate_frames(&with_frames(4, frames)),
            Err(specgen::Error::FrameCount { .. })
        ));
    }
}

#[test]
fn the_fitted_basis_gives_other_matrices_that_still_sum_to_the_identity() {
    let mallett = specgen::generate(&spectral(6)).unwrap();
    let fitted = specgen::generate(&Config {
        method: Method::Spectral(Spectral {
            basis: Some(specgen::Basis::Fitted),
            frames: 1,
        }),
        ..spectral(6)
    })
    .unwrap();
    assert!(matches!(
        fitted.config.method,
        Method::Spectral(Spectral {
            basis: Some(specgen::Basis::Fitted),
            ..
        })
    ));
    assert_eq!(fitted.samples.len(), 6);
    let sum: Mat3 = fitted.samples.iter().map(|s| s.matrix).sum();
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
