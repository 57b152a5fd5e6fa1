//! specgen-playcanvas in PlayCanvas's own WebGL2 and WebGPU renderers
//! (headless Chromium, SwiftShader), for the pinned PlayCanvas
//! (packages/specgen-playcanvas/test/checks.js does the rendering):
//! - stock PlayCanvas's dispersion has glass's sign reversed and about ior²
//!   its spread: behind a tilted slab (ior 1.5, dispersion 5) the red image
//!   of a white line lands beyond the blue one, as far from it as the IORs
//!   1 / (1/ior ∓ (ior − 1) · 0.025 · d) predict, and glTF's three samples
//!   through the patch put red on the other side of blue, at 1/2.27 of
//!   that distance;
//! - fed PlayCanvas's own three samples (the offsets that give its IORs at
//!   this ior and dispersion) the patch reproduces stock within 1e-3 in
//!   linear values on a float target without tone mapping;
//! - a same-shape table swaps the table without a new shader;
//! - tables of N = 3..32 and a 16-frame set, whole-screen and interleaved,
//!   compile and render finite values with no shader error;
//! - dispose() gives stock back; malformed tables are refused.
//!
//! In Node: a PlayCanvas whose chunk differs is refused by name.
//!
//! The measurements of docs/engines.md (example/measure.html): ΔE2000 of
//! each configuration against a dense 401-sample render in the same
//! pipeline, pinned, and the targets at dispersion 1 and 5, in both.
//!
//! Headless Chromium cannot present WebGPU to a canvas (SwiftShader has no
//! swap chain for it and the device is lost), so under WebGPU the pages hand
//! PlayCanvas plain GPU textures as its back buffer and read back only the
//! app's own float target (example/scene.js).
//!
//! Needs Chromium, Node, `npm ci` in packages/specgen-playcanvas and the
//! `specgen` package's tools: with `CI` set a missing one fails the test,
//! otherwise the test says what is missing and passes without running.

use serde_json::Value;
use specgen_engine_tests::{figures_table, mean_of};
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
        packages::PLAYCANVAS
            .ensure(Tools::Require)
            .map_err(|e| e.to_string())?;
        packages::build_js(Tools::Require).map_err(|e| e.to_string())?;
        Ok(w)
    });
    match ready {
        Ok(w) => Some(w),
        Err(why) if std::env::var_os("CI").is_some() => panic!("PlayCanvas tests need: {why}"),
        Err(why) => {
            eprintln!("SKIPPED: PlayCanvas tests need {why}");
            None
        }
    }
}

/// What the page at `path` (under packages/) puts in `#status` once it says
/// `done`, and the browser (for its console); `None` when a tool is missing
/// outside CI.
fn page(path: &str, gpu: Gpu) -> Option<(Value, Browser)> {
    // One browser at a time: SwiftShader rasterises on the CPU.
    static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _one = SERIAL.lock().unwrap_or_else(|p| p.into_inner());
    let chromium = find_chromium()
        .ok_or_else(|| "no Chromium on the PATH (Debian: apt-get install chromium)".to_string());
    let chromium = ready(chromium)?;
    let server =
        Server::start_with(&packages::dir(), 0, packages::CONTENT_SECURITY_POLICY).unwrap();
    let mut b = Browser::launch(&chromium, gpu, (800, 700)).unwrap();
    b.navigate(&format!("{}{path}", server.url())).unwrap();
    let timeout = std::env::var("SPECGEN_PAGE_TIMEOUT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(900);
    let r = b
        .wait_status(Duration::from_secs(timeout), |v| v["done"] == true)
        .unwrap_or_else(|e| panic!("{e}\nconsole: {:?}", b.errors));
    assert!(r.get("error").is_none(), "{r}\nconsole: {:?}", b.errors);
    Some((r, b))
}

fn checks(gpu: Gpu) {
    let path = format!("specgen-playcanvas/test/index.html?backend={}", gpu.name());
    let Some((r, b)) = page(&path, gpu) else {
        return;
    };
    eprintln!("PlayCanvas {}: {r}", gpu.name());
    assert_eq!(
        r["version"].as_str(),
        Some(packages::PLAYCANVAS.pinned("playcanvas").unwrap().as_str()),
        "the page ran another PlayCanvas"
    );
    let num = |k: &str| r[k].as_f64().unwrap_or_else(|| panic!("{k} in {r}"));
    assert!(num("stockDispersionEffect") > 0.05, "{r}");
    assert!(num("stockEquivalence") <= 1e-3, "{r}");
    assert!(num("swapEffect") > 0.05, "{r}");
    assert_eq!(r["swapKeptShader"], true, "{r}");
    assert!(num("disposedToStock") <= 1e-3, "{r}");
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
    let refusals: Vec<&str> = r["refusals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap_or_else(|| panic!("not refused: {r}")))
        .collect();
    let expected = [
        "3x3 matrix of finite numbers",
        "finite offset",
        "offsets must lie in 0..15",
        "width x height integer offsets",
        "needs 4 samples",
        "takes a StandardMaterial",
        "the GraphicsDevice",
    ];
    assert_eq!(refusals.len(), expected.len(), "{refusals:?}");
    for (got, want) in refusals.iter().zip(expected) {
        assert!(
            got.starts_with("specgen-playcanvas: ") && got.contains(want),
            "{got} (wanted {want})"
        );
    }
    line_sign_and_spread(&r["line"]);
    assert_eq!(r["shaderErrors"], Value::Array(vec![]));
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}

/// Stock PlayCanvas bends red more than blue, by about ior² the glTF spread.
fn line_sign_and_spread(line: &Value) {
    let rows = |k: &str| -> Vec<f64> {
        line[k]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let (unbent, still, stock, gltf) = (
        rows("unbent"),
        rows("withoutDispersion"),
        rows("stock"),
        rows("gltf"),
    );
    let ior = line["ior"].as_f64().unwrap();
    let d = line["dispersion"].as_f64().unwrap();
    // The slab bends the line, the same for every channel without dispersion.
    let bend = still[1] - unbent[1];
    assert!(bend.abs() > 3.0, "{line}");
    assert!((still[0] - still[2]).abs() < 0.05, "{line}");
    // Along the bend, red past green past blue in stock (red bends more);
    // blue past green past red with glTF's table (glass: red bends least).
    let along = |r: &[f64], c: usize| (r[c] - still[1]) * bend.signum();
    assert!(
        along(&stock, 0) > along(&stock, 1) && along(&stock, 1) > along(&stock, 2),
        "stock: {line}"
    );
    assert!(
        along(&gltf, 2) > along(&gltf, 1) && along(&gltf, 1) > along(&gltf, 0),
        "glTF table: {line}"
    );
    // The red-blue distances: stock's IORs are 1 / (1/ior ∓ h), glTF's ior ∓ h.
    let h = (ior - 1.0) * 0.025 * d;
    let predicted = (1.0 / (1.0 / ior - h) - 1.0 / (1.0 / ior + h)) / (2.0 * h);
    let ratio = (stock[0] - stock[2]) / (gltf[2] - gltf[0]);
    eprintln!(
        "red - blue along the bend: stock {:.3} px, glTF {:.3} px, ratio {ratio:.3} (IOR spread ratio {predicted:.3})",
        along(&stock, 0) - along(&stock, 2),
        along(&gltf, 2) - along(&gltf, 0),
    );
    assert!((ratio - predicted).abs() <= 0.1 * predicted, "{line}");
}

#[test]
fn webgl2_checks() {
    checks(Gpu::WebGl2);
}

/// The same in PlayCanvas's WebGPU renderer (its WGSL chunk), rendering
/// into the app's own target: headless Chromium cannot present WebGPU to a
/// canvas, so the page hands PlayCanvas plain textures as its back buffer.
#[test]
fn webgpu_checks() {
    checks(Gpu::WebGpu);
}

/// On a PlayCanvas whose refraction chunk differs (its spread, its sign, no
/// dispersion block, another combination or fetch), GLSL and WGSL, the patch
/// refuses with an Error naming the versions it expects.
#[test]
fn another_playcanvas_is_refused_by_name() {
    let node = Command::new("node")
        .arg("--version")
        .output()
        .map_err(|e| format!("Node.js (node on the PATH): {e}"));
    if ready(node).is_none() {
        return;
    }
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/js/playcanvas-version.mjs"
    );
    let out = Command::new("node").arg(script).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["patched"]["glsl"], true, "{r}");
    assert_eq!(r["patched"]["wgsl"], true, "{r}");
    let refused = r["refused"].as_object().unwrap();
    assert_eq!(refused.len(), 10, "{r}");
    for (edit, message) in refused {
        let message = message
            .as_str()
            .unwrap_or_else(|| panic!("{edit} was patched"));
        let language = edit.split(' ').next().unwrap().to_uppercase();
        assert!(
            message.starts_with("specgen-playcanvas expects PlayCanvas 2.x (tested: 2.24.3)")
                && message.contains(&format!("({language})")),
            "{edit}: {message}"
        );
    }
}

/// Mean ΔE over the prisms, as docs/engines.md reports them (PlayCanvas
/// 2.24.3, WebGL2 on SwiftShader, 256 px), held to 10 % + 0.002.
const PINNED_MEAN: [(&str, f64); 7] = [
    ("PlayCanvas (stock, as it renders)", 8.329),
    ("glTF's 3 samples (red least)", 2.310),
    ("specgen default (Filament constants)", 1.741),
    ("spectral N=4", 0.209),
    ("spectral N=8", 0.086),
    ("spectral N=16", 0.020),
    ("spectral N=4, 16 frames, frame mean", 0.088),
];

fn assert_figures(r: &Value, pins: &[(&str, f64)]) {
    for &(name, pinned) in pins {
        let got = mean_of(r, name, "all");
        assert!(
            (got - pinned).abs() <= 0.1 * pinned + 0.002,
            "{name}: mean ΔE {got}, pinned {pinned}"
        );
    }
    // The targets, at dispersion 1 and 5, against stock as PlayCanvas renders
    // it and against glTF's own three samples (the spread stock would have
    // with glass's sign and glTF's magnitude): they hold against both.
    for stock in [
        "PlayCanvas (stock, as it renders)",
        "glTF's 3 samples (red least)",
    ] {
        for d in ["1", "5"] {
            let s = mean_of(r, stock, d);
            let (n4, n8) = (mean_of(r, "spectral N=4", d), mean_of(r, "spectral N=8", d));
            eprintln!("d = {d}: N=4 {:.3}x, N=8 {:.3}x of {stock}", n4 / s, n8 / s);
            assert!(n4 <= 0.15 * s, "N=4 at {d}: {n4} vs {stock} {s}");
            assert!(n8 <= 0.08 * s, "N=8 at {d}: {n8} vs {stock} {s}");
        }
    }
    // Stock's reversed, ior²-wide spread scores worse than glTF's three
    // samples at every dispersion.
    for d in ["0.5", "1", "2", "5"] {
        let (stock, gltf) = (
            mean_of(r, "PlayCanvas (stock, as it renders)", d),
            mean_of(r, "glTF's 3 samples (red least)", d),
        );
        assert!(stock > 2.0 * gltf, "d = {d}: stock {stock}, glTF {gltf}");
    }
}

/// The figures of docs/engines.md in WebGL2: every configuration against the
/// dense render, the targets, and (`SPECGEN_SCREENSHOT=1`) docs/playcanvas.png.
#[test]
fn measured_figures_webgl2() {
    let Some((r, b)) = page(
        "specgen-playcanvas/example/measure.html?backend=webgl2",
        Gpu::WebGl2,
    ) else {
        return;
    };
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    eprintln!(
        "PlayCanvas {} WebGL2 at {} px:\n{}",
        r["playcanvas"],
        r["size"],
        figures_table(&r)
    );
    if std::env::var_os("SPECGEN_SCREENSHOT").is_some() {
        let png = r["picture"].as_str().unwrap();
        let bytes = base64_decode(png.strip_prefix("data:image/png;base64,").unwrap());
        std::fs::write(
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/playcanvas.png"),
            bytes,
        )
        .unwrap();
    }
    assert_figures(&r, &PINNED_MEAN);
}

/// The figures in PlayCanvas's WebGPU renderer (its WGSL chunk), into the
/// app's own target as in webgpu_checks.
#[test]
fn measured_figures_webgpu() {
    let Some((r, b)) = page(
        "specgen-playcanvas/example/measure.html?backend=webgpu",
        Gpu::WebGpu,
    ) else {
        return;
    };
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    eprintln!(
        "PlayCanvas {} WebGPU at {} px:\n{}",
        r["playcanvas"],
        r["size"],
        figures_table(&r)
    );
    assert_figures(&r, &PINNED_MEAN_WEBGPU);
}

/// Mean ΔE over the prisms in WebGPU (PlayCanvas 2.24.3, SwiftShader's
/// WebGPU adapter, 256 px), held to 10 % + 0.002: measured equal to
/// WebGL2's at three decimals, pinned on their own so that either may move.
const PINNED_MEAN_WEBGPU: [(&str, f64); 7] = [
    ("PlayCanvas (stock, as it renders)", 8.329),
    ("glTF's 3 samples (red least)", 2.310),
    ("specgen default (Filament constants)", 1.741),
    ("spectral N=4", 0.209),
    ("spectral N=8", 0.086),
    ("spectral N=16", 0.020),
    ("spectral N=4, 16 frames, frame mean", 0.088),
];

fn base64_decode(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let digits: Vec<u8> = text.bytes().filter(|&c| c != b'=').map(value).collect();
    digits
        .chunks(4)
        .flat_map(|c| {
            let n = c.iter().fold(0u32, |n, &d| n << 6 | u32::from(d)) << (6 * (4 - c.len()));
            n.to_be_bytes()[1..c.len()].to_vec()
        })
        .collect()
}
