//! `specgen plot` and `specgen preview`: the renders agree with the scene and
//! with `specgen eval`, images come out for many configurations, and bad flags
//! are refused without touching the output.

use crate::common::{refused, specgen};
use serde_json::Value;
use specgen::Material;
use specgen::judge::Observer;
use specgen::judge::Stats;
use specgen::judge::eval::{self, EvalOptions};
use specgen::judge::experimental::Scene;
use specgen::judge::experimental::Truth;
use specgen::judge::image;
use specgen::judge::preview::{self, Picture, PreviewOptions, SceneKind};
use specgen::judge::{DEFAULT_PATCH_PX, SceneSet, medium_offsets};
use specgen::{Config, Diagonal, Method, Mode, ReferenceLine, Spectral, WavelengthRange, Xyz};
use std::path::Path;

fn bk7(line: ReferenceLine) -> Vec<f64> {
    medium_offsets(specgen::Material::find("N-BK7").unwrap(), &line.lines())
}

/// Configurations across both methods, N from 3 to 32 and temporal sequences
/// (the spectral ones with the diagonal method's observer).
fn configs() -> Vec<Config> {
    let d = Config::default();
    let spectral = |samples, frames| Config {
        samples,
        method: Method::Spectral(Spectral {
            frames,
            ..Spectral::default()
        }),
        cmf: Some(specgen::Cmf::Wyman),
        ..Config::default()
    };
    vec![
        d.clone(),
        Config {
            samples: 3,
            ..d.clone()
        },
        Config::diagonal(8, Mode::Gaussian),
        Config {
            samples: 32,
            method: Method::Diagonal(Diagonal {
                mode: Mode::Linear,
                range: WavelengthRange {
                    min_nm: 400.0,
                    max_nm: 700.0,
                },
                correct: true,
            }),
            ..d
        },
        spectral(3, 1),
        Config {
            material: Material::find("N-BK7").ok(),
            reference_line: ReferenceLine::HeliumD,
            ..spectral(12, 1)
        },
        spectral(6, 4),
        spectral(32, 3),
    ]
}

#[test]
fn without_spread_truth_and_approximation_are_the_input() {
    let observer = Observer::default();
    let pictures = [
        Picture::glass(240, 120, 0.0),
        Picture::eval(SceneSet::Judging, DEFAULT_PATCH_PX, 2, 0.0),
    ];
    for picture in &pictures {
        let input = preview::input(picture, &observer);
        let truth = preview::truth(picture, &observer, &bk7(ReferenceLine::SodiumD), &|_| {});
        // The truth is the scene's own colour, to the bit.
        for y in 0..picture.height {
            for x in 0..picture.width {
                let patch = &picture.palette[picture.patch_at(x, y)];
                assert_eq!(truth.at(x, y), observer.xyz(&patch.reflectance).0);
            }
        }
        assert_eq!(image::xyz_to_srgb8(&truth), image::to_srgb8(&input));
        for config in configs() {
            let frames = specgen::generate_frames(&config).unwrap();
            let approx = preview::approximation(picture, &observer, &frames, &|_| {});
            // Σ K_n = I to the precision of the sRGB matrices, so the colours are
            // the input's to that precision and the same on screen.
            for (a, i) in approx.pixels.iter().zip(&input.pixels) {
                for k in 0..3 {
                    assert!((a[k] - i[k]).abs() < 1e-6, "{config:?}: {a:?} vs {i:?}");
                }
            }
            assert_eq!(image::to_srgb8(&approx), image::to_srgb8(&input));
            let de = preview::delta_e(&truth, &approx, observer.white, &|_| {});
            assert!(de.iter().all(|&d| d < 1e-3), "{config:?}");
        }
    }
}

#[test]
fn the_eval_scene_scores_as_specgen_eval_does() {
    let observer = Observer::default();
    let scene = Scene::standard(SceneSet::Judging, DEFAULT_PATCH_PX);
    for config in configs() {
        let frames = specgen::generate_frames(&config).unwrap();
        let u = bk7(config.reference_line);
        let report = eval::report(&config, &EvalOptions::default()).unwrap();
        for row in &report.rows {
            let spread = row.spread_px;
            let picture = Picture::eval(SceneSet::Judging, DEFAULT_PATCH_PX, 1, spread);
            assert_eq!(picture.width, scene.width());
            let truth = preview::truth(&picture, &observer, &u, &|_| {});
            let approx = preview::approximation(&picture, &observer, &frames, &|_| {});
            let de = preview::delta_e(&truth, &approx, observer.white, &|_| {});
            // Pixel by pixel against eval's own integration and score.
            let reference = Truth::new(&scene, &observer, &u, spread);
            let reference_de = reference.delta_e(&scene, &frames);
            for x in 0..picture.width {
                let lab = Xyz(truth.at(x, 0)).to_lab(observer.white);
                let close = lab.0.iter().zip(reference.lab[x].0);
                for (got, want) in close {
                    assert!(
                        (got - want).abs() < 1e-9,
                        "{config:?} at {spread} px, pixel {x}"
                    );
                }
                assert!(
                    (de[x] - reference_de[x]).abs() < 1e-7,
                    "{config:?} at {spread} px, pixel {x}: {} vs {}",
                    de[x],
                    reference_de[x]
                );
            }
            let mean = Stats::of(&de).mean;
            assert!(
                (mean - row.config.mean).abs() < 1e-9 * row.config.mean.max(1.0),
                "{config:?} at {spread} px: {mean} vs {}",
                row.config.mean
            );
        }
    }
}

#[test]
fn compute_scores_each_configuration_against_its_own_truth() {
    let options = PreviewOptions {
        scene: SceneKind::Eval,
        size: (16, 16),
        spread_px: 8.0,
        ..PreviewOptions::default()
    };
    let configs = configs()[4..7].to_vec();
    let preview = preview::compute(&configs, &options, &|_| {}).unwrap();
    assert_eq!(preview.approximations.len(), configs.len());
    for (config, a) in configs.iter().zip(&preview.approximations) {
        let report = eval::report(config, &EvalOptions::default()).unwrap();
        let row = report.rows.iter().find(|r| r.spread_px == 8.0).unwrap();
        assert!((a.stats.mean - row.config.mean).abs() < 1e-9, "{config:?}");
    }
    let (width, _) = png_size(&preview.png().unwrap());
    let strip = Scene::standard(SceneSet::Judging, DEFAULT_PATCH_PX).width();
    assert_eq!(width, strip, "one column per pixel of the strip");
}

#[test]
fn bad_picture_options_are_typed_errors() {
    use specgen::PictureError;
    for spread in [-1.0, f64::NAN, f64::INFINITY, 1e6] {
        let options = PreviewOptions {
            spread_px: spread,
            ..PreviewOptions::default()
        };
        let e = preview::compute(&[Config::default()], &options, &|_| {}).unwrap_err();
        assert!(matches!(e, PictureError::Spread { .. }), "{e:?}");
    }
    for size in [(0, 100), (100, 15), (9000, 100)] {
        let options = PreviewOptions {
            size,
            ..PreviewOptions::default()
        };
        let e = preview::compute(&[Config::default()], &options, &|_| {}).unwrap_err();
        assert!(matches!(e, PictureError::Size { .. }), "{e:?}");
    }
    let bad = Config {
        method: Method::Spectral(Spectral {
            frames: 0,
            ..Spectral::default()
        }),
        ..Config::default()
    };
    let e = preview::compute(&[bad], &PreviewOptions::default(), &|_| {}).unwrap_err();
    assert!(matches!(e, PictureError::Config(_)), "{e:?}");
}

/// Width and height from a PNG's header, after checking its signature.
fn png_size(bytes: &[u8]) -> (usize, usize) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap()) as usize;
    (be(16), be(20))
}

/// The text elements of an SVG, in order.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .map(|t| {
            let body = &t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()];
            body.trim().replace("&apos;", "'")
        })
        .collect()
}

/// The configuration the command line builds from `flags`.
fn configs_by_flags(flags: &str) -> Config {
    let args = std::iter::once("specgen").chain(flags.split_whitespace());
    match specgen::cli::parse(args) {
        Ok(specgen::cli::Request::Table(table)) => table.config,
        other => panic!("{flags}: {other:?}"),
    }
}

fn describe(config: &Config) -> String {
    specgen::judge::describe(config)
}

#[test]
fn plot_shows_64_of_many_matrices_and_every_frames_samples() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("many.svg");
    let config = Config {
        method: Method::Spectral(Spectral {
            frames: 3,
            ..Spectral::default()
        }),
        ..Config::spectral(100)
    };
    succeeds(&[
        "plot",
        "-o",
        path.to_str().unwrap(),
        "-n",
        "100",
        "--method",
        "spectral",
        "--frames",
        "3",
    ]);
    let svg = std::fs::read_to_string(&path).unwrap();
    let labels = svg_texts(&svg);
    assert_eq!(
        labels[0],
        format!("specgen: {} (frame 1 of 3)", describe(&config))
    );
    assert!(
        labels.contains(&"K_n (linear sRGB, row = output channel), 64 of 100 shown".to_string())
    );
    assert!(labels.contains(&"other frames' samples".to_string()));
    // 64 matrices, evenly picked from K0 to K99, with frame 0's wavelengths.
    let frames = specgen::generate_frames(&config).unwrap();
    let shown: Vec<&String> = labels
        .iter()
        .filter(|l| l.starts_with('K') && l.contains(" · "))
        .collect();
    assert_eq!(shown.len(), 64);
    for (i, label) in shown.iter().enumerate() {
        let s = &frames[0].samples[i * 99 / 63];
        assert_eq!(**label, format!("K{} · {:.1} nm", s.index, s.wavelength_nm));
    }
    // Frame 0's samples as large dots, the other frames' as small ones.
    let dots = |r: &str| svg.matches(&format!("r=\"{r}\"")).count();
    assert!(dots("5") >= 100 && dots("5") <= 101, "{}", dots("5"));
    assert!(dots("2") >= 200 && dots("2") <= 201, "{}", dots("2"));
}

#[test]
fn preview_panels_come_in_order_truth_approximation_error() {
    let configs = [configs()[2].clone(), configs()[4].clone()];
    let options = PreviewOptions {
        size: (40, 20),
        spread_px: 6.0,
        ..PreviewOptions::default()
    };
    let preview = preview::compute(&configs, &options, &|_| {}).unwrap();
    let panels = preview.panels();
    assert_eq!(panels.len(), 5);
    assert!(
        panels[0].caption.starts_with("Spectral truth"),
        "{}",
        panels[0].caption
    );
    assert_eq!(panels[0].pixels, preview.truth);
    for (i, a) in preview.approximations.iter().enumerate() {
        let (picture, error) = (&panels[1 + 2 * i], &panels[2 + 2 * i]);
        assert!(
            picture
                .caption
                .starts_with(&format!("Approximation {}: ", i + 1))
        );
        assert!(
            picture.caption.ends_with(&describe(&a.config)),
            "{}",
            picture.caption
        );
        assert_eq!(picture.pixels, a.pixels);
        assert_eq!(
            error.caption,
            format!(
                "CIEDE2000 {}, truth vs approximation: mean {:.3}, p99 {:.3}, max {:.3}",
                i + 1,
                a.stats.mean,
                a.stats.p99,
                a.stats.max
            )
        );
        let scale = error.scale.unwrap();
        assert_eq!(error.pixels, image::heat_map(&a.delta_e, scale));
        assert_eq!(picture.scale, None);
    }
    assert_eq!(preview.approximations[0].config, configs[0]);
    assert_eq!(preview.approximations[1].config, configs[1]);
    // In the PNG each panel sits under its 22 px caption strip, in that order.
    let png = preview.png().unwrap();
    let mut reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (40, 5 * (20 + 22)));
    for (i, panel) in panels.iter().enumerate() {
        let top = i * (20 + 22) + 22;
        let rows = &buf[top * 40 * 3..(top + 20) * 40 * 3];
        let want: Vec<u8> = panel.pixels.iter().flatten().copied().collect();
        assert_eq!(rows, &want[..], "panel {i}");
    }
}

#[test]
fn preview_through_another_medium_reports_what_eval_reports() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("strip.png");
    let flags = [
        "-n",
        "8",
        "--method",
        "spectral",
        "--reference-line",
        "d",
        "--medium",
        "N-SF11",
    ];
    let mut eval_args = vec!["eval", "--format", "json"];
    eval_args.extend(flags);
    let report: Value = serde_json::from_str(&succeeds(&eval_args)).unwrap();
    assert_eq!(report["report"]["medium"], "N-SF11");
    let row = &report["report"]["rows"][1];
    assert_eq!(row["spread_px"], 8.0);
    let mut args = vec![
        "preview",
        "--scene",
        "eval",
        "--size",
        "16x16",
        "--spread",
        "8",
        "-o",
        path.to_str().unwrap(),
    ];
    args.extend(flags);
    let stdout = succeeds(&args);
    assert!(
        stdout.lines().next().unwrap().ends_with("through N-SF11"),
        "{stdout}"
    );
    assert_eq!(
        reported_mean(&stdout),
        format!("{:.6}", row["config"]["mean"].as_f64().unwrap())
    );
    // Another glass moves the figure: N-BK7's is not N-SF11's.
    let mut bk7 = args.clone();
    bk7.truncate(bk7.len() - 2);
    assert_ne!(reported_mean(&succeeds(&bk7)), reported_mean(&stdout));
}

/// Run the binary, expecting success; its stdout.
fn succeeds(args: &[&str]) -> String {
    let out = specgen().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The generation flags of [`configs`], as the command line spells them.
const FLAG_SETS: [&str; 9] = [
    "",
    "-n 3",
    "-n 8 -m gaussian",
    "-n 32 -m linear -s 400 -e 700",
    "-n 3 --method spectral",
    "-n 12 --method spectral --material N-BK7 --reference-line d",
    "-n 6 --method spectral --frames 4",
    "-n 32 --method spectral --frames 3",
    "-n 5 -m gaussian --lut -p linear --no-correct",
];

#[test]
fn plot_writes_png_and_svg_for_many_configurations() {
    let dir = tempfile::tempdir().unwrap();
    for (i, flags) in FLAG_SETS.iter().enumerate() {
        for ext in ["png", "SVG"] {
            let path = dir.path().join(format!("plot{i}.{ext}"));
            let mut args: Vec<&str> = vec!["plot", "-o", path.to_str().unwrap()];
            args.extend(flags.split_whitespace());
            if ext == "png" {
                args.extend(["--size", "640x480"]);
            }
            assert_eq!(succeeds(&args), "", "{args:?}: plot prints nothing");
            let bytes = std::fs::read(&path).unwrap();
            if ext == "png" {
                assert_eq!(png_size(&bytes), (640, 480), "{args:?}");
            } else {
                let text = String::from_utf8(bytes).unwrap();
                assert!(text.starts_with("<svg"), "{args:?}");
                // Text is kept as text: the titles and the labels are searchable.
                assert!(text.contains("wavelength (nm)"), "{args:?}");
                let config = configs_by_flags(flags);
                let labels = svg_texts(&text);
                let title = match config.method.frames() {
                    1 => format!("specgen: {}", describe(&config)),
                    m => format!("specgen: {} (frame 1 of {m})", describe(&config)),
                };
                assert_eq!(labels[0], title, "{args:?}");
                let table = &specgen::generate_frames(&config).unwrap()[0];
                for s in &table.samples {
                    let label = format!("K{} · {:.1} nm", s.index, s.wavelength_nm);
                    assert!(labels.contains(&label), "{args:?}: no {label}");
                }
            }
        }
    }
    // Nothing but the images: no temporary files left behind.
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        2 * FLAG_SETS.len()
    );
}

#[test]
fn preview_writes_pictures_for_many_configurations() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("preview.png");
    let path_s = path.to_str().unwrap();
    for flags in FLAG_SETS {
        let mut args = vec!["preview", "-o", path_s, "--size", "96x48", "--spread", "12"];
        args.extend(flags.split_whitespace());
        let stdout = succeeds(&args);
        assert_eq!(stdout.lines().count(), 2, "{args:?}: {stdout}");
        assert!(stdout.contains("CIEDE2000 mean"), "{args:?}: {stdout}");
        let (w, h) = png_size(&std::fs::read(&path).unwrap());
        assert_eq!(w, 96, "{args:?}");
        // Three panels, each under a caption strip of max(22, width / 40) px.
        assert_eq!(h, 3 * (48 + 22), "{args:?}");
    }
    let stdout = succeeds(&[
        "preview",
        "-o",
        path_s,
        "--size",
        "64x32",
        "--compare",
        "-n 8 --method spectral --material 'fused quartz'",
    ]);
    assert_eq!(stdout.lines().count(), 3, "{stdout}");
    assert!(stdout.contains("offsets of fused-silica"), "{stdout}");
    let (_, h) = png_size(&std::fs::read(&path).unwrap());
    assert_eq!(h, 5 * (32 + 22), "five panels");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

/// The mean CIEDE2000 of the first configuration in a preview's summary.
fn reported_mean(stdout: &str) -> String {
    let line = stdout.lines().find(|l| l.contains("CIEDE2000")).unwrap();
    line.split_whitespace()
        .skip_while(|w| *w != "mean")
        .nth(1)
        .unwrap()
        .to_string()
}

#[test]
fn preview_of_the_eval_scene_reports_what_eval_reports() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("strip.png");
    for flags in ["", "-n 8 --method spectral --frames 2", "-n 5 -m gaussian"] {
        let mut eval_args = vec!["eval", "--format", "json"];
        eval_args.extend(flags.split_whitespace());
        let report: Value = serde_json::from_str(&succeeds(&eval_args)).unwrap();
        for row in report["report"]["rows"].as_array().unwrap() {
            let spread = row["spread_px"].as_f64().unwrap().to_string();
            let mut args = vec![
                "preview",
                "--scene",
                "eval",
                "--size",
                "16x16",
                "--spread",
                &spread,
                "-o",
                path.to_str().unwrap(),
            ];
            args.extend(flags.split_whitespace());
            let stdout = succeeds(&args);
            let expected = format!("{:.6}", row["config"]["mean"].as_f64().unwrap());
            assert_eq!(reported_mean(&stdout), expected, "{args:?}");
        }
    }
}

fn untouched(dir: &Path, path: &Path) {
    assert_eq!(std::fs::read(path).unwrap(), b"keep me");
    assert_eq!(
        std::fs::read_dir(dir).unwrap().count(),
        1,
        "a file was left"
    );
}

#[test]
fn bad_flags_are_refused_and_leave_the_output_alone() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.png");
    let out = path.to_str().unwrap();
    std::fs::write(&path, "keep me").unwrap();
    for cmd in ["plot", "preview"] {
        for size in [
            "0x100", "100x15", "9000x100", "abc", "100x", "x100", "-5x100",
        ] {
            refused(&[cmd, "-o", out, "--size", size], "--size");
        }
        refused(&[cmd, "-o", out, "-n", "2"], "--n");
        refused(&[cmd, "-o", out, "--frames", "2"], "--frames");
        refused(&[cmd, "-o", out, "--bogus"], "--bogus");
        refused(&[cmd], "--output");
        refused(&[cmd, "-o", dir.path().to_str().unwrap()], "--output");
        let missing = dir.path().join("no/such/dir/out.png");
        refused(&[cmd, "-o", missing.to_str().unwrap()], "--output");
        untouched(dir.path(), &path);
    }
    for spread in ["-1", "NaN", "inf", "-inf", "abc", "5000", ""] {
        refused(&["preview", "-o", out, "--spread", spread], "--spread");
    }
    refused(&["preview", "-o", out, "--scene", "moon"], "--scene");
    refused(&["preview", "-o", out, "--medium", "air"], "--medium");
    refused(&["preview", "-o", out, "--compare", "-n 2"], "--compare");
    refused(
        &["preview", "-o", out, "--compare", "-n 4 --frames 2"],
        "--compare",
    );
    refused(&["preview", "-o", out, "--compare", "--bogus"], "--compare");
    refused(
        &["preview", "-o", out, "--compare", "-n 'open"],
        "--compare",
    );
    untouched(dir.path(), &path);
    for bad in ["out.jpg", "out", "out.svg.txt"] {
        let p = dir.path().join(bad);
        refused(&["plot", "-o", p.to_str().unwrap()], "--output");
        assert!(!p.exists());
    }
    for bad in ["out.svg", "out.jpg"] {
        let p = dir.path().join(bad);
        refused(&["preview", "-o", p.to_str().unwrap()], "--output");
        assert!(!p.exists());
    }
    untouched(dir.path(), &path);
}

#[test]
fn captions_are_drawn_with_the_embedded_font() {
    // No system font is consulted, so text must appear on a machine without any.
    let blank = preview::Panel {
        caption: String::new(),
        pixels: vec![[0, 0, 0]; 200 * 16].into(),
        scale: None,
    };
    let titled = preview::Panel {
        caption: "Spectral truth: λ 380-780 nm, ΔE".into(),
        ..blank.clone()
    };
    let dark_in_caption = |panel: &preview::Panel| {
        let png = preview::compose_png(200, 16, std::slice::from_ref(panel)).unwrap();
        let mut reader = png::Decoder::new(std::io::Cursor::new(png))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        let caption_rows = info.height as usize - 16;
        buf[..caption_rows * 200 * 3]
            .chunks(3)
            .filter(|p| p.iter().all(|&c| c < 128))
            .count()
    };
    assert_eq!(dark_in_caption(&blank), 0);
    assert!(dark_in_caption(&titled) > 50, "no text was drawn");
}

#[test]
fn compare_of_previews_truth_and_approximation_reports_previews_mean() {
    // The preview's two renders written to files (the truth as the working
    // space's linear RGB, PFM; the approximation OpenEXR, both f32) and scored
    // by `specgen compare`: the same mean as `specgen preview` prints.
    let dir = tempfile::tempdir().unwrap();
    let (picture_path, truth_path, approx_path) = (
        dir.path().join("preview.png"),
        dir.path().join("truth.pfm"),
        dir.path().join("approx.exr"),
    );
    let s = |p: &Path| p.to_str().unwrap().to_string();
    for flags in ["", "-n 8 --method spectral --colour-space rec2020"] {
        let mut args = vec!["preview", "--size", "48x16", "--spread", "12"];
        let picture = s(&picture_path);
        args.extend(["-o", &picture]);
        args.extend(flags.split_whitespace());
        let reported: f64 = reported_mean(&succeeds(&args)).parse().unwrap();

        let config = configs_by_flags(flags);
        let picture = Picture::of_kind(SceneKind::Glass, (48, 16), 12.0).unwrap();
        let observer = Observer::default();
        let u = bk7(config.reference_line);
        let truth = preview::truth(&picture, &observer, &u, &|_| {});
        let frames = specgen::generate_frames(&config).unwrap();
        let approx = preview::approximation(&picture, &observer, &frames, &|_| {});
        let to_rgb = config.colour_space.matrices().xyz_to_rgb;
        let f32s = |pixels: &[[f64; 3]]| -> Vec<[f32; 3]> {
            pixels.iter().map(|p| p.map(|v| v as f32)).collect()
        };
        let truth_rgb: Vec<[f64; 3]> = truth.pixels.iter().map(|&p| to_rgb.apply(p)).collect();
        crate::common::images::pfm(&truth_path, 48, &f32s(&truth_rgb));
        crate::common::images::exr(&approx_path, 48, &f32s(&approx.pixels), None);

        let space = config.colour_space.name();
        let json = succeeds(&[
            "compare",
            &s(&truth_path),
            &s(&approx_path),
            "--colour-space",
            space,
            "-f",
            "json",
        ]);
        let json: Value = serde_json::from_str(&json).unwrap();
        assert_eq!(json["counted"], 48 * 16);
        let mean = json["ciede2000"]["mean"].as_f64().unwrap();
        // The preview prints 6 decimals; the files hold f32 samples.
        assert!(
            (mean - reported).abs() <= 0.5e-6 + 2e-6,
            "{flags:?}: compare {mean}, preview {reported}"
        );
        // Against the preview's own full-precision figures.
        let options = PreviewOptions {
            size: (48, 16),
            spread_px: 12.0,
            ..PreviewOptions::default()
        };
        let exact = preview::compute(std::slice::from_ref(&config), &options, &|_| {}).unwrap();
        let stats = exact.approximations[0].stats;
        for (key, want) in [("mean", stats.mean), ("p99", stats.p99), ("max", stats.max)] {
            let got = json["ciede2000"][key].as_f64().unwrap();
            assert!(
                (got - want).abs() <= 2e-6 * want.max(1.0),
                "{flags:?} {key}: compare {got}, preview {want}"
            );
        }
    }
}
