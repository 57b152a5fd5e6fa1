//! What every format shares: well-formed literals, the command line writing
//! what the library does, the snippet appended to the reference layouts, and how
//! temporal sequences are laid out.

use crate::tables::*;
use specgen::Choice;
use specgen::emit::{EmitOptions, Format, emit, emit_frames};
use specgen::{Config, Method, Mode, Spectral};

#[test]
fn literals_are_well_formed() {
    for format in [Format::Wgsl, Format::Hlsl, Format::Msl, Format::Rust] {
        let text = code(&sized(8, Mode::Gaussian), format, true);
        assert!(!text.contains("-0.0,") && !text.contains("-0.0)"), "{text}");
        assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
    }
    // Metal has no double: every literal of the constants carries `f`.
    let msl = code(&sized(8, Mode::Gaussian), Format::Msl, false);
    for line in msl.lines().filter(|l| !l.trim_start().starts_with("//")) {
        for token in line.split([',', '(', ')', '{', '}', ' ']) {
            if token.contains('.') {
                assert!(token.ends_with('f'), "{token} in {line}");
            }
        }
    }
}

#[test]
fn the_command_line_writes_the_same_as_the_library() {
    for format in [
        Format::Wgsl,
        Format::Hlsl,
        Format::Msl,
        Format::Rust,
        Format::Glsl,
        Format::Cpp,
    ] {
        for snippet in [false, true] {
            let mut args = vec!["-n", "8", "-m", "gaussian", "--format", format.name()];
            if snippet {
                args.push("--snippet");
            }
            let out = assert_cmd::Command::cargo_bin("specgen")
                .unwrap()
                .args(&args)
                .output()
                .unwrap();
            assert!(out.status.success());
            assert_eq!(
                String::from_utf8(out.stdout).unwrap(),
                code(&sized(8, Mode::Gaussian), format, snippet),
                "{args:?}"
            );
        }
    }
}

#[test]
fn snippet_only_appends_to_the_reference_layouts() {
    for format in [Format::Glsl, Format::Cpp] {
        for config in configs().into_iter().step_by(5) {
            let table = table(config);
            let plain = code(&table, format, false);
            let with = code(&table, format, true);
            assert!(with.starts_with(&plain) && with.len() > plain.len());
        }
    }
    for format in [Format::Text, Format::Json] {
        let table = sized(4, Mode::Fraunhofer);
        assert_eq!(code(&table, format, true), code(&table, format, false));
    }
}

#[test]
fn frames_json_lists_every_frame_under_one_configuration() {
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let json: serde_json::Value =
            serde_json::from_str(&frames_code(&frames, Format::Json, false)).unwrap();
        assert_eq!(json["config"]["samples"], n);
        assert!(json.get("samples").is_none(), "no top-level samples");
        let list = json["frames"].as_array().unwrap();
        assert_eq!(list.len(), m);
        for (f, (frame, table)) in list.iter().zip(&frames).enumerate() {
            assert_eq!(frame["frame"], f);
            let samples = frame["samples"].as_array().unwrap();
            assert_eq!(samples.len(), n);
            for (s, want) in samples.iter().zip(&table.samples) {
                // serde_json's parser may be an ulp off; the literal tests
                // read the numbers exactly.
                let close = |v: &serde_json::Value, w: f64| {
                    (v.as_f64().unwrap() - w).abs() <= 1e-15 * w.abs().max(1.0)
                };
                assert!(close(&s["wavelength_nm"], want.wavelength_nm));
                assert!(close(&s["offset"], want.offset));
            }
            for r in 0..3 {
                for c in 0..3 {
                    let v = frame["sum"][r][c].as_f64().unwrap();
                    let identity = if r == c { 1.0 } else { 0.0 };
                    assert!(
                        (v - identity).abs() <= 1e-9,
                        "{}, frame {f}: sum[{r}][{c}] = {v}",
                        describe(&frames)
                    );
                }
            }
            // The bins integrate D65 under CIE 1931 over 380-780 nm: Σ W_n is
            // that white, Y = 1 and X, Z within 1e-3 of CIE 015's 0.95047, 1.08883.
            let w = &frame["xyz_weight_sum"];
            assert_eq!(w.as_array().unwrap().len(), 3);
            assert!((w[1].as_f64().unwrap() - 1.0).abs() < 1e-12, "{w}");
            assert!((w[0].as_f64().unwrap() - 0.95047).abs() < 1e-3, "{w}");
            assert!((w[2].as_f64().unwrap() - 1.08883).abs() < 1e-3, "{w}");
            assert_eq!(
                w, &list[0]["xyz_weight_sum"],
                "the same bins in every frame"
            );
            // The mean distance between neighbouring offsets of this frame.
            let o = table.offsets();
            let mean = o.windows(2).map(|p| (p[0] - p[1]).abs()).sum::<f64>() / (n - 1) as f64;
            let got = frame["average_offset_distance"].as_f64().unwrap();
            assert!((got - mean).abs() <= 1e-15 * mean, "{got} vs {mean}");
        }
        // Each frame's entry is the single-table object of that frame, less
        // its configuration.
        for (frame, table) in list.iter().zip(&frames) {
            let mut single: serde_json::Value =
                serde_json::from_str(&emit(table, Format::Json, EmitOptions::default())).unwrap();
            let single = single.as_object_mut().unwrap();
            assert_eq!(single.remove("config").unwrap(), json["config"]);
            let mut entry = frame.as_object().unwrap().clone();
            entry.remove("frame");
            assert_eq!(&entry, single);
        }
    }
}

#[test]
fn frames_text_is_each_frames_table_under_its_header() {
    for options in [
        EmitOptions::default(),
        EmitOptions {
            debug: true,
            snippet: false,
            ..EmitOptions::default()
        },
    ] {
        for frames in sequences() {
            let m = frames.len();
            let text = emit_frames(&frames, Format::Text, options);
            let blocks: Vec<String> = frames
                .iter()
                .enumerate()
                .map(|(f, t)| format!("Frame {f} of {m}:\n{}", emit(t, Format::Text, options)))
                .collect();
            assert_eq!(text, blocks.join("\n"));
        }
    }
}

#[test]
fn frames_literals_agree_with_json() {
    for frames in sequences() {
        for (format, by_columns) in [
            (Format::Wgsl, true),
            (Format::Hlsl, false),
            (Format::Msl, true),
            (Format::Rust, false),
            (Format::Glsl, true),
            (Format::Cpp, true),
        ] {
            let got = literals(&frames_code(&frames, format, false));
            let want = expected_frame_numbers(&frames, by_columns);
            let what = format!("{} {}", format.name(), describe(&frames));
            assert_eq!(got.len(), want.len(), "{what}");
            for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                if format == Format::Cpp {
                    // Doubles written with the fewest digits that read back exactly.
                    assert_eq!(g, w, "{what}: number {i}");
                } else {
                    assert_eq!(
                        *g as f32, *w as f32,
                        "{what}: number {i} is {g}, JSON says {w}"
                    );
                    assert!(
                        (g - w).abs() <= 1e-7 * w.abs().max(1.0),
                        "{what}: {g} vs {w}"
                    );
                }
            }
        }
    }
}

#[test]
fn frames_command_line_writes_what_the_library_does() {
    let config = |frames| Config {
        method: Method::Spectral(Spectral {
            frames,
            ..Spectral::default()
        }),
        ..Config::spectral(4)
    };
    let three = specgen::generate_frames(&config(3)).unwrap();
    let one = table(config(1));
    for &format in Format::ALL {
        for snippet in [false, true] {
            for (m, want) in [
                ("3", frames_code(&three, format, snippet)),
                ("1", code(&one, format, snippet)),
            ] {
                let mut args = vec![
                    "-n",
                    "4",
                    "--method",
                    "spectral",
                    "--frames",
                    m,
                    "--format",
                    format.name(),
                ];
                if snippet {
                    args.push("--snippet");
                }
                let out = assert_cmd::Command::cargo_bin("specgen")
                    .unwrap()
                    .args(&args)
                    .output()
                    .unwrap();
                assert!(out.status.success(), "{args:?}");
                assert_eq!(String::from_utf8(out.stdout).unwrap(), want, "{args:?}");
            }
        }
    }
}

#[test]
fn frames_declare_their_counts_and_label_every_matrix() {
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        for (format, declarations) in [
            (
                Format::Wgsl,
                [
                    format!("const SPECGEN_FRAMES: u32 = {m};"),
                    format!("const SPECGEN_SAMPLES: u32 = {n};"),
                ],
            ),
            (
                Format::Glsl,
                [
                    format!("const int SPECGEN_FRAMES = {m};"),
                    format!("const int SPECGEN_SAMPLES = {n};"),
                ],
            ),
            (
                Format::Hlsl,
                [
                    format!("static const int SPECGEN_FRAMES = {m};"),
                    format!("static const int SPECGEN_SAMPLES = {n};"),
                ],
            ),
            (
                Format::Msl,
                [
                    format!("constant int SPECGEN_FRAMES = {m};"),
                    format!("constant int SPECGEN_SAMPLES = {n};"),
                ],
            ),
            (
                Format::Rust,
                [
                    format!("pub const FRAMES: usize = {m};"),
                    format!("pub const SAMPLES: usize = {n};"),
                ],
            ),
            (
                Format::Cpp,
                [
                    format!("const std::size_t SPECGEN_FRAMES = {m};"),
                    format!("const std::size_t SPECGEN_SAMPLES = {n};"),
                ],
            ),
        ] {
            let text = frames_code(&frames, format, false);
            for line in &declarations {
                assert!(
                    text.lines().any(|l| l == line),
                    "{}: no {line}",
                    format.name()
                );
            }
            for (f, table) in frames.iter().enumerate() {
                for s in &table.samples {
                    let label = format!(
                        "// K[{}]: frame {f}, sample {}: {:.1} nm",
                        f * n + s.index,
                        s.index,
                        s.wavelength_nm
                    );
                    assert!(text.contains(&label), "{}: no {label}", format.name());
                }
            }
        }
    }
}

#[test]
fn every_snippet_embeds_the_interleave_tile_of_the_json() {
    for m in [2, 4, 16] {
        let config = Config {
            method: Method::Spectral(Spectral {
                frames: m,
                ..Spectral::default()
            }),
            ..Config::spectral(4)
        };
        let frames = specgen::generate_frames(&config).unwrap();
        let json: serde_json::Value =
            serde_json::from_str(&emit_frames(&frames, Format::Json, EmitOptions::default()))
                .unwrap();
        let tile = &json["interleave"];
        let want: Vec<u64> = tile["offsets"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap())
            .collect();
        let (width, height) = (
            tile["width"].as_u64().unwrap(),
            tile["height"].as_u64().unwrap(),
        );
        assert_eq!(want.len() as u64, width * height);
        assert!(want.iter().all(|&o| o < m as u64));
        let options = EmitOptions {
            snippet: true,
            ..EmitOptions::default()
        };
        for format in [
            Format::Glsl,
            Format::Hlsl,
            Format::Msl,
            Format::Wgsl,
            Format::Rust,
            Format::Cpp,
        ] {
            let text = emit_frames(&frames, format, options);
            // The tile's rows: the lines after its declaration up to the one
            // that closes it, WGSL's each inside `array<u32, W>(…)`.
            let got: Vec<u64> = text
                .lines()
                .skip_while(|l| !l.contains("SPECGEN_TILE") || l.contains("SPECGEN_TILE_"))
                .skip(1)
                .take_while(|l| l.starts_with("    "))
                .flat_map(|l| {
                    l.trim()
                        .trim_start_matches(&format!("array<u32, {width}>("))
                        .split(", ")
                })
                .map(|v| v.trim_end_matches([',', ')']).parse().unwrap())
                .collect();
            assert!(
                got == want,
                "{format:?}, M = {m}: the tile is not the JSON's"
            );
        }
    }
}
