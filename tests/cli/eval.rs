//! `specgen eval`'s figures, pinned: the text report byte for byte (three
//! decimals) and every field of `--format json` to 5e-4, for single sets under
//! each of the options (`--phase`, `--scene training`, `--patch`, `--medium`).
//! A wrong observer, Lab conversion, medium or scene moves these numbers where
//! properties such as "mean ≤ p99 ≤ max" would still hold.
//!
//! After a deliberate change to the judging, rewrite the files with
//! `SPECGEN_BLESS=1 cargo test --test cli eval::` and review the diff.

use crate::common::{refused, specgen};
use serde_json::Value;
use specgen::Choice;
use std::path::PathBuf;

/// (golden file stem, flags after `eval`).
const CASES: [(&str, &str); 8] = [
    ("default", ""),
    ("n4-spectral-bk7", "-n 4 --method spectral --material N-BK7"),
    (
        "n4-spectral-bk7-phase-0.25",
        "-n 4 --method spectral --material N-BK7 --phase 0.25",
    ),
    ("n3-fraunhofer-phase-0", "-n 3 --phase 0"),
    (
        "n8-spectral-training",
        "-n 8 --method spectral --scene training",
    ),
    ("n6-gaussian-patch-16", "-n 6 -m gaussian --patch 16"),
    (
        "n6-spectral-fitted",
        "-n 6 --method spectral --basis fitted",
    ),
    (
        "n8-spectral-medium-sf11-line-d",
        "-n 8 --method spectral --medium N-SF11 --reference-line d",
    ),
];

fn golden(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/eval")
        .join(name)
}

fn eval(flags: &str, extra: &[&str]) -> String {
    let out = specgen()
        .arg("eval")
        .args(flags.split_whitespace())
        .args(extra)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "eval {flags}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// `got` has exactly `want`'s fields, strings and flags equal, numbers within 5e-4.
fn assert_json_close(got: &Value, want: &Value, at: &str) {
    match (got, want) {
        (Value::Number(g), Value::Number(w)) => {
            let (g, w) = (g.as_f64().unwrap(), w.as_f64().unwrap());
            assert!((g - w).abs() <= 5e-4, "{at}: {g} where {w} is pinned");
        }
        (Value::Object(g), Value::Object(w)) => {
            let keys = |o: &serde_json::Map<String, Value>| o.keys().cloned().collect::<Vec<_>>();
            assert_eq!(keys(g), keys(w), "{at}: fields");
            for (k, v) in w {
                assert_json_close(&g[k], v, &format!("{at}.{k}"));
            }
        }
        (Value::Array(g), Value::Array(w)) => {
            assert_eq!(g.len(), w.len(), "{at}: length");
            for (i, (g, w)) in g.iter().zip(w).enumerate() {
                assert_json_close(g, w, &format!("{at}[{i}]"));
            }
        }
        _ => assert_eq!(got, want, "{at}"),
    }
}

#[test]
fn reports_match_the_pinned_figures() {
    let bless = std::env::var_os("SPECGEN_BLESS").is_some();
    for (name, flags) in CASES {
        let text = eval(flags, &[]);
        let json = eval(flags, &["--format", "json"]);
        let (text_file, json_file) = (
            golden(&format!("{name}.txt")),
            golden(&format!("{name}.json")),
        );
        if bless {
            std::fs::write(&text_file, &text).unwrap();
            std::fs::write(&json_file, &json).unwrap();
        }
        let want_text = std::fs::read_to_string(&text_file).unwrap();
        assert_eq!(text, want_text, "specgen eval {flags}");
        let want: Value =
            serde_json::from_str(&std::fs::read_to_string(&json_file).unwrap()).unwrap();
        let got: Value = serde_json::from_str(&json).unwrap();
        assert_json_close(&got, &want, &format!("eval {flags} -f json"));

        // The text is the JSON rounded to three decimals, row by row.
        let rows = got["report"]["rows"].as_array().unwrap();
        // After the header, the colour space and the two heading lines.
        let lines: Vec<&str> = text.lines().skip(4).take(rows.len()).collect();
        assert_eq!(lines.len(), rows.len(), "{flags}");
        for (line, row) in lines.iter().zip(rows) {
            let words: Vec<&str> = line.split_whitespace().collect();
            assert_eq!(
                words[0].parse::<f64>().unwrap(),
                row["spread_px"].as_f64().unwrap()
            );
            let mut numbers = Vec::new();
            for side in ["config", "diagonal_best"] {
                for stat in ["mean", "p99", "max"] {
                    numbers.push(format!("{:.3}", row[side][stat].as_f64().unwrap()));
                }
            }
            assert_eq!(words[2..8], numbers[..], "{flags}: {line}");
            assert_eq!(words[8], row["diagonal_best_mode"], "{flags}: {line}");
        }
    }
}

#[test]
fn the_header_names_the_scene_the_medium_and_the_configuration() {
    let first = |flags: &str| eval(flags, &[]).lines().next().unwrap().to_string();
    // The training scene: CIE 224's 99 CES spectra and CIE 13.3's 14 TCS, five
    // patches each.
    assert_eq!(
        first("-n 8 --method spectral --scene training --medium water --patch 8"),
        "scene: training (565 patches of 8 px), medium: water, N = 8, method: spectral, \
         basis: mallett2019"
    );
}

#[test]
fn output_goes_to_the_file_and_nothing_to_stdout() {
    let dir = tempfile::tempdir().unwrap();
    for format in ["text", "json"] {
        let path = dir.path().join(format!("eval.{format}"));
        let out = specgen()
            .args(["eval", "-n", "5", "-m", "linear", "-f", format, "-o"])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(out.stdout.is_empty(), "eval -o printed to stdout");
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            eval("-n 5 -m linear", &["-f", format])
        );
    }
    let refused_path = dir.path().join("refused.txt");
    refused(
        &["eval", "--phase", "2", "-o", refused_path.to_str().unwrap()],
        "--phase",
    );
    assert!(!refused_path.exists(), "a refused eval created its output");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

/// Temporal sets are scored on their frame average; their figures are not
/// pinned here, only what must hold whatever the placement of the frames.
#[test]
fn frame_averages_keep_the_diagonal_comparison_and_say_how_many_frames() {
    let single: Value =
        serde_json::from_str(&eval("-n 4 --method spectral", &["-f", "json"])).unwrap();
    let four: Value =
        serde_json::from_str(&eval("-n 4 --method spectral --frames 4", &["-f", "json"])).unwrap();
    assert_eq!(four["config"]["frames"], 4);
    let (a, b) = (
        single["report"]["rows"].as_array().unwrap(),
        four["report"]["rows"].as_array().unwrap(),
    );
    assert_eq!(a.len(), 3);
    assert_eq!(b.len(), 3);
    for (one, many) in a.iter().zip(b) {
        assert_eq!(one["spread_px"], many["spread_px"]);
        // The diagonal method has a single set: its figures do not move.
        assert_eq!(one["diagonal_best"], many["diagonal_best"]);
        assert_eq!(one["diagonal_best_mode"], many["diagonal_best_mode"]);
        let c = &many["config"];
        let (mean, p99, max) = (
            c["mean"].as_f64().unwrap(),
            c["p99"].as_f64().unwrap(),
            c["max"].as_f64().unwrap(),
        );
        assert!(0.0 < mean && mean <= p99 && p99 <= max, "{c}");
        assert_ne!(one["config"], many["config"]);
    }
    for key in ["scene", "patches", "patch_px", "medium"] {
        assert_eq!(single["report"][key], four["report"][key], "{key}");
    }
    let text = eval("-n 4 --method spectral --frames 4", &[]);
    assert!(
        text.lines()
            .next()
            .unwrap()
            .ends_with("N = 4, method: spectral, basis: mallett2019, 4-frame average"),
        "{text}"
    );
}

/// The scoring window of the first row's sets.
fn row0_window(v: &Value) -> u64 {
    v["report"]["rows"][0]["taa"]["sets"]["window"]
        .as_u64()
        .unwrap()
}

fn json(flags: &str) -> Value {
    serde_json::from_str(&eval(flags, &["-f", "json"])).unwrap()
}

/// (mean, p99, max) of a stats object.
fn stats(v: &Value) -> [f64; 3] {
    ["mean", "p99", "max"].map(|k| v[k].as_f64().unwrap())
}

#[test]
fn taa_reports_the_engine_model_beside_the_box_average_and_the_single_table() {
    let flags = "-n 4 --method spectral --frames 4 --patch 4";
    let plain = json(flags);
    let taa = json(&format!("{flags} --taa"));
    let setup = &taa["report"]["taa"];
    assert_eq!(setup["alpha"], 0.1);
    assert_eq!(setup["rectify"], "variance");
    assert_eq!(setup["gamma"], 1.0);
    assert_eq!(setup["jitter"], false);
    assert_eq!(setup["ior_jitter"], 0.0);
    assert_eq!(setup["warmup"], 256);
    assert_eq!(row0_window(&taa), 16);
    // The tile the model judges by default is the one the output carries.
    assert_eq!(setup["interleave"], "lattice");
    assert_eq!(
        setup["interleave"],
        specgen::interleave::Pattern::DEFAULT.name()
    );
    let single = json("-n 4 --method spectral --patch 4 --taa");
    let jittered = json("-n 4 --method spectral --patch 4 --taa --ior-jitter 0.35");
    assert_eq!(jittered["report"]["taa"]["ior_jitter"], 0.35);
    let rows = taa["report"]["rows"].as_array().unwrap();
    for (i, row) in rows.iter().enumerate() {
        // The box average and everything else are those of plain eval.
        let mut without = row.clone();
        without.as_object_mut().unwrap().remove("taa");
        assert_eq!(without, plain["report"]["rows"][i]);
        for side in ["sets", "single", "filament"] {
            for what in ["error", "flicker"] {
                let [mean, p99, max] = stats(&row["taa"][side][what]);
                assert!(
                    0.0 < mean && mean <= p99 && p99 <= max,
                    "{side} {what}: {row}"
                );
            }
        }
        // The single table through the model is the single table's own run.
        let one = &single["report"]["rows"][i]["taa"];
        assert_eq!(row["taa"]["single"], one["sets"]);
        assert_eq!(one["sets"], one["single"]);
        // The baseline is that single table with Filament's IOR jitter.
        assert_eq!(
            row["taa"]["filament"],
            jittered["report"]["rows"][i]["taa"]["sets"]
        );
    }
    let text = eval(&format!("{flags} --taa"), &[]);
    let at = text
        .lines()
        .position(|l| l.starts_with("through an engine's TAA: alpha 0.1, variance clip (gamma 1)"))
        .expect(&text);
    let lines: Vec<&str> = text.lines().collect();
    for (k, row) in rows.iter().enumerate() {
        let words: Vec<String> = lines[at + 3 + k]
            .split_whitespace()
            .map(String::from)
            .collect();
        let spread = row["spread_px"].as_f64().unwrap();
        let mut want = vec![format!("{spread}"), "px".to_string()];
        for v in [
            &row["taa"]["sets"]["error"],
            &row["taa"]["single"]["error"],
            &row["taa"]["filament"]["error"],
            &row["config"],
        ] {
            want.extend(stats(v).map(|x| format!("{x:.3}")));
        }
        assert_eq!(words, want, "{text}");
    }
}

#[test]
fn taa_with_alpha_one_and_no_rectification_scores_each_frame() {
    // The model then shows the current frame: a single table scores as eval
    // scores it, with no flicker.
    let got = json("-n 6 --method spectral --patch 4 --taa --alpha 1 --rectify none");
    for row in got["report"]["rows"].as_array().unwrap() {
        let (taa, box_average) = (stats(&row["taa"]["sets"]["error"]), stats(&row["config"]));
        for k in 0..3 {
            assert!((taa[k] - box_average[k]).abs() < 1e-9, "{row}");
        }
        assert!(stats(&row["taa"]["sets"]["flicker"])[2] < 1e-9, "{row}");
    }
}

#[test]
fn taa_settings_are_refused_without_taa_or_out_of_range() {
    for flag in [
        &["--alpha", "0.5"][..],
        &["--rectify", "clamp"],
        &["--gamma", "2"],
        &["--jitter"],
        &["--ior-jitter", "0.35"],
        &["--interleave", "bayer"],
    ] {
        let mut args = vec!["eval"];
        args.extend(flag);
        refused(&args, "--taa");
    }
    for (args, flag) in [
        (&["--alpha", "0"][..], "--alpha"),
        (&["--alpha", "1.5"], "--alpha"),
        (&["--rectify", "box"], "--rectify"),
        (&["--gamma", "0"], "--gamma"),
        (&["--ior-jitter", "-0.1"], "--ior-jitter"),
        (&["--ior-jitter", "3"], "--ior-jitter"),
        (&["--interleave", "blue"], "--interleave"),
    ] {
        let mut all = vec!["eval", "--taa"];
        all.extend(args);
        refused(&all, flag);
    }
    refused(&["--taa"], "--taa");
}
