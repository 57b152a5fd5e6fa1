//! The JavaScript packages as a user's project takes them: tests/js/vite/,
//! a page importing `specgen` and `specgen-three` (linked from packages/)
//! with three.js, bundled by the pinned Vite, served from its `dist/` and
//! rendered in headless Chromium (WebGL2, SwiftShader):
//! - the table the page's `generate()` returns is the binary's `-f json`;
//! - the table applied to a dispersive glass renders finite pixels, no
//!   shader error, and pixels that differ from stock three.js;
//! - the bundle ships one WebAssembly module, the default entry's as built
//!   (the page imports no judge), within its gzipped size.
//!
//! Needs Node, Chromium, `npm ci` in tests/js/vite and the `specgen`
//! package's tools: with `CI` set a missing one fails the test, otherwise
//! the test says what is missing and passes without running.

use serde_json::Value;
use std::process::Command;
use std::time::Duration;
use xtask::browser::{Browser, Gpu, find_chromium};
use xtask::serve::Server;
use xtask::site::{Tools, gzipped_len};
use xtask::{bundle, packages};

/// The most the bundled WebAssembly may weigh gzipped (level 9), as for
/// the package itself (packages/specgen/tests/js.rs).
const WASM_GZIP_BYTES: usize = 250_000;

/// How far a number of the page's table may be from the binary's:
/// |a - b| <= this · max(1, |a|, |b|). The page's table went through
/// JavaScript's JSON and back; serde_json's default float parsing may miss
/// the double by an ulp.
const TOLERANCE: f64 = 1e-15;

/// Chromium when every tool is there; `None` (after saying why) when one is
/// missing outside CI.
fn ready() -> Option<std::path::PathBuf> {
    let ready = || -> Result<std::path::PathBuf, String> {
        let chromium =
            find_chromium().ok_or("no Chromium on the PATH (Debian: apt-get install chromium)")?;
        Command::new("node")
            .arg("--version")
            .output()
            .map_err(|e| format!("Node.js (node on the PATH): {e}"))?;
        packages::VITE
            .ensure(Tools::Require)
            .map_err(|e| e.to_string())?;
        packages::build_js(Tools::Require).map_err(|e| e.to_string())?;
        Ok(chromium)
    };
    match ready() {
        Ok(chromium) => Some(chromium),
        Err(why) if std::env::var_os("CI").is_some() => panic!("the bundle test needs {why}"),
        Err(why) => {
            eprintln!("SKIPPED: the bundle test needs {why}");
            None
        }
    }
}

/// The first place `a` and `b` differ beyond [`TOLERANCE`], if any.
fn difference(a: &Value, b: &Value, path: &str) -> Option<String> {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64()?, y.as_f64()?);
            let scale = 1f64.max(x.abs()).max(y.abs());
            ((x - y).abs() > TOLERANCE * scale).then(|| format!("{path}: {x} vs {y}"))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (x, y))| difference(x, y, &format!("{path}[{i}]"))),
        (Value::Object(x), Value::Object(y)) if x.len() == y.len() => {
            x.iter().find_map(|(k, v)| {
                y.get(k).map_or(Some(format!("{path}.{k}: missing")), |w| {
                    difference(v, w, &format!("{path}.{k}"))
                })
            })
        }
        _ => (a != b).then(|| format!("{path}: {a} vs {b}")),
    }
}

#[test]
fn a_vite_bundle_renders_a_table_from_the_packages() {
    let Some(chromium) = ready() else {
        return;
    };
    let dist = bundle::build().unwrap();

    let mut wasm = Vec::new();
    let mut js_gzipped = 0;
    for entry in std::fs::read_dir(dist.join("assets")).unwrap() {
        let path = entry.unwrap().path();
        let bytes = std::fs::read(&path).unwrap();
        match path.extension().and_then(|e| e.to_str()) {
            Some("wasm") => wasm.push(bytes),
            Some("js") => js_gzipped += gzipped_len(&bytes),
            _ => {}
        }
    }
    assert_eq!(wasm.len(), 1, "the page imports no judge: one module");
    let shipped = packages::dir().join("specgen/wasm/specgen_js_bg.wasm");
    assert!(
        wasm[0] == std::fs::read(shipped).unwrap(),
        "the bundle's wasm is the default entry's"
    );
    let wasm_gzipped = gzipped_len(&wasm[0]);
    eprintln!(
        "bundle: wasm {} bytes, {wasm_gzipped} gzipped; JavaScript {js_gzipped} gzipped",
        wasm[0].len()
    );
    assert!(wasm_gzipped <= WASM_GZIP_BYTES, "{wasm_gzipped} bytes");

    let server = Server::start_with(&dist, 0, packages::CONTENT_SECURITY_POLICY).unwrap();
    let mut b = Browser::launch(&chromium, Gpu::WebGl2, (200, 200)).unwrap();
    b.navigate(&server.url()).unwrap();
    let r = b
        .wait_status(Duration::from_secs(300), |v| v["done"] == true)
        .unwrap();
    assert!(r.get("error").is_none(), "{r}");
    assert_eq!(r["finite"], true, "{r}");
    assert_eq!(r["shaderErrors"], serde_json::json!([]), "{r}");
    let (changed, pixels) = (
        r["changed"].as_u64().unwrap(),
        r["pixels"].as_u64().unwrap(),
    );
    // The prism covers about a fifth of the picture; most of it moves.
    assert!(
        changed * 20 > pixels,
        "{changed} of {pixels} pixels differ from stock"
    );
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);

    let mut args = Vec::new();
    for (key, value) in r["options"].as_object().unwrap() {
        let value = value.as_str().map_or(value.to_string(), str::to_string);
        args.extend([format!("--{key}"), value]);
    }
    let out = xtask::binary::command()
        .args(&args)
        .args(["-f", "json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "specgen {args:?}");
    let expected: Value = serde_json::from_slice(&out.stdout).unwrap();
    if let Some(d) = difference(&r["table"], &expected, "") {
        panic!("the page's table differs from specgen {args:?} -f json at {d}");
    }
}
