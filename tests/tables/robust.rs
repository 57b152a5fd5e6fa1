//! Inputs that once crashed, hung or printed non-finite numbers, and the
//! command line's messages, help and writes to standard output.

use crate::common::{refused, specgen};
use specgen::Choice;
use specgen::emit::{EmitOptions, Format, write_frames};
use specgen::{Config, Frames, Method, Mode, Spectral};
use std::fs::File;
use std::process::Stdio;

/// Every number a format writes, as text, must read back as a finite number.
fn assert_finite_everywhere(args: &[&str]) {
    for &format in Format::ALL {
        let out = specgen()
            .args(args)
            .args(["-f", format.name()])
            .output()
            .unwrap();
        let text = String::from_utf8(out.stdout).unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?} -f {}", format.name());
        let words: Vec<&str> = text.split(|c: char| !c.is_ascii_alphanumeric()).collect();
        if format == Format::Json {
            // `null` stands only for settings that do not apply.
            let mut value: serde_json::Value = serde_json::from_str(&text).unwrap();
            value.as_object_mut().unwrap().remove("config");
            assert!(!value.to_string().contains("null"), "{args:?}: {value}");
        }
        for bad in ["inf", "NaN", "nan", "null"] {
            if format == Format::Json && bad == "null" {
                continue;
            }
            assert!(
                !words.contains(&bad),
                "{args:?} -f {} prints {bad}",
                format.name()
            );
        }
    }
}

#[test]
fn configurations_that_crashed_are_refused_naming_the_range() {
    // Once: a panic in the f32 writer, or inf/NaN with exit 0.
    for args in [
        &["-m", "linear", "--min", "1e-20", "-f", "wgsl"][..],
        &[
            "-m", "linear", "-p", "linear", "--max", "1e308", "-f", "wgsl",
        ],
        &[
            "-n",
            "8",
            "--analytic",
            "--mode",
            "linear",
            "-f",
            "wgsl",
            "-s",
            "1e-300",
        ],
        &["-m", "linear", "-n", "5", "--min", "5e-324"],
    ] {
        refused(args, "from 1 to 100000");
    }
    refused(
        &[
            "--material",
            "N-BK7",
            "-m",
            "linear",
            "-s",
            "60",
            "-e",
            "700",
            "-f",
            "rust",
        ],
        "--min/--max for --material N-BK7: the N-BK7 formula holds for 300-2500 nm",
    );
    refused(
        &[
            "--material",
            "diamond",
            "-m",
            "linear",
            "-n",
            "5",
            "-s",
            "174.9",
            "-e",
            "700",
        ],
        "holds for 226-780 nm",
    );
    // Samples in the far tail of z̄: normalising would divide by next to nothing.
    refused(
        &["-m", "linear", "-s", "700", "-e", "780"],
        "see essentially none of z̄",
    );
}

#[test]
fn materials_and_extreme_ranges_that_are_accepted_give_finite_numbers() {
    assert_finite_everywhere(&["--material", "diamond"]);
    assert_finite_everywhere(&["--material", "PMMA", "--method", "spectral", "-n", "8"]);
    assert_finite_everywhere(&[
        "--material",
        "diamond",
        "-m",
        "linear",
        "-s",
        "226",
        "-e",
        "780",
    ]);
    assert_finite_everywhere(&["-m", "linear", "-s", "1", "-e", "100000", "-c", "-n", "64"]);
    assert_finite_everywhere(&["-m", "gaussian", "-s", "1", "-e", "100000", "-n", "64"]);
}

#[test]
fn a_table_with_a_non_finite_number_is_refused_by_the_writers() {
    let mut table = specgen::generate(&Config::default()).unwrap();
    table.samples[1].offset = f64::NAN;
    assert!(matches!(
        table.check_finite(),
        Err(specgen::Error::NotFinite {
            what: "IOR offset",
            ..
        })
    ));
    let mut huge = specgen::generate(&Config::default()).unwrap();
    huge.samples[0].matrix.0[1][2] = 1e39; // finite as f64, not as f32
    assert!(huge.check_finite().is_err());
    for t in [table, huge] {
        let frames = Frames::from(t);
        for &format in Format::ALL {
            let mut out = Vec::new();
            let e = write_frames(&frames, format, EmitOptions::default(), &mut out).unwrap_err();
            assert_eq!(e.kind(), std::io::ErrorKind::InvalidData);
            assert!(out.is_empty(), "{} wrote before refusing", format.name());
        }
    }
}

#[test]
fn the_streaming_writer_matches_emit() {
    let config = Config {
        method: Method::Spectral(Spectral {
            frames: 3,
            ..Spectral::default()
        }),
        ..Config::spectral(6)
    };
    let frames = specgen::generate_frames(&config).unwrap();
    let single = specgen::generate(&Config::diagonal(5, Mode::Gaussian)).unwrap();
    for &format in Format::ALL {
        for options in [
            EmitOptions::default(),
            EmitOptions {
                debug: true,
                snippet: true,
                ..EmitOptions::default()
            },
        ] {
            let mut out = Vec::new();
            write_frames(&frames, format, options, &mut out).unwrap();
            assert_eq!(
                String::from_utf8(out).unwrap(),
                specgen::emit::emit_frames(&frames, format, options)
            );
            let mut out = Vec::new();
            write_frames(&Frames::from(single.clone()), format, options, &mut out).unwrap();
            assert_eq!(
                String::from_utf8(out).unwrap(),
                specgen::emit::emit(&single, format, options)
            );
        }
    }
}

#[test]
fn plot_refuses_sizes_it_cannot_draw_and_draws_the_smallest_it_accepts() {
    // 16x16 (any side under 31 x 21) used to spin forever in the polygon fill.
    refused(
        &["plot", "--size", "16x16", "-o", "never.png"],
        "each an integer from 64 to 8192",
    );
    let dir = tempfile::tempdir().unwrap();
    for (size, name) in [
        ("64x64", "a.png"),
        ("64x64", "a.svg"),
        ("64x300", "b.png"),
        ("300x64", "c.svg"),
    ] {
        let path = dir.path().join(name);
        let out = specgen()
            .args(["plot", "--size", size, "-o", path.to_str().unwrap()])
            .timeout(std::time::Duration::from_secs(120))
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{size} {name}: {out:?}");
        assert!(std::fs::metadata(&path).unwrap().len() > 100);
    }
    let e = specgen::judge::plot::plot(
        &Config::default(),
        specgen::judge::plot::PlotFormat::Svg,
        (30, 200),
    )
    .unwrap_err();
    assert!(e.to_string().contains("from 64 to 8192"), "{e}");
}

#[test]
fn messages_stay_on_one_line_and_name_the_flag() {
    refused(&["-n", "4\n5"], "invalid value '4\\n5' for '--n <INT>'");
    refused(
        &["eval", "--patch", "-1"],
        "invalid value '-1' for '--patch <PX>': expected an integer from 4 to 4096",
    );
    refused(
        &["eval", "--patch", "5000"],
        "--patch <PX>': expected an integer from 4 to 4096",
    );
    // Long values are cut short, and no number is echoed in hundreds of digits.
    let long = "9".repeat(400);
    refused(&["-n", &long], "…' for '--n <INT>'");
    let out = specgen().args(["--min", "1e308"]).output().unwrap();
    assert!(
        out.stderr.len() < 200,
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    refused(
        &["-m", "linear", "--min", "700", "--max", "600"],
        "(700 nm) must be smaller",
    );
    refused(
        &["--list-materials", "-f", "glsl"],
        "invalid --format for --list-materials",
    );
}

#[test]
fn subcommand_help_has_the_section_it_refers_to() {
    for sub in ["eval", "plot", "preview"] {
        let out = specgen().args([sub, "--help"]).output().unwrap();
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains("see \"Choosing a mode\" in --help"), "{sub}");
        assert!(
            text.contains("\nChoosing a mode:\n"),
            "{sub} --help lacks the section"
        );
        let out = specgen().args([sub, "--version"]).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{sub} --version");
        assert!(
            String::from_utf8(out.stdout)
                .unwrap()
                .contains(env!("CARGO_PKG_VERSION"))
        );
    }
    let help =
        String::from_utf8(specgen().args(["eval", "--help"]).output().unwrap().stdout).unwrap();
    assert!(
        help.contains("from 0 up to (not\n") || help.contains("from 0 up to (not including) 1")
    );
    refused(&["eval", "--phase", "1"], "--phase");
}

/// Run with standard output on /dev/full.
fn to_full(args: &[&str]) -> std::process::Output {
    std::process::Command::new(assert_cmd::cargo::cargo_bin("specgen"))
        .args(args)
        .stdout(Stdio::from(
            File::options().write(true).open("/dev/full").unwrap(),
        ))
        .output()
        .unwrap()
}

#[test]
fn a_failed_write_to_standard_output_is_an_error() {
    for args in [
        &["--help"][..],
        &["--version"],
        &["eval", "--help"],
        &[],
        &["--list-materials"],
    ] {
        let out = to_full(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_ne!(out.status.code(), Some(0), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.contains("cannot write to standard output: no space left on device"),
            "{stderr}"
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("p.png");
    let out = to_full(&["preview", "--size", "16x16", "-o", png.to_str().unwrap()]);
    assert_ne!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stderr).contains("standard output"));
}

#[test]
fn list_materials_follows_format_and_output() {
    let out = specgen()
        .args(["--list-materials", "-f", "json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let list: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let bk7 = list
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "N-BK7")
        .unwrap();
    // SCHOTT's data sheet: n_d = 1.51680, V_d = 64.17.
    assert!((bk7["n_d"].as_f64().unwrap() - 1.5168).abs() < 5e-5);
    assert!((bk7["v_d"].as_f64().unwrap() - 64.17).abs() < 0.02);
    assert!((bk7["gltf_dispersion"].as_f64().unwrap() - 20.0 / 64.17).abs() < 1e-3);
    assert_eq!(bk7["valid_nm"], serde_json::json!([300.0, 2500.0]));
    assert!(bk7["source"].as_str().unwrap().contains("SCHOTT"));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.txt");
    let out = specgen()
        .args(["--list-materials", "-o", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.stdout.is_empty());
    assert!(std::fs::read_to_string(&path).unwrap().starts_with("name "));
}

#[test]
fn compare_refuses_bad_images_in_one_line_and_leaves_the_heat_map_alone() {
    use crate::common::images::{exr, pfm, png};
    use png::{BitDepth, ColorType};
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name);
    let at = |name: &str| path(name).to_str().unwrap().to_string();
    let grey = |v: f32| vec![[v; 3]; 8];
    pfm(&path("a.pfm"), 4, &grey(0.5));
    pfm(&path("b.pfm"), 4, &grey(0.4));
    pfm(&path("tall.pfm"), 2, &grey(0.4));
    let mut nan = grey(0.4);
    nan[6][1] = f32::NAN;
    pfm(&path("nan.pfm"), 4, &nan);
    let mut inf = grey(0.4);
    inf[1][2] = f32::INFINITY;
    exr(&path("inf.exr"), 4, &inf, None);
    exr(&path("clear.exr"), 4, &grey(0.4), Some(&[0.0; 8]));
    let pfm_bytes = std::fs::read(path("b.pfm")).unwrap();
    std::fs::write(path("short.pfm"), &pfm_bytes[..pfm_bytes.len() - 4]).unwrap();
    let exr_bytes = std::fs::read(path("inf.exr")).unwrap();
    std::fs::write(path("short.exr"), &exr_bytes[..exr_bytes.len() / 2]).unwrap();
    png(
        &path("b.png"),
        (4, 2),
        ColorType::Rgb,
        BitDepth::Eight,
        &[100; 24],
    );
    let png_bytes = std::fs::read(path("b.png")).unwrap();
    std::fs::write(path("short.png"), &png_bytes[..png_bytes.len() - 16]).unwrap();
    png(
        &path("four.png"),
        (4, 2),
        ColorType::Grayscale,
        BitDepth::Four,
        &[0x12; 4],
    );
    png(
        &path("indexed.png"),
        (4, 2),
        ColorType::Indexed,
        BitDepth::Eight,
        &[1; 8],
    );
    png(
        &path("black.png"),
        (4, 2),
        ColorType::Grayscale,
        BitDepth::Sixteen,
        &[0; 8],
    );
    png(
        &path("small.png"),
        (2, 2),
        ColorType::Grayscale,
        BitDepth::Eight,
        &[255; 4],
    );
    std::fs::write(path("text.txt"), "P3\n1 1\n255\n0 0 0\n").unwrap();
    std::fs::write(path("huge.pfm"), "PF\n8193 8192\n-1\n").unwrap();

    let (a, b) = (at("a.pfm"), at("b.pfm"));
    let heat = at("heat.png");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec![a.clone(), at("tall.pfm")], "invalid APPROX"),
        (
            vec![a.clone(), at("tall.pfm")],
            "the images differ in size: the truth is 4x2, the approximation 2x4",
        ),
        (vec![at("none.exr"), b.clone()], "cannot read TRUTH"),
        (vec![at("none.exr"), b.clone()], "no such file or directory"),
        (vec![a.clone(), at("")], "cannot read APPROX"),
        (
            vec![a.clone(), at("text.txt")],
            "not an OpenEXR, PFM or PNG file",
        ),
        (
            vec![a.clone(), at("short.pfm")],
            "malformed PFM file: 4x2 with 3 channels takes 96 bytes",
        ),
        (vec![a.clone(), at("short.exr")], "invalid APPROX"),
        (vec![a.clone(), at("short.exr")], "malformed OpenEXR file"),
        (vec![at("short.png"), b.clone()], "malformed PNG file"),
        (
            vec![a.clone(), at("nan.pfm")],
            "pixel (2, 1) has NaN in G (every sample must be finite)",
        ),
        (vec![at("inf.exr"), b.clone()], "invalid TRUTH"),
        (vec![at("inf.exr"), b.clone()], "pixel (1, 0) has inf in B"),
        (
            vec![a.clone(), at("four.png")],
            "unsupported PNG: 4 bits per sample",
        ),
        (
            vec![a.clone(), at("indexed.png")],
            "unsupported PNG: indexed colour",
        ),
        (
            vec![a.clone(), b.clone(), "--mask".into(), at("black.png")],
            "invalid --mask",
        ),
        (
            vec![a.clone(), b.clone(), "--mask".into(), at("black.png")],
            "the mask counts no pixel",
        ),
        (
            vec![a.clone(), b.clone(), "--mask".into(), at("small.png")],
            "the mask is 2x2, the images 4x2",
        ),
        (
            vec![a.clone(), b.clone(), "--mask".into(), at("nan.pfm")],
            "invalid --mask",
        ),
        (
            vec![a.clone(), at("clear.exr")],
            "nothing to compare: no pixel has alpha above 0",
        ),
        (
            vec![a.clone(), b.clone(), "--encoding".into(), "gamma".into()],
            "invalid value 'gamma' for '--encoding <ENCODING>' (allowed: srgb, linear)",
        ),
        (
            vec![a.clone(), b.clone(), "--colour-space".into(), "cmyk".into()],
            "--colour-space <NAME>': unknown colour space (allowed: srgb, display-p3, rec2020, acescg, aces2065-1, rec709, p3-d65, ap1)",
        ),
        (
            vec![a.clone(), b.clone(), "-f".into(), "csv".into()],
            "--format",
        ),
        (vec![a.clone()], "<APPROX>"),
    ];
    for (args, needle) in &cases {
        let mut args: Vec<&str> = args.iter().map(String::as_str).collect();
        args.insert(0, "compare");
        refused(&args, needle);
        // No heat map is created, and one that exists is left as it was.
        args.extend(["-o", &heat]);
        refused(&args, needle);
        assert!(!path("heat.png").exists(), "{args:?} created the heat map");
        std::fs::write(path("heat.png"), "keep me").unwrap();
        refused(&args, needle);
        assert_eq!(
            std::fs::read(path("heat.png")).unwrap(),
            b"keep me",
            "{args:?}"
        );
        std::fs::remove_file(path("heat.png")).unwrap();
    }
    refused(
        &["compare", &a, &b, "-o", &at("heat.jpg")],
        "invalid --output",
    );
    refused(
        &["compare", &a, &b, "-o", &at("heat.jpg")],
        "unknown extension (allowed: .png)",
    );
    assert!(!path("heat.jpg").exists());
    // What is left is what the test wrote.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 16);
}

#[test]
fn compare_help_names_its_images_and_its_refusals() {
    let out = specgen().args(["compare", "--help"]).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let help = String::from_utf8(out.stdout).unwrap();
    for words in [
        "Usage: specgen compare [OPTIONS] <TRUTH> <APPROX>",
        "--mask <FILE>",
        "--encoding <ENCODING>",
        "[possible values: srgb, linear]",
        "--colour-space <NAME>",
        "-o, --output <FILE>",
        "Errors exit with status 2",
    ] {
        assert!(
            help.contains(words),
            "compare --help lacks {words:?}:\n{help}"
        );
    }
    let top = String::from_utf8(specgen().arg("--help").output().unwrap().stdout).unwrap();
    assert!(
        top.contains("\n  compare  Score a render made anywhere"),
        "{top}"
    );
}
