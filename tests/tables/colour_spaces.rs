//! Working colour spaces: published matrices, both methods in every space, the
//! command line's refusals, and what outputs say about the space.

use crate::common::{refused, specgen};
use specgen::Basis;
use specgen::Choice;
use specgen::emit::{EmitOptions, Format, emit_frames};
use specgen::judge::SceneSet;
use specgen::judge::eval::{self, EvalOptions};
use specgen::{ColourSpace, Primaries};
use specgen::{Config, Diagonal, Mat3, Method, Mode, Spectral, WavelengthRange};

const ALL_SPACES: [ColourSpace; 5] = ColourSpace::NAMED;

fn custom() -> ColourSpace {
    // Adobe RGB (1998) primaries with a D50 white: a custom space that needs adaptation.
    ColourSpace::Custom(Primaries {
        rgb: [[0.64, 0.33], [0.21, 0.71], [0.15, 0.06]],
        white: [0.3457, 0.3585],
    })
}

fn every_space() -> Vec<ColourSpace> {
    let mut all = ALL_SPACES.to_vec();
    all.push(custom());
    all
}

// CSS Color Module Level 4 (W3C CR 2024), sample code: linear Rec.2020 → XYZ
// (D65), the same digits colour-science gives.
const REC2020_TO_XYZ: Mat3 = Mat3([
    [0.6369580483012914, 0.14461690358620832, 0.1688809751641721],
    [0.2627002120112671, 0.6779980715188708, 0.05930171646986196],
    [0.0, 0.028072693049087428, 1.060985057710791],
]);
// CSS Color 4: linear Display P3 → XYZ (D65).
const P3_TO_XYZ: Mat3 = Mat3([
    [0.4865709486482162, 0.26566769316909306, 0.1982172852343625],
    [0.2289745640697488, 0.6917385218365064, 0.079286914093745],
    [0.0, 0.04511338185890264, 1.043944368900976],
]);
// Academy TB-2014-004 (ACES), AP1 → XYZ and AP0 → XYZ, ten decimals.
const AP1_TO_XYZ: Mat3 = Mat3([
    [0.6624541811, 0.1340042065, 0.1561876870],
    [0.2722287168, 0.6740817658, 0.0536895174],
    [-0.0055746495, 0.0040607335, 1.0103391003],
]);
const AP0_TO_XYZ: Mat3 = Mat3([
    [0.9525523959, 0.0000000000, 0.0000936786],
    [0.3439664498, 0.7281660966, -0.0721325464],
    [0.0000000000, 0.0000000000, 1.0088251844],
]);

#[test]
fn normalised_primary_matrices_match_the_published_ones() {
    let npm = |s: ColourSpace| s.primaries().npm();
    assert!(npm(ColourSpace::Rec2020).max_abs_diff(&REC2020_TO_XYZ) < 1e-15);
    assert!(npm(ColourSpace::DisplayP3).max_abs_diff(&P3_TO_XYZ) < 1e-15);
    assert!(npm(ColourSpace::AcesCg).max_abs_diff(&AP1_TO_XYZ) < 6e-11);
    assert!(npm(ColourSpace::Aces2065_1).max_abs_diff(&AP0_TO_XYZ) < 6e-11);
    // D65 spaces need no adaptation: xyz_to_rgb is the NPM's inverse.
    let rec2020 = ColourSpace::Rec2020.matrices().xyz_to_rgb;
    assert!(
        (rec2020 * REC2020_TO_XYZ).max_abs_diff(&Mat3::IDENTITY) < 1e-14,
        "{rec2020:?}"
    );
}

fn diagonal_configs(space: ColourSpace) -> Vec<Config> {
    let base = Config {
        colour_space: space,
        ..Config::default()
    };
    vec![
        base.clone(),
        Config {
            samples: 3,
            ..base.clone()
        },
        Config {
            samples: 8,
            method: Method::Diagonal(Diagonal {
                mode: Mode::Gaussian,
                ..Diagonal::default()
            }),
            ..base.clone()
        },
        Config {
            samples: 16,
            method: Method::Diagonal(Diagonal {
                mode: Mode::Linear,
                range: WavelengthRange {
                    min_nm: 400.0,
                    max_nm: 700.0,
                },
                correct: true,
            }),
            ..base
        },
    ]
}

#[test]
fn diagonal_matrices_are_the_published_npm_sandwich() {
    for (space, npm) in [
        (ColourSpace::DisplayP3, P3_TO_XYZ),
        (ColourSpace::Rec2020, REC2020_TO_XYZ),
    ] {
        let inverse = npm.inverse().unwrap();
        for config in diagonal_configs(space) {
            let table = specgen::generate(&config).unwrap();
            for s in &table.samples {
                let w = s.xyz_weight;
                let diag = Mat3([[w[0], 0.0, 0.0], [0.0, w[1], 0.0], [0.0, 0.0, w[2]]]);
                let expected = inverse * diag * npm;
                assert!(
                    s.matrix.max_abs_diff(&expected) < 1e-9,
                    "{} K{}",
                    space.name(),
                    s.index
                );
            }
        }
    }
}

#[test]
fn every_space_sums_to_the_identity_in_every_frame() {
    for space in every_space() {
        for config in diagonal_configs(space) {
            let table = specgen::generate(&config).unwrap();
            let tolerance = if space.is_srgb() { 1e-6 } else { 1e-12 };
            assert!(table.sum.max_abs_diff(&Mat3::IDENTITY) < tolerance);
        }
        for &basis in Basis::ALL {
            let config = Config {
                method: Method::Spectral(Spectral {
                    basis: Some(basis),
                    frames: 3,
                }),
                colour_space: space,
                ..Config::spectral(8)
            };
            for table in specgen::generate_frames(&config).unwrap().iter() {
                let sum: Mat3 = table.samples.iter().map(|s| s.matrix).sum();
                assert!(
                    sum.max_abs_diff(&Mat3::IDENTITY) < 1e-12,
                    "{} {}: {sum:?}",
                    space.name(),
                    basis.name()
                );
            }
        }
    }
}

#[test]
fn both_methods_conjugate_the_srgb_operator() {
    for space in every_space() {
        let a = space.matrices().srgb_to_rgb;
        let a_inv = a.inverse().unwrap();
        // Spectral with an sRGB basis: K' = A·K·A⁻¹, frame by frame.
        for basis in [Basis::Mallett2019, Basis::Fitted] {
            let srgb = Config {
                method: Method::Spectral(Spectral {
                    basis: Some(basis),
                    frames: 2,
                }),
                ..Config::spectral(6)
            };
            let there = Config {
                colour_space: space,
                ..srgb.clone()
            };
            let (k, k2) = (
                specgen::generate_frames(&srgb).unwrap(),
                specgen::generate_frames(&there).unwrap(),
            );
            for (t, t2) in k.iter().zip(k2.iter()) {
                for (s, s2) in t.samples.iter().zip(&t2.samples) {
                    assert_eq!(s.wavelength_nm, s2.wavelength_nm);
                    assert_eq!(s.offset, s2.offset);
                    let expected = a * s.matrix * a_inv;
                    assert!(s2.matrix.max_abs_diff(&expected) < 1e-9, "{}", space.name());
                }
            }
        }
        // Diagonal: the same, to the rounding of the reference tool's sRGB pair.
        let srgb = specgen::generate(&Config::default()).unwrap();
        let there = specgen::generate(&Config {
            colour_space: space,
            ..Config::default()
        })
        .unwrap();
        for (s, s2) in srgb.samples.iter().zip(&there.samples) {
            assert!(s2.matrix.max_abs_diff(&(a * s.matrix * a_inv)) < 1e-5);
        }
    }
}

#[test]
fn eval_in_another_space_scores_srgb_content_as_srgb_does() {
    let options = EvalOptions {
        spreads_px: vec![8.0],
        ..EvalOptions::default()
    };
    let srgb = eval::report(&Config::spectral(8), &options).unwrap();
    for space in ALL_SPACES {
        let config = Config {
            colour_space: space,
            ..Config::spectral(8)
        };
        let there = eval::report(&config, &options).unwrap();
        assert_eq!(there.colour_space, space);
        let (a, b) = (srgb.rows[0].config.mean, there.rows[0].config.mean);
        assert!((a - b).abs() < 1e-6 * a, "{}: {a} vs {b}", space.name());
        assert!(b < there.rows[0].diagonal_best.mean);
    }
}

#[test]
fn spectral_beats_diagonal_on_the_wide_gamut_scene_in_rec2020() {
    let options = EvalOptions {
        scene: SceneSet::WideGamut,
        ..EvalOptions::default()
    };
    for n in [4, 8] {
        for basis in [Basis::Mallett2019, Basis::Gamut] {
            let config = Config {
                colour_space: ColourSpace::Rec2020,
                method: Method::Spectral(Spectral {
                    basis: Some(basis),
                    frames: 1,
                }),
                ..Config::spectral(n)
            };
            let report = eval::report(&config, &options).unwrap();
            assert_eq!(report.patches, 37 * 5);
            for row in &report.rows {
                assert!(
                    row.config.mean < row.diagonal_best.mean,
                    "N = {n}, {}: {row:?}",
                    basis.name()
                );
            }
        }
    }
}

fn run(args: &[&str]) -> String {
    let out = specgen().args(args).output().unwrap();
    assert!(out.status.success(), "{args:?}");
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn srgb_and_its_alias_change_no_byte() {
    for format in ["text", "glsl", "cpp", "json", "wgsl", "hlsl", "msl", "rust"] {
        for extra in [
            &[][..],
            &["--method", "spectral", "-n", "6", "--frames", "2"],
        ] {
            let mut args = vec!["-f", format, "--snippet", "-d"];
            args.extend_from_slice(extra);
            let plain = run(&args);
            for name in ["srgb", "rec709", "SRGB"] {
                let mut with = args.clone();
                with.extend_from_slice(&["--colour-space", name]);
                assert_eq!(run(&with), plain, "{format} {name}");
            }
        }
    }
}

#[test]
fn outputs_name_the_space() {
    let json: serde_json::Value =
        serde_json::from_str(&run(&["-f", "json", "--colour-space", "rec2020"])).unwrap();
    let space = &json["config"]["colour_space"];
    assert_eq!(space["name"], "rec2020");
    assert_eq!(
        space["primaries"],
        serde_json::json!([0.708, 0.292, 0.17, 0.797, 0.131, 0.046])
    );
    assert_eq!(space["white"], serde_json::json!([0.3127, 0.329]));
    let json: serde_json::Value = serde_json::from_str(&run(&["-f", "json"])).unwrap();
    assert!(json["config"].get("colour_space").is_none());
    let json: serde_json::Value = serde_json::from_str(&run(&[
        "-f",
        "json",
        "--primaries",
        "0.64,0.33,0.21,0.71,0.15,0.06",
        "--white",
        "0.3457,0.3585",
    ]))
    .unwrap();
    assert_eq!(json["config"]["colour_space"]["name"], "custom");
    assert_eq!(
        json["config"]["colour_space"]["white"],
        serde_json::json!([0.3457, 0.3585])
    );
    for format in ["text", "glsl", "cpp", "wgsl", "hlsl", "msl", "rust"] {
        let out = run(&["-f", format, "--colour-space", "acescg"]);
        assert!(
            out.contains("colour space acescg (primaries xy R 0.713 0.293")
                && out.contains("Bradford"),
            "{format}: {out}"
        );
    }
    let out = run(&["eval", "-n", "4", "--colour-space", "display-p3"]);
    assert!(out.contains("colour space display-p3"), "{out}");
    let json: serde_json::Value = serde_json::from_str(&run(&[
        "eval",
        "-n",
        "4",
        "--colour-space",
        "display-p3",
        "-f",
        "json",
    ]))
    .unwrap();
    assert_eq!(json["report"]["colour_space"]["name"], "display-p3");
}

#[test]
fn the_matrices_written_are_the_spaces() {
    let config = Config {
        colour_space: ColourSpace::DisplayP3,
        ..Config::spectral(5)
    };
    let frames = specgen::generate_frames(&config).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&emit_frames(&frames, Format::Json, EmitOptions::default())).unwrap();
    let k0 = &json["samples"][0]["matrix"];
    for r in 0..3 {
        for c in 0..3 {
            assert_eq!(
                k0[r][c].as_f64().unwrap(),
                frames[0].samples[0].matrix.at(r, c)
            );
        }
    }
}

#[test]
fn bad_spaces_are_refused_naming_the_flag() {
    refused(
        &["--colour-space", "adobe-rgb"],
        "'--colour-space <NAME>': unknown colour space (allowed: srgb, display-p3, rec2020, acescg, aces2065-1",
    );
    refused(&["eval", "--colour-space", "p3"], "--colour-space");
    refused(
        &["--primaries", "0.7,0.3,0.4,0.2,0.1,0.1"],
        "invalid --primaries: the three primaries lie on one line",
    );
    refused(
        &["--primaries", "0.64,0.33,0.64,0.33,0.15,0.06"],
        "invalid --primaries",
    );
    refused(
        &[
            "--primaries",
            "0.64,0.33,0.3,0.6,0.15,0.06",
            "--white",
            "0.7,0.1",
        ],
        "invalid --white: the white point must lie strictly inside the triangle",
    );
    refused(
        &[
            "--primaries",
            "0.64,0.33,0.3,0.6,0.15,0.06",
            "--white",
            "0.3,0",
        ],
        "invalid --white",
    );
    for bad in [
        "0.64,0.33,0.3,0.6,0.15",
        "0.64,0.33,0.3,0.6,0.15,nan",
        "a,b,c,d,e,f",
        "0.64,0.33,0.3,0.6,0.15,inf",
    ] {
        refused(
            &["--primaries", bad],
            "'--primaries <xr,yr,xg,yg,xb,yb>': expected xr,yr,xg,yg,xb,yb: 6 finite numbers",
        );
    }
    refused(&["--white", "0.3127,0.3290"], "--primaries");
    refused(
        &[
            "--colour-space",
            "rec2020",
            "--primaries",
            "0.64,0.33,0.3,0.6,0.15,0.06",
        ],
        "cannot be used with",
    );
    // Nothing is written where a refusal happens.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("k.glsl");
    let out = specgen()
        .args(["--colour-space", "xyz", "-o"])
        .arg(&path)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(!path.exists());
}

#[test]
fn the_library_refuses_degenerate_custom_spaces() {
    let config = Config {
        colour_space: ColourSpace::Custom(Primaries {
            rgb: [[0.64, 0.33], [0.3, 0.6], [f64::INFINITY, 0.06]],
            white: [0.3127, 0.3290],
        }),
        ..Config::default()
    };
    let e = specgen::generate(&config).unwrap_err();
    assert_eq!(e.setting(), specgen::Setting::Primaries);
    assert!(!e.to_string().contains("--"), "{e}");
    assert_eq!(
        specgen::cli::describe(&e),
        "invalid --primaries: every chromaticity coordinate must be a finite number (xr,yr,xg,yg,xb,yb: six finite numbers, three non-collinear points)"
    );
}
