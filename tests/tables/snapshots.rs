//! Snapshots of every code format for a few configurations, so that any change
//! to what users paste shows up in review. Update with
//! `INSTA_UPDATE=always cargo test --test tables snapshots::` and inspect the diff.

use specgen::Choice;
use specgen::emit::{EmitOptions, Format, emit_frames};
use specgen::{Config, Method, Mode, ReferenceLine, Spectral};

/// A temporal sequence: `--frames 3 -n 4 --method spectral`, with the helpers.
fn frames_case() -> (&'static str, &'static str, Config, EmitOptions) {
    (
        "frames3-n4-spectral",
        "--frames 3 -n 4 --method spectral --snippet",
        Config {
            method: Method::Spectral(Spectral {
                frames: 3,
                ..Spectral::default()
            }),
            ..Config::spectral(4)
        },
        EmitOptions {
            snippet: true,
            ..EmitOptions::default()
        },
    )
}

/// (snapshot name, equivalent flags, configuration, options)
fn cases() -> Vec<(&'static str, &'static str, Config, EmitOptions)> {
    let gaussian = Config::diagonal(8, Mode::Gaussian);
    let snippet = EmitOptions {
        snippet: true,
        ..EmitOptions::default()
    };
    vec![
        ("default", "", Config::default(), EmitOptions::default()),
        (
            "n8-gaussian",
            "-n 8 -m gaussian",
            gaussian,
            EmitOptions::default(),
        ),
        ("snippet", "--snippet", Config::default(), snippet),
        frames_case(),
    ]
}

fn check(format: Format) {
    let mut cases = cases();
    // glsl and cpp reproduce the reference tool, whose own output for the
    // defaults `golden.rs` compares byte for byte.
    if matches!(format, Format::Glsl | Format::Cpp) {
        cases.retain(|c| c.0 != "default");
    }
    check_cases(format, cases);
}

fn check_cases(format: Format, cases: Vec<(&str, &str, Config, EmitOptions)>) {
    for (name, flags, config, options) in cases {
        let frames = specgen::generate_frames(&config).unwrap();
        let mut settings = insta::Settings::clone_current();
        settings.set_description(
            format!("specgen --format {} {flags}", format.name())
                .trim_end()
                .to_string(),
        );
        settings.set_omit_expression(true);
        // The files keep the names and folder they had when this file was
        // the test crate tests/tables/snapshots.rs.
        settings.set_snapshot_path("../snapshots");
        settings.set_prepend_module_to_snapshot(false);
        settings.bind(|| {
            insta::assert_snapshot!(
                format!("snapshots__{}-{name}", format.name()),
                emit_frames(&frames, format, options)
            )
        });
    }
}

#[test]
fn wgsl() {
    check(Format::Wgsl);
}

#[test]
fn hlsl() {
    check(Format::Hlsl);
}

#[test]
fn msl() {
    check(Format::Msl);
}

#[test]
fn rust() {
    check(Format::Rust);
}

#[test]
fn glsl() {
    check(Format::Glsl);
}

#[test]
fn cpp() {
    check(Format::Cpp);
}

// Text and JSON, for how they carry several frames.

#[test]
fn text_frames() {
    check_cases(Format::Text, vec![frames_case()]);
}

#[test]
fn json_frames() {
    check_cases(Format::Json, vec![frames_case()]);
}

#[test]
fn wgsl_material_at_the_helium_d_line() {
    check_cases(
        Format::Wgsl,
        vec![(
            "material-bk7-line-d",
            "--material N-BK7 --reference-line d --snippet",
            Config {
                material: specgen::Material::find("N-BK7").ok(),
                reference_line: ReferenceLine::HeliumD,
                ..Config::default()
            },
            EmitOptions {
                snippet: true,
                ..EmitOptions::default()
            },
        )],
    );
}

/// What a snapshot file holds below its header.
fn snapshot_body(name: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(format!("snapshots__{name}.snap"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (_, body) = text
        .strip_prefix("---\n")
        .and_then(|t| t.split_once("\n---\n"))
        .unwrap_or_else(|| panic!("{}: no header", path.display()));
    body.to_string()
}

/// insta trims the newlines around a snapshot, so on their own the snapshots
/// do not pin how an output begins and ends: each format's output is, byte for
/// byte, its snapshot's trimmed text and exactly one final newline.
#[test]
fn outputs_end_with_exactly_one_newline() {
    for format in [
        Format::Wgsl,
        Format::Hlsl,
        Format::Msl,
        Format::Rust,
        Format::Glsl,
        Format::Cpp,
        Format::Text,
        Format::Json,
    ] {
        let mut checked = 0;
        for (name, _, config, options) in cases() {
            let snapshot = format!("{}-{name}", format.name());
            let exists = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join(format!("tests/snapshots/snapshots__{snapshot}.snap"))
                .exists();
            if !exists {
                continue;
            }
            let frames = specgen::generate_frames(&config).unwrap();
            let out = emit_frames(&frames, format, options);
            // The file holds the trimmed text and one newline.
            assert_eq!(out, snapshot_body(&snapshot), "{snapshot}");
            checked += 1;
        }
        // Text and JSON have the frames snapshot only; the code formats all four
        // (glsl and cpp three: their defaults are golden files).
        assert!(checked >= 1, "no snapshot of {}", format.name());
    }
    // The formats whose defaults the golden files hold, and a body that is not
    // trimmed at its start either.
    let glsl = emit_frames(
        &specgen::generate_frames(&Config::default()).unwrap(),
        Format::Glsl,
        EmitOptions::default(),
    );
    assert!(
        glsl.starts_with("const mat3 K0")
            && glsl.ends_with(";\n// Average offset distance: 0.33333333\n"),
        "{glsl}"
    );
}
