//! The `specgen` JavaScript package (packages/specgen/, built by
//! `cargo xtask js`) in Node: `generate(options)` is, structurally and
//! number for number, the object `specgen -f json` prints for the same
//! flags; `emit(options, format)` is byte for byte what `specgen -f FORMAT`
//! prints; a refusal throws an Error whose message is the binary's line.
//! The judging helpers (`deltaE2000`, `patches`, the `specgen/judge` entry)
//! are the library's, to f32. The default entry's WebAssembly carries neither
//! clap nor the judge and stays within its size.
//!
//! The settings are ordinary ones (N up to 32, up to 16 frames). Tables from
//! a tabulated observer must be identical; those from the analytic observer
//! (exp() in libm, which the WebAssembly and native builds round differently
//! in the last bit) within 1e-15 relative. For very large tables the two
//! builds can also differ in a last digit elsewhere, which this test would
//! report.
//!
//! Needs Node >= 18 and the package's tools (the wasm32 target and
//! wasm-bindgen-cli at Cargo.lock's version): with `CI` set a missing one
//! fails the test, otherwise the test says what is missing and passes
//! without running.

use serde_json::{Value, json};
use specgen::judge::Observer;
use specgen::judge::SceneSet;
use std::io::Write;
use std::process::{Command, Stdio};
use xtask::packages;
use xtask::site::Tools;

/// How far a number a of a table built with the analytic observer may be
/// from the native binary's b: |a - b| <= this · max(1, |a|, |b|).
const ANALYTIC_TOLERANCE: f64 = 1e-15;

/// `node`'s major version, if it runs.
fn node_major() -> Option<u32> {
    let out = Command::new("node").arg("--version").output().ok()?;
    let text = String::from_utf8(out.stdout).ok()?;
    text.trim()
        .strip_prefix('v')?
        .split('.')
        .next()?
        .parse()
        .ok()
}

/// The package is built and Node can run it; `false` (after saying why) when
/// a tool is missing outside CI.
fn ready() -> bool {
    let why = match node_major() {
        None => "Node.js (node on the PATH)".to_string(),
        Some(v) if v < 18 => format!("Node.js >= 18, found {v}"),
        Some(_) => match packages::build_js(Tools::Require) {
            Ok(_) => return true,
            Err(e) => e.to_string(),
        },
    };
    assert!(
        std::env::var_os("CI").is_none(),
        "the JavaScript package test needs {why}"
    );
    eprintln!("SKIPPED: the JavaScript package test needs {why}");
    false
}

/// `--KEY VALUE` for each option (a `true` switch as `--KEY`).
fn flags(options: &Value) -> Vec<String> {
    let mut args = Vec::new();
    for (key, value) in options.as_object().expect("options are an object") {
        args.push(format!("--{key}"));
        match value {
            Value::Bool(true) => {}
            Value::String(s) => args.push(s.clone()),
            other => args.push(other.to_string()),
        }
    }
    args
}

/// A case for tests/js/package.mjs: what the binary does with these flags.
fn case(options: Value, format: Option<&str>) -> Value {
    let mut args = flags(&options);
    args.extend(["--format".into(), format.unwrap_or("json").into()]);
    let out = xtask::binary::command().args(&args).output().unwrap();
    let mut c = json!({ "options": options, "args": args });
    if let Some(f) = format {
        c["format"] = f.into();
    }
    if out.status.success() {
        c["stdout"] = String::from_utf8(out.stdout).unwrap().into();
    } else {
        assert_eq!(out.status.code(), Some(2), "specgen {args:?}");
        let stderr = String::from_utf8(out.stderr).unwrap();
        c["refusal"] = stderr
            .trim_end()
            .strip_prefix("specgen: ")
            .unwrap_or_else(|| panic!("{stderr}"))
            .into();
    }
    c
}

#[test]
fn generate_and_emit_are_the_command_lines() {
    if !ready() {
        return;
    }
    // Exact wherever the observer is a table. The analytic observer (--cmf
    // wyman, the diagonal method's default) calls exp(), which the
    // WebAssembly build's libm and the native one can round differently in
    // the last bit: its tables are held to ANALYTIC_TOLERANCE.
    let generated = [
        (json!({}), ANALYTIC_TOLERANCE),
        (json!({ "n": 3 }), ANALYTIC_TOLERANCE),
        (
            json!({ "n": 6, "mode": "gaussian", "min": 420, "max": 680 }),
            ANALYTIC_TOLERANCE,
        ),
        (json!({ "n": 4, "lut": true }), 0.0),
        (
            json!({ "n": 6, "mode": "linear", "dispersion": "linear", "lut": true }),
            0.0,
        ),
        (
            json!({ "n": 8, "method": "spectral", "material": "N-BK7", "frames": 16 }),
            0.0,
        ),
        (json!({ "n": 4, "method": "spectral" }), 0.0),
        (
            json!({ "n": 16, "method": "spectral", "material": "N-SF11" }),
            0.0,
        ),
        (
            json!({ "n": 32, "method": "spectral", "cmf": "cie1964" }),
            0.0,
        ),
        (
            json!({ "n": 4, "method": "spectral", "material": "diamond", "frames": 4 }),
            0.0,
        ),
        // Refusals: a setting the method does not read, a bad number, an unknown flag.
        (json!({ "method": "spectral", "mode": "gaussian" }), 0.0),
        (json!({ "n": 0 }), 0.0),
        (json!({ "n": "many" }), 0.0),
        (json!({ "colour": "red" }), 0.0),
    ];
    let emitted = [
        (json!({ "n": 4 }), "glsl"),
        (
            json!({ "n": 8, "method": "spectral", "snippet": true }),
            "wgsl",
        ),
        (json!({ "n": 4, "method": "spectral", "frames": 2 }), "hlsl"),
        (json!({ "n": 3 }), "text"),
        (json!({ "n": 4, "method": "spectral" }), "msl"),
        (json!({ "n": 4 }), "jpeg"),
    ];
    let cases: Vec<Value> = generated
        .into_iter()
        .map(|(o, tolerance)| {
            let mut c = case(o, None);
            c["tolerance"] = tolerance.into();
            c
        })
        .chain(emitted.into_iter().map(|(o, f)| case(o, Some(f))))
        .collect();
    let refusals = cases.iter().filter(|c| c.get("refusal").is_some()).count();
    assert_eq!(
        refusals, 5,
        "the refusal cases must be refused by the binary"
    );

    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/js/package.mjs");
    let mut node = Command::new("node")
        .arg(script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let input = serde_json::to_vec(&cases).unwrap();
    node.stdin.take().unwrap().write_all(&input).unwrap();
    let out = node.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "node {script}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let results: Vec<Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(results.len(), cases.len());
    let failures: Vec<String> = cases
        .iter()
        .zip(&results)
        .filter(|(_, r)| r["ok"] != true)
        .map(|(c, r)| format!("specgen {}: {}", c["args"], r["why"]))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// `deltaE2000` is the library's CIEDE2000 of linear sRGB against the default
/// observer's white, and `patches` the judging strip's colours, to f32.
#[test]
fn judging_helpers_are_the_librarys() {
    use specgen::judge::ciede2000;
    use specgen::judge::preview::{Picture, input};
    use specgen::{ColourSpace, Xyz};
    if !ready() {
        return;
    }
    let truth = [
        0.5, 0.5, 0.5, 1.0, 0.2, 0.1, 0.05, 1.0, 0.9, 0.02, 0.4, 1.0, 0.0, 0.0, 0.0, 1.0,
    ];
    let approx = [
        0.5, 0.5, 0.5, 0.0, 0.21, 0.1, 0.05, 1.0, 0.7, 0.1, 0.5, 1.0, 0.01, 0.0, 0.02, 1.0,
    ];
    let mut node = Command::new("node")
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../tests/js/judge.mjs"
        ))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let input_json = json!({ "truth": truth, "approx": approx }).to_string();
    node.stdin
        .take()
        .unwrap()
        .write_all(input_json.as_bytes())
        .unwrap();
    let out = node.wait_with_output().unwrap();
    assert!(out.status.success());
    let got: Value = serde_json::from_slice(&out.stdout).unwrap();

    let observer = Observer::default();
    let to_xyz = ColourSpace::Srgb.matrices().rgb_to_xyz;
    let lab_of = |p: &[f64]| Xyz(to_xyz.apply([p[0], p[1], p[2]])).to_lab(observer.white);
    let expected: Vec<f64> = truth
        .chunks(4)
        .zip(approx.chunks(4))
        .map(|(t, a)| {
            // The package takes f32 pixels.
            let f = |p: &[f64]| p.iter().map(|&v| f64::from(v as f32)).collect::<Vec<_>>();
            ciede2000(lab_of(&f(t)), lab_of(&f(a)))
        })
        .collect();
    let de = got["deltaE"].as_array().unwrap();
    assert_eq!(de.len(), expected.len());
    assert_eq!(de[0].as_f64(), Some(0.0), "identical colours, alpha apart");
    for (g, e) in de.iter().zip(&expected) {
        let g = g.as_f64().unwrap();
        assert!((g - e).abs() <= 1e-5 * e.max(1.0), "{g} vs {e}");
    }
    assert!(expected[2] > 5.0, "a pair far apart must score far apart");

    let strip = input(&Picture::eval(SceneSet::Judging, 1, 1, 0.0), &observer);
    let patches = got["patches"].as_array().unwrap();
    assert_eq!(patches.len(), 3 * strip.pixels.len());
    for (g, e) in patches.iter().zip(strip.pixels.iter().flatten()) {
        // As f32: serde_json's default float parsing may miss the double by an ulp.
        assert_eq!(g.as_f64().unwrap() as f32, *e as f32);
    }
}

/// The most the default entry's WebAssembly may weigh gzipped (level 9):
/// what a page that only wants a table downloads. Measured 211,829 bytes
/// with `gzip -9`, 213,063 with flate2's level 9 (docs/engines.md).
const DEFAULT_ENTRY_GZIP_BYTES: usize = 250_000;

/// The default entry is the tables alone: its module binds no judging
/// helper, its WebAssembly holds no code of clap, palette or the judge (whose
/// source paths a panic message would name), and it stays within
/// [`DEFAULT_ENTRY_GZIP_BYTES`]; the `specgen/judge` module has the helpers.
#[test]
fn the_default_entry_carries_the_tables_alone() {
    if !ready() {
        return;
    }
    let wasm_dir = packages::dir().join("specgen").join("wasm");
    let read = |name: &str| std::fs::read(wasm_dir.join(name)).unwrap();
    let wasm = read("specgen_js_bg.wasm");
    let gzipped = xtask::site::gzipped_len(&wasm);
    assert!(
        gzipped <= DEFAULT_ENTRY_GZIP_BYTES,
        "the default entry's wasm is {gzipped} bytes gzipped ({} raw), over {DEFAULT_ENTRY_GZIP_BYTES}",
        wasm.len()
    );
    let contains =
        |bytes: &[u8], what: &str| bytes.windows(what.len()).any(|w| w == what.as_bytes());
    for foreign in ["clap_builder", "palette", "src/judge/"] {
        assert!(
            !contains(&wasm, foreign),
            "the default entry's wasm holds {foreign}"
        );
    }
    let bindings = read("specgen_js.js");
    let judge_bindings = read("specgen_judge_js.js");
    for helper in ["judgingPatches", "deltaE2000"] {
        assert!(
            !contains(&bindings, helper),
            "the default entry binds {helper}"
        );
        assert!(
            contains(&judge_bindings, helper),
            "specgen/judge lacks {helper}"
        );
    }
}
