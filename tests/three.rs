//! specgen-three in three.js's own WebGL2 renderer (headless Chromium,
//! SwiftShader), for the pinned three.js and the oldest supported
//! (packages/specgen-three/test/checks.js does the rendering):
//! - fed three.js's own per-channel table (K = diag(1,0,0), diag(0,1,0),
//!   diag(0,0,1) at offsets -1/2, 0, +1/2) the patch reproduces stock
//!   dispersion within 1e-3 in linear values, on a float target without tone
//!   mapping, where dispersion itself moves pixels by far more;
//! - a same-size table swaps the constants without a new program and changes
//!   the picture;
//! - tables of N = 3..32, a 16-frame set and the same set interleaved by a
//!   tile compile, render finite values and change the picture, with no
//!   shader error and nothing on the console.
//!
//! And in Node: on a three.js whose chunk differs (the dispersion branch or
//! how the light is combined), `applySpecgen` throws an Error naming the
//! versions it expects.
//!
//! Needs Chromium, Node, `npm ci` in packages/specgen-three and the `specgen`
//! package's tools: with `CI` set a missing one fails the test, otherwise the
//! test says what is missing and passes without running.

use serde_json::Value;
use std::process::Command;
use std::time::Duration;
use xtask::browser::{Browser, Gpu, find_chromium};
use xtask::packages;
use xtask::serve::Server;
use xtask::site::Tools;

/// `Some(what)` when every tool is there; `None` (after saying why) when one
/// is missing outside CI.
fn ready<T>(what: Result<T, String>) -> Option<T> {
    let ready = what.and_then(|w| {
        packages::ensure_three(Tools::Require).map_err(|e| e.to_string())?;
        packages::build_js(Tools::Require).map_err(|e| e.to_string())?;
        Ok(w)
    });
    match ready {
        Ok(w) => Some(w),
        Err(why) if std::env::var_os("CI").is_some() => panic!("three.js tests need: {why}"),
        Err(why) => {
            eprintln!("SKIPPED: three.js tests need {why}");
            None
        }
    }
}

fn checks(three: &str) {
    // One browser at a time: SwiftShader rasterises on the CPU.
    static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _one = SERIAL.lock().unwrap_or_else(|p| p.into_inner());
    let chromium = find_chromium()
        .ok_or_else(|| "no Chromium on the PATH (Debian: apt-get install chromium)".to_string());
    let Some(chromium) = ready(chromium) else {
        return;
    };
    let server =
        Server::start_with(&packages::dir(), 0, packages::CONTENT_SECURITY_POLICY).unwrap();
    let mut b = Browser::launch(&chromium, Gpu::WebGl2, (200, 200)).unwrap();
    b.navigate(&format!(
        "{}specgen-three/test/index.html?three={three}",
        server.url()
    ))
    .unwrap();
    let r = b
        .wait_status(Duration::from_secs(300), |v| v["done"] == true)
        .unwrap();
    assert!(r.get("error").is_none(), "{r}");
    eprintln!("three.js r{}: {r}", r["three"]);
    let pinned = packages::pinned_three(three).unwrap();
    assert_eq!(
        r["three"].as_str(),
        pinned.split('.').nth(1),
        "the page ran another three.js"
    );
    let num = |k: &str| r[k].as_f64().unwrap_or_else(|| panic!("{k} in {r}"));
    assert!(num("stockDispersionEffect") > 0.05, "{r}");
    assert!(num("stockEquivalence") <= 1e-3, "{r}");
    assert!(num("swapEffect") > 0.05, "{r}");
    assert_eq!(num("swapNewPrograms"), 0.0, "{r}");
    let rendered = r["rendered"].as_array().unwrap();
    assert_eq!(rendered.len(), 30);
    for n in rendered {
        assert_eq!(n["ok"], true, "{n}");
        assert!(n["diff"].as_f64().unwrap() > 1e-3, "N = {n} rendered stock");
    }
    for f in r["frames"].as_array().unwrap() {
        assert_eq!(f["ok"], true, "{f}");
        assert!(f["frameEffect"].as_f64().unwrap() > 1e-4, "{f}");
    }
    assert_eq!(r["shaderErrors"], Value::Array(vec![]));
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}

#[test]
fn pinned_three() {
    checks("three");
}

#[test]
fn oldest_three() {
    checks("three-oldest");
}

#[test]
fn another_three_is_refused_by_name() {
    let node = Command::new("node")
        .arg("--version")
        .output()
        .map_err(|e| format!("Node.js (node on the PATH): {e}"));
    if ready(node).is_none() {
        return;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/js/three-version.mjs");
    for edit in ["branch", "colour"] {
        let out = Command::new("node").args([script, edit]).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let message = String::from_utf8(out.stdout).unwrap();
        assert!(
            message.starts_with(
                "specgen-three expects three.js r164 to r187 (tested: 0.164.0 and 0.187.0)"
            ),
            "{edit}: {message}"
        );
    }
}
