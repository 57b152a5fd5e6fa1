//! The real binary: bad input is refused with one line on stderr, status 2,
//! nothing on stdout and no output file touched; good input round-trips.

use crate::common::{refused, specgen};
use serde_json::Value;

#[test]
fn bad_sample_counts_are_refused() {
    for bad in [
        "2",
        "0",
        "-3",
        "1025",
        "abc",
        "4.5",
        "",
        "99999999999999999999",
    ] {
        refused(&["-n", bad], "--n");
    }
    refused(&["--samples", "2"], "--n");
    refused(&["-n"], "--n");
    refused(&["--mode", "fraunhofer", "-n", "5"], "--n");
    refused(&["-n", "8"], "--mode fraunhofer");
}

#[test]
fn unknown_names_list_what_is_allowed() {
    refused(
        &["--mode", "cubic"],
        "allowed: fraunhofer, gaussian, linear",
    );
    refused(&["-m", ""], "--mode");
    refused(&["--format", "yaml"], "allowed: text, glsl, cpp, json");
    refused(&["--dispersion", "sellmeier"], "allowed: cauchy, linear");
    refused(&["--cmf", "cie1800"], "--cmf");
    refused(&["--reference-line", "e"], "--reference-line");
    refused(&["--frobnicate"], "--frobnicate");
    refused(&["extra"], "extra");
    refused(&["--mode"], "--mode");
}

#[test]
fn bad_wavelengths_are_refused() {
    for bad in ["nan", "NaN", "inf", "-inf", "0", "-400", "abc", "1e999"] {
        refused(&["-m", "gaussian", "--min", bad], "--min");
        refused(&["-m", "linear", "--max", bad], "--max");
    }
    refused(
        &["-m", "gaussian", "--min", "600", "--max", "500"],
        "--min/--max",
    );
    refused(
        &["-m", "gaussian", "--min", "500", "--max", "500"],
        "--min/--max",
    );
    // The reference tool checks the range in every mode.
    refused(&["--min", "700", "--max", "400"], "--min/--max");
}

#[test]
fn lut_range_is_checked_outside_fraunhofer_only() {
    refused(&["--lut", "-m", "gaussian", "--min", "370"], "380-780");
    refused(&["--lut", "-m", "linear", "--max", "790"], "380-780");
    refused(
        &["--cmf", "cie1931-5nm", "-m", "linear", "--max", "790"],
        "380-780",
    );
    // Fraunhofer ignores the range, so a range beyond the table is fine there.
    specgen()
        .args(["--lut", "--min", "300", "--max", "800"])
        .assert()
        .success();
    // The last observer flag wins.
    specgen()
        .args(["--lut", "--analytic", "-m", "linear", "--max", "800"])
        .assert()
        .success();
    refused(
        &["--analytic", "--lut", "-m", "linear", "--max", "800"],
        "380-780",
    );
}

#[test]
fn output_file_is_untouched_on_error_and_written_on_success() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("k.glsl");
    let path_s = path.to_str().unwrap();

    refused(&["-n", "abc", "-o", path_s], "--n");
    assert!(!path.exists(), "a refused run created the file");

    std::fs::write(&path, "keep me").unwrap();
    refused(
        &["-m", "gaussian", "--min", "700", "-o", path_s],
        "--min/--max",
    );
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "keep me");

    let out = specgen()
        .args(["-f", "glsl", "-o", path_s])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(out.stdout.is_empty(), "--output leaves stdout empty");
    let stdout = specgen().args(["-f", "glsl"]).output().unwrap().stdout;
    assert_eq!(std::fs::read(&path).unwrap(), stdout);
    // Only the file itself is left in the directory: no temporary files.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn unwritable_output_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    refused(&["-o", dir.path().to_str().unwrap()], "--output");
    let missing = dir.path().join("no/such/dir/out.txt");
    refused(&["-o", missing.to_str().unwrap()], "--output");
    assert!(!missing.exists());
}

#[test]
fn help_and_version_succeed_on_stdout() {
    let out = specgen().arg("--help").output().unwrap();
    assert!(out.status.success());
    let help = String::from_utf8(out.stdout).unwrap();
    for flag in [
        "--n",
        "--samples",
        "--mode",
        "--min",
        "--max",
        "--dispersion",
        "--lut",
        "--analytic",
        "--no-correct",
        "--debug",
        "--format",
        "--output",
        "--version",
        "fraunhofer",
        "gaussian",
    ] {
        assert!(help.contains(flag), "--help does not mention {flag}");
    }
    let out = specgen().arg("--version").output().unwrap();
    assert!(out.status.success());
    assert!(
        String::from_utf8(out.stdout)
            .unwrap()
            .starts_with("specgen ")
    );
}

#[test]
fn json_carries_the_same_numbers_as_text() {
    let args = ["-n", "6", "-m", "gaussian", "--min", "400", "--max", "700"];
    let json: Value = serde_json::from_slice(
        &specgen()
            .args(args)
            .args(["-f", "json"])
            .output()
            .unwrap()
            .stdout,
    )
    .unwrap();
    let text = String::from_utf8(specgen().args(args).output().unwrap().stdout).unwrap();

    assert_eq!(json["config"]["samples"], 6);
    assert_eq!(json["config"]["mode"], "gaussian");
    assert_eq!(json["config"]["min_nm"], 400.0);
    assert_eq!(json["config"]["cmf"], "wyman");
    let samples = json["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 6);
    // Text prints rows of K_n (8 decimals); JSON's matrix is row-major too.
    let mut lines = text.lines();
    for (i, s) in samples.iter().enumerate() {
        assert_eq!(s["index"], i);
        let label = lines.next().unwrap();
        let nm = s["wavelength_nm"].as_f64().unwrap();
        assert_eq!(label, format!("K{i} ({nm:.1}nm):"));
        for r in 0..3 {
            let row: Vec<f64> = lines
                .next()
                .unwrap()
                .split_whitespace()
                .map(|v| v.parse().unwrap())
                .collect();
            assert_eq!(row.len(), 3);
            for c in 0..3 {
                let v = s["matrix"][r][c].as_f64().unwrap();
                assert!(
                    (v - row[c]).abs() <= 5e-9,
                    "K{i}[{r}][{c}]: {v} vs {}",
                    row[c]
                );
            }
        }
    }
    let offsets: Vec<f64> = lines
        .next()
        .unwrap()
        .strip_prefix("Offsets: ")
        .unwrap()
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(offsets.len(), 6);
    for (s, o) in samples.iter().zip(&offsets) {
        assert!((s["offset"].as_f64().unwrap() - o).abs() <= 5e-9);
    }
    // Σ W_n = (1, 1, 1), so Σ K_n is the product of the two published sRGB
    // matrices, which misses the identity by their rounding (about 1.9e-7).
    let srgb = specgen::ColourSpace::Srgb.matrices();
    let product = srgb.xyz_to_rgb * srgb.rgb_to_xyz;
    let sum = &json["sum"];
    for r in 0..3 {
        for c in 0..3 {
            let v = sum[r][c].as_f64().unwrap();
            assert!((v - product.0[r][c]).abs() < 1e-15, "sum[{r}][{c}] = {v}");
        }
    }
    for k in 0..3 {
        assert!((json["xyz_weight_sum"][k].as_f64().unwrap() - 1.0).abs() < 1e-15);
    }
    // Fraunhofer ignores the range, and JSON says so.
    let json: Value =
        serde_json::from_slice(&specgen().args(["-f", "json"]).output().unwrap().stdout).unwrap();
    assert!(json["config"]["min_nm"].is_null());
    assert_eq!(json["samples"][2]["offset"], 0.0);
}

#[test]
fn debug_prints_the_sums() {
    let out = specgen().args(["-d"]).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("// Debug Info:\n// Sum Wn: 1, 1, 1\nSum Kn:\n"),
        "{text}"
    );
    assert!(text.contains("K0 (486.1nm):"));
    let glsl = String::from_utf8(
        specgen()
            .args(["-d", "-f", "glsl"])
            .output()
            .unwrap()
            .stdout,
    )
    .unwrap();
    // In code formats the debug block is comments, so the output still compiles.
    let debug_lines: Vec<&str> = glsl
        .lines()
        .take_while(|l| !l.starts_with("const"))
        .collect();
    assert_eq!(debug_lines.len(), 6);
    assert!(debug_lines.iter().all(|l| l.starts_with("//")));
    let raw = String::from_utf8(specgen().args(["-d", "-c"]).output().unwrap().stdout).unwrap();
    assert!(!raw.contains("Sum Wn: 1, 1, 1"), "{raw}");
}

#[test]
fn repeated_flags_take_the_last_value_as_getopt_does() {
    let once = specgen().args(["-n", "3"]).output().unwrap().stdout;
    let twice = specgen()
        .args(["-n", "4", "-n", "3"])
        .output()
        .unwrap()
        .stdout;
    assert_eq!(once, twice);
    let joined = specgen()
        .args(["-n3", "--mode=fraunhofer"])
        .output()
        .unwrap()
        .stdout;
    assert_eq!(once, joined);
}

#[test]
fn spectral_flags_refuse_bad_values() {
    refused(&["--method", "exact"], "allowed: diagonal, spectral");
    refused(&["--material", "unobtainium"], "N-BK7");
    refused(&["--material", ""], "--material");
    refused(&["--basis", "smits"], "allowed: mallett2019, fitted");
    for bad in ["0", "-1", "1025", "abc", "1.5", "99999999999999999999"] {
        refused(&["--method", "spectral", "--frames", bad], "--frames");
    }
    refused(&["--frames", "2"], "--method spectral");
    // The spectral method's observer must cover 380-780 nm.
    refused(&["--method", "spectral", "--cmf", "cie2015-2"], "--cmf");
}

#[test]
fn a_flag_of_the_other_method_is_refused() {
    let spectral = "for --method spectral: the spectral method";
    for (args, start) in [
        (
            &["--method", "spectral", "--no-correct"][..],
            "invalid --no-correct",
        ),
        (
            &["--method", "spectral", "--mode", "gaussian"],
            "invalid --mode",
        ),
        (&["--method", "spectral", "--min", "400"], "invalid --min"),
        (&["--max", "700", "--method", "spectral"], "invalid --max"),
    ] {
        refused(args, &format!("{start} {spectral}"));
    }
    refused(
        &["--basis", "fitted"],
        "invalid --basis for --method diagonal: the diagonal method reads no colour as a spectrum (--basis applies to --method spectral only)",
    );
    refused(
        &["--method", "diagonal", "--frames", "1"],
        "invalid --frames for --method diagonal",
    );
    // In every command, and with nothing written to -o.
    let dir = tempfile::tempdir().unwrap();
    for (command, file) in [
        ("eval", "r.txt"),
        ("plot", "p.png"),
        ("preview", "v.png"),
        ("", "t.txt"),
    ] {
        let path = dir.path().join(file);
        std::fs::write(&path, "keep me").unwrap();
        let mut args: Vec<&str> = vec![
            command,
            "-o",
            path.to_str().unwrap(),
            "--method",
            "spectral",
            "-c",
        ];
        args.retain(|a| !a.is_empty());
        refused(&args, "invalid --no-correct for --method spectral");
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "keep me",
            "{command}"
        );
    }
    let out = dir.path().join("c.png");
    refused(
        &[
            "preview",
            "-o",
            out.to_str().unwrap(),
            "--compare",
            "-n 8 --method spectral -m linear",
        ],
        "invalid --compare: invalid --mode for --method spectral",
    );
    assert!(!out.exists());
}

#[test]
fn the_spectral_json_says_what_its_matrices_do() {
    let json = json_of(&["--method", "spectral", "-n", "5"]);
    assert_eq!(json["config"]["correct"], true);
    for key in ["mode", "min_nm", "max_nm"] {
        assert_eq!(json["config"][key], Value::Null, "{key}");
    }
    assert_eq!(json["config"]["basis"], "mallett2019");
    let json = json_of(&["-c", "-m", "linear", "-s", "400", "-e", "700"]);
    assert_eq!(json["config"]["correct"], false);
    assert_eq!(json["config"]["basis"], Value::Null);
}

#[test]
fn materials_are_case_insensitive_and_listed() {
    let upper = specgen()
        .args(["--material", "N-BK7", "-f", "json"])
        .output()
        .unwrap();
    let lower = specgen()
        .args(["--material", "n_bk7", "-f", "json"])
        .output()
        .unwrap();
    assert!(upper.status.success());
    assert_eq!(upper.stdout, lower.stdout);
    let list =
        String::from_utf8(specgen().arg("--list-materials").output().unwrap().stdout).unwrap();
    for line in [
        "N-BK7          1.51680  64.17",
        "N-SF11         1.78472  25.68",
        "fused-silica   1.45846  67.82",
    ] {
        assert!(list.contains(line), "{list}");
    }
    for name in ["N-SF10", "diamond", "sapphire", "water", "polycarbonate"] {
        assert!(list.contains(name), "{name} missing from {list}");
    }
}

fn json_of(args: &[&str]) -> Value {
    let out = specgen().args(args).args(["-f", "json"]).output().unwrap();
    assert!(out.status.success(), "{args:?}");
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn a_material_replaces_the_offset_model_and_says_so() {
    let offsets = |json: &Value| -> Vec<f64> {
        json["samples"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["offset"].as_f64().unwrap())
            .collect()
    };
    let plain = json_of(&[]);
    assert!(plain["config"]["material"].is_null());
    assert_eq!(plain["config"]["dispersion"], "cauchy");
    // SCHOTT's data sheet: n_d = 1.51680, V_d = 64.17 (helium d); at sodium D
    // (589.3 nm, F 486.1, C 656.3) the Sellmeier fit gives 1.51673 and 64.13.
    for (line, n, v) in [(None, 1.51673, 64.13), (Some("d"), 1.51680, 64.17)] {
        let mut args = vec!["--material", "N-BK7"];
        args.extend(line.map(|l| ["--reference-line", l]).into_iter().flatten());
        let json = json_of(&args);
        let m = &json["config"]["material"];
        assert_eq!(m["name"], "N-BK7", "{args:?}");
        assert!(m["source"].as_str().unwrap().starts_with("SCHOTT"), "{m}");
        let (index, abbe) = (
            m["reference_index"].as_f64().unwrap(),
            m["abbe"].as_f64().unwrap(),
        );
        assert!((index - n).abs() < 5e-6, "{args:?}: n = {index}");
        assert!((abbe - v).abs() < 5e-3, "{args:?}: V = {abbe}");
        // glTF's dispersion is 20/V_d at helium d whatever the reference line.
        let gltf = m["gltf_dispersion"].as_f64().unwrap();
        assert!((gltf - 20.0 / 64.17).abs() < 2e-5, "{args:?}: {gltf}");
        assert_eq!(
            gltf,
            specgen::Material::find("N-BK7")
                .ok()
                .unwrap()
                .gltf_dispersion()
        );
        assert!(
            json["config"]["dispersion"].is_null(),
            "the model is not used"
        );
        // Same wavelengths, other offsets: the glass's, zero at the reference line.
        let (with, without) = (offsets(&json), offsets(&plain));
        assert_eq!(with.len(), without.len());
        assert!(with[0] != without[0] && with[1] != without[1], "{with:?}");
        assert!(with[3] != without[3], "{with:?}");
        // The Fraunhofer lines F and C, 1 apart in the normalised offset.
        assert!((with[0] - with[3] - 1.0).abs() < 0.02, "{with:?}");
    }
    // The reference layouts end with the material line; glsl and cpp the same as a comment.
    let last = |format: &str| -> String {
        let out = specgen()
            .args(["--material", "N-BK7", "-f", format])
            .output()
            .unwrap();
        String::from_utf8(out.stdout)
            .unwrap()
            .lines()
            .last()
            .unwrap()
            .to_string()
    };
    let line = "Material: N-BK7 (n_D = 1.51673, V_D = 64.13, glTF dispersion = 20/V_d = 0.3117): \
                ior_n = 1.51673 + 0.008057 * offsets[n]";
    assert_eq!(last("text"), line);
    assert_eq!(last("glsl"), format!("// {line}"));
    assert_eq!(last("cpp"), format!("// {line}"));
}

#[test]
fn the_cie_2015_observers_weight_the_samples_with_their_tables() {
    // CIE 170-2:2015 XYZ functions (CVRL), rows at 400, 475, 550, 625 and 700 nm.
    let tables = [
        (
            "cie2015-2",
            [
                [0.02214302, 0.002452194, 0.109609],
                [0.129192, 0.1535066, 0.9991789],
                [0.4494206, 0.9890228, 0.003790291],
                [0.8135565, 0.3609245, 0.0],
                [0.01096778, 0.004195941, 0.0],
            ],
        ),
        (
            "cie2015-10",
            [
                [0.01879338, 0.002589775, 0.08508254],
                [0.1283167, 0.2312426, 1.010952],
                [0.537417, 0.99075, 0.002323578],
                [0.7603498, 0.3351794, 0.0],
                [0.009816228, 0.00377614, 0.0],
            ],
        ),
    ];
    let range = ["-n", "5", "-m", "linear", "-s", "400", "-e", "700", "--cmf"];
    for (cmf, rows) in tables {
        let mut args = range.to_vec();
        args.extend([cmf, "--no-correct"]);
        let raw = json_of(&args);
        assert_eq!(raw["config"]["cmf"], cmf);
        for (s, row) in raw["samples"].as_array().unwrap().iter().zip(rows) {
            for k in 0..3 {
                // Weight 75 nm: the spacing of the five samples.
                let w = s["xyz_weight"][k].as_f64().unwrap();
                assert!((w - 75.0 * row[k]).abs() < 1e-12, "{cmf} {s}");
            }
        }
        // Normalised, each component's weights sum to 1 and Σ K_n is as ever.
        let mut args = range.to_vec();
        args.push(cmf);
        let json = json_of(&args);
        let sum: Vec<f64> = (0..3)
            .map(|k| {
                json["samples"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|s| s["xyz_weight"][k].as_f64().unwrap())
                    .sum()
            })
            .collect();
        assert!(sum.iter().all(|s| (s - 1.0).abs() < 1e-12), "{sum:?}");
        assert_ne!(json["samples"], json_of(&range[..8])["samples"]);
    }
    // Their tables start at 390 nm.
    refused(
        &["-m", "linear", "-s", "385", "--cmf", "cie2015-2"],
        "390-830",
    );
}

#[test]
fn debug_with_frames_prints_each_frames_sums() {
    let args = ["-d", "--method", "spectral", "-n", "3", "--frames", "2"];
    let text = String::from_utf8(specgen().args(args).output().unwrap().stdout).unwrap();
    let blocks: Vec<&str> = text.split("Frame ").skip(1).collect();
    assert_eq!(blocks.len(), 2, "{text}");
    for (f, block) in blocks.iter().enumerate() {
        // The spectral bins integrate D65 under CIE 1931 from 380 to 780 nm:
        // Σ W_n is that white, (0.95042, 1, 1.08858).
        let head = format!("{f} of 2:\n// Debug Info:\n// Sum Wn: 0.95042, 1, 1.08858\nSum Kn:\n");
        assert!(block.starts_with(&head), "{block}");
        // Σ K_n of every frame is the identity (the sign of a rounded zero is noise).
        let rows: Vec<Vec<f64>> = block[head.len()..]
            .lines()
            .take(3)
            .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
            .collect();
        for (r, row) in rows.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                let want = if r == c { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-8, "{block}");
            }
        }
        assert!(
            block[head.len()..]
                .lines()
                .nth(3)
                .unwrap()
                .starts_with("K0 ("),
            "{block}"
        );
    }
    for format in ["wgsl", "glsl", "cpp", "hlsl", "msl", "rust"] {
        let out = specgen().args(args).args(["-f", format]).output().unwrap();
        let code = String::from_utf8(out.stdout).unwrap();
        let comments: Vec<&str> = code.lines().take_while(|l| l.starts_with("//")).collect();
        // Per frame: its name, then the six lines of the single-set block.
        assert!(comments.len() >= 14, "{format}: {code}");
        assert_eq!(comments[0], "// Frame 0 of 2:", "{format}");
        assert_eq!(comments[7], "// Frame 1 of 2:", "{format}");
        assert_eq!(comments[1], "// Debug Info:", "{format}");
        assert_eq!(comments[2], "// Sum Wn: 0.95042, 1, 1.08858", "{format}");
    }
}
#[test]
fn eval_refuses_bad_values_and_reports() {
    refused(&["eval", "--medium", "cheese"], "--medium");
    refused(
        &["eval", "--scene", "cornell"],
        "allowed: judging, training",
    );
    refused(&["eval", "--patch", "2"], "--patch");
    for bad in ["1", "-0.1", "nan", "x"] {
        refused(&["eval", "--phase", bad], "--phase");
    }
    refused(&["eval", "-f", "yaml"], "allowed: text, json");
    refused(&["eval", "-n", "8"], "--mode fraunhofer");
    refused(&["-n", "4", "eval"], "eval");
    let out = specgen()
        .args(["eval", "--method", "spectral", "-n", "4", "-f", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = json["report"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for (row, spread) in rows.iter().zip([2.0, 8.0, 32.0]) {
        assert_eq!(row["spread_px"], spread);
        let (c, d) = (&row["config"], &row["diagonal_best"]);
        for stat in [c, d] {
            let (mean, p99, max) = (
                stat["mean"].as_f64().unwrap(),
                stat["p99"].as_f64().unwrap(),
                stat["max"].as_f64().unwrap(),
            );
            assert!(0.0 < mean && mean <= p99 && p99 <= max, "{stat}");
        }
    }
    assert_eq!(json["config"]["method"], "spectral");
}

/// `specgen compare`'s JSON report.
fn compare_json(args: &[&str]) -> Value {
    let out = specgen()
        .arg("compare")
        .args(args)
        .args(["-f", "json"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?}: {stderr}");
    assert!(stderr.is_empty(), "{args:?}: {stderr}");
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn compare_reads_openexr_pfm_and_png_alike() {
    use crate::common::images::{exr, pfm, png};
    use png::{BitDepth, ColorType};
    let dir = tempfile::tempdir().unwrap();
    let at = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    // 4 x 2 pixels of 16-bit codes, the approximation a little off the truth.
    let truth: Vec<u16> = (0..24).map(|i| (i * 2731 + 97) as u16).collect();
    let approx: Vec<u16> = truth.iter().map(|&c| c.saturating_add(600)).collect();
    let floats = |codes: &[u16], f: &dyn Fn(f64) -> f64| -> Vec<[f32; 3]> {
        codes
            .chunks(3)
            .map(|p| [0, 1, 2].map(|i| f(f64::from(p[i]) / 65535.0) as f32))
            .collect()
    };
    let linear = |v: f64| v;
    for (name, codes) in [("truth", &truth), ("approx", &approx)] {
        let pixels = floats(codes, &linear);
        pfm(dir.path().join(format!("{name}.pfm")).as_path(), 4, &pixels);
        exr(
            dir.path().join(format!("{name}.exr")).as_path(),
            4,
            &pixels,
            None,
        );
        let path = dir.path().join(format!("{name}.png"));
        png(&path, (4, 2), ColorType::Rgb, BitDepth::Sixteen, codes);
    }
    let reference = compare_json(&[&at("truth.pfm"), &at("approx.pfm")]);
    let mean = reference["ciede2000"]["mean"].as_f64().unwrap();
    assert!(mean > 0.5, "{reference}");
    assert_eq!(
        (reference["counted"].as_u64(), reference["pixels"].as_u64()),
        (Some(8), Some(8))
    );
    assert_eq!(reference["counted_by"], "all");
    assert_eq!(reference["encoding"], "srgb");
    assert_eq!(reference["colour_space"]["name"], "srgb");
    for (truth, approx, encoding) in [
        ("truth.exr", "approx.exr", "srgb"),
        ("truth.png", "approx.png", "linear"),
        ("truth.png", "approx.exr", "linear"),
        ("truth.exr", "approx.pfm", "linear"),
    ] {
        let json = compare_json(&[&at(truth), &at(approx), "--encoding", encoding]);
        for key in ["mean", "p99", "max"] {
            let (got, want) = (
                json["ciede2000"][key].as_f64().unwrap(),
                reference["ciede2000"][key].as_f64().unwrap(),
            );
            // The float files hold f32 of what the PNG's codes give in f64.
            assert!(
                (got - want).abs() < 1e-5,
                "{truth} {approx} {key}: {got} {want}"
            );
        }
    }
    // The default encoding undoes the sRGB curve: a PNG read so against PFMs
    // holding the decoded values.
    let decode = specgen::judge::image::decode_srgb;
    pfm(
        dir.path().join("t.pfm").as_path(),
        4,
        &floats(&truth, &decode),
    );
    pfm(
        dir.path().join("a.pfm").as_path(),
        4,
        &floats(&approx, &decode),
    );
    let decoded = compare_json(&[&at("t.pfm"), &at("a.pfm")]);
    let srgb = compare_json(&[&at("truth.png"), &at("approx.png")]);
    assert_eq!(srgb["encoding"], "srgb");
    let (a, b) = (
        decoded["ciede2000"]["mean"].as_f64().unwrap(),
        srgb["ciede2000"]["mean"].as_f64().unwrap(),
    );
    assert!(
        (a - b).abs() < 1e-5 && (a - mean).abs() > 0.02,
        "{a} {b} {mean}"
    );
}

#[test]
fn compare_counts_by_mask_or_alpha_and_writes_the_heat_map() {
    use crate::common::images::{exr, pfm, png, png_size};
    use png::{BitDepth, ColorType};
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name);
    let at = |name: &str| path(name).to_str().unwrap().to_string();
    let truth: Vec<[f32; 3]> = (0..8).map(|i| [0.1 * i as f32, 0.5, 0.25]).collect();
    let approx: Vec<[f32; 3]> = truth.iter().map(|p| [p[0], p[1] * 1.1, p[2]]).collect();
    pfm(&path("truth.pfm"), 4, &truth);
    pfm(&path("approx.pfm"), 4, &approx);
    // Alpha 0 in the left column of the approximation.
    let alpha: Vec<f32> = (0..8).map(|i| if i % 4 == 0 { 0.0 } else { 1.0 }).collect();
    exr(&path("approx.exr"), 4, &approx, Some(&alpha));
    // A grey mask: the right column is 0; its alpha is not read.
    let mask: Vec<u16> = (0..8)
        .flat_map(|i| [if i % 4 == 3 { 0 } else { 200 }, 0])
        .collect();
    png(
        &path("mask.png"),
        (4, 2),
        ColorType::GrayscaleAlpha,
        BitDepth::Eight,
        &mask,
    );

    let all = compare_json(&[&at("truth.pfm"), &at("approx.pfm")]);
    let by_alpha = compare_json(&[&at("truth.pfm"), &at("approx.exr")]);
    assert_eq!(
        (by_alpha["counted"].as_u64(), &by_alpha["counted_by"]),
        (Some(6), &"alpha".into())
    );
    let masked = compare_json(&[
        &at("truth.pfm"),
        &at("approx.exr"),
        "--mask",
        &at("mask.png"),
    ]);
    assert_eq!(
        (masked["counted"].as_u64(), &masked["counted_by"]),
        (Some(6), &"mask".into())
    );
    assert_eq!(masked["mask"], at("mask.png"));
    // Each scores as the images cut down to the pixels it counts: alpha drops
    // the left column, the mask (which overrides alpha) the right one.
    let columns = |xs: std::ops::Range<usize>, name: &str| {
        for (image, pixels) in [("truth", &truth), ("approx", &approx)] {
            let kept: Vec<[f32; 3]> = pixels
                .chunks(4)
                .flat_map(|row| row[xs.clone()].to_vec())
                .collect();
            pfm(&path(&format!("{name}-{image}.pfm")), xs.len(), &kept);
        }
        compare_json(&[
            &at(&format!("{name}-truth.pfm")),
            &at(&format!("{name}-approx.pfm")),
        ])
    };
    assert_eq!(by_alpha["ciede2000"], columns(1..4, "right")["ciede2000"]);
    assert_eq!(masked["ciede2000"], columns(0..3, "left")["ciede2000"]);
    assert_ne!(masked["ciede2000"], all["ciede2000"]);

    // The heat map: one panel under its 22 px caption; the scores still on stdout.
    let out = specgen()
        .args([
            "compare",
            &at("truth.pfm"),
            &at("approx.exr"),
            "-o",
            &at("heat.png"),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    assert!(
        lines[0].ends_with("4x2 px, 6 counted (alpha above 0), colour space srgb"),
        "{text}"
    );
    let ciede = &by_alpha["ciede2000"];
    assert_eq!(
        lines[1],
        format!(
            "CIEDE2000 mean {:.6} p99 {:.6} max {:.6}",
            ciede["mean"].as_f64().unwrap(),
            ciede["p99"].as_f64().unwrap(),
            ciede["max"].as_f64().unwrap()
        )
    );
    let json = compare_json(&[&at("truth.pfm"), &at("approx.exr"), "-o", &at("heat.png")]);
    let scale = json["heat_map"]["scale"].as_f64().unwrap();
    assert_eq!(
        lines[2],
        format!("{}: the ΔE heat map, 0 to {scale}", at("heat.png"))
    );
    assert_eq!(png_size(&path("heat.png")), (4, 2 + 22));
    assert!(all["heat_map"].is_null());
}
