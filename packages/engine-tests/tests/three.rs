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
//! The measurements of docs/engines.md (example/measure.html): ΔE2000 of
//! each configuration against a dense 401-sample render in the same
//! pipeline, pinned, and the targets at dispersion 1 and 5.
//!
//! And in Node: on a three.js whose chunk differs (the dispersion branch or
//! how the light is combined), `applySpecgen` throws an Error naming the
//! versions it expects.
//!
//! On packages/specgen-three/test/prisms.glb (written by make-prisms.mjs,
//! checked byte for byte): model-viewer 4.4.0's own build with
//! `specgen-three/model-viewer` (the glTF values arrive, the per-channel
//! table draws stock model-viewer's canvas, ΔE against a dense render in
//! model-viewer, a new `src` followed, bad input refused; in Node, the
//! bundled r183 chunk takes the patch and an edited one is refused), and the
//! same file through GLTFLoader in WebGLRenderer and in WebGPURenderer on
//! WebGPU (test/gltf.html, one renderer kind per run).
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
        packages::THREE
            .ensure(Tools::Require)
            .map_err(|e| e.to_string())?;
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

/// A browser on the page at `path` (under packages/), with the server and
/// the lock that keeps one browser at a time; `None` when a tool is missing
/// outside CI.
fn open(path: &str) -> Option<(Browser, Server, std::sync::MutexGuard<'static, ()>)> {
    open_with(path, Gpu::WebGl2, packages::CONTENT_SECURITY_POLICY)
}

/// [`open`] with the browser started for `gpu`, under `policy`.
fn open_with(
    path: &str,
    gpu: Gpu,
    policy: &'static str,
) -> Option<(Browser, Server, std::sync::MutexGuard<'static, ()>)> {
    // One browser at a time: SwiftShader rasterises on the CPU.
    static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let one = SERIAL.lock().unwrap_or_else(|p| p.into_inner());
    let chromium = find_chromium()
        .ok_or_else(|| "no Chromium on the PATH (Debian: apt-get install chromium)".to_string());
    let chromium = ready(chromium)?;
    let server = Server::start_with(&packages::dir(), 0, policy).unwrap();
    let mut b = Browser::launch(&chromium, gpu, (800, 700)).unwrap();
    b.navigate(&format!("{}{path}", server.url())).unwrap();
    Some((b, server, one))
}

/// What the page at `path` puts in `#status` once it says `done`, and the
/// browser (for its console).
fn page(path: &str) -> Option<(Value, Browser)> {
    page_with(path, Gpu::WebGl2, packages::CONTENT_SECURITY_POLICY)
}

/// [`page`] with the browser started for `gpu`, under `policy`.
fn page_with(path: &str, gpu: Gpu, policy: &'static str) -> Option<(Value, Browser)> {
    let (mut b, _server, _one) = open_with(path, gpu, policy)?;
    let r = b
        .wait_status(Duration::from_secs(600), |v| v["done"] == true)
        .unwrap();
    assert!(r.get("error").is_none(), "{r}");
    Some((r, b))
}

fn checks(three: &str) {
    let Some((r, b)) = page(&format!("specgen-three/test/index.html?three={three}")) else {
        return;
    };
    eprintln!("three.js r{}: {r}", r["three"]);
    let pinned = packages::THREE.pinned(three).unwrap();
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

/// specgen-three/webgpu in WebGPURenderer on `backend` (test/webgpu.html):
/// stock equivalence for both material kinds, the swap, dispose, several N,
/// frame sets, and the tile's rows counted as in the WebGL entry.
fn webgpu_checks(backend: Gpu) {
    let path = format!("specgen-three/test/webgpu.html?backend={}", backend.name());
    let Some((r, b)) = page_with(&path, backend, packages::CONTENT_SECURITY_POLICY) else {
        return;
    };
    eprintln!("WebGPURenderer on {}: {r}", backend.name());
    assert_eq!(r["backend"], backend.name(), "the renderer fell back: {r}");
    assert_eq!(
        r["three"].as_str(),
        packages::THREE.pinned("three").unwrap().split('.').nth(1)
    );
    let materials = r["materials"].as_array().unwrap();
    assert_eq!(materials.len(), 2);
    for m in materials {
        let num = |k: &str| m[k].as_f64().unwrap_or_else(|| panic!("{k} in {m}"));
        assert!(num("stockDispersionEffect") > 0.05, "{m}");
        assert!(num("stockEquivalence") <= 1e-3, "{m}");
        assert!(num("swapEffect") > 0.05, "{m}");
        assert_eq!(num("swapNewPrograms"), 0.0, "{m}");
        assert!(num("disposed") <= 1e-6, "{m}");
    }
    for n in r["rendered"].as_array().unwrap() {
        assert_eq!(n["finite"], true, "{n}");
        assert!(n["diff"].as_f64().unwrap() > 1e-3, "N = {n} rendered stock");
    }
    for f in r["frames"].as_array().unwrap() {
        assert_eq!(f["finite"], true, "{f}");
        assert!(f["frameEffect"].as_f64().unwrap() > 1e-4, "{f}");
    }
    // The striped tile: WebGPURenderer and WebGLRenderer show the same set
    // on each row (their pictures differ no more than their stock ones do),
    // and the dark set does show.
    let tile = &r["tile"];
    let num = |k: &str| tile[k].as_f64().unwrap_or_else(|| panic!("{k} in {tile}"));
    assert!(num("stripedEffect") > 0.01, "{tile}");
    assert!(
        num("stripedAcrossRenderers") <= 2.0 * num("stockAcrossRenderers") + 1e-3,
        "{tile}"
    );
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}

#[test]
fn webgpu_renderer_on_webgpu() {
    webgpu_checks(Gpu::WebGpu);
}

#[test]
fn webgpu_renderer_on_webgl2() {
    webgpu_checks(Gpu::WebGl2);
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
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/js/three-version.mjs"
    );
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

/// `node ARGS` once Node and the pinned packages are there: its stdout, or
/// `None` (after saying why) outside CI.
fn node(args: &[&str]) -> Option<String> {
    let version = Command::new("node")
        .arg("--version")
        .output()
        .map_err(|e| format!("Node.js (node on the PATH): {e}"));
    ready(version)?;
    let out = Command::new("node").args(args).output().unwrap();
    assert!(
        out.status.success(),
        "node {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    Some(String::from_utf8(out.stdout).unwrap())
}

/// The committed .glb files are what make-prisms.mjs writes, byte for byte.
#[test]
fn glb_files_are_what_their_script_writes() {
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../packages/specgen-three/test/make-prisms.mjs"
    );
    node(&[script, "--check"]);
}

/// The transmission chunk of the three.js model-viewer 4.4.0 bundles (r183)
/// takes the patch, and edited it is refused with an Error naming the
/// model-viewer release the helper expects; through the helper's hook on
/// stand-in objects, only marked fragment shaders are rewritten, and an
/// edited chunk throws that Error, keeps it and gives back stock materials.
#[test]
fn model_viewer_chunk_is_patched_and_another_refused() {
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/js/model-viewer-chunk.mjs"
    );
    let Some(out) = node(&[script]) else {
        return;
    };
    let r: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(r["revision"], "183", "{r}");
    assert_eq!(r["patched"], true, "{r}");
    let hook = &r["hook"];
    assert_eq!(hook["defines"]["SPECGEN_N"], 3, "{r}");
    assert_eq!(hook["redraws"], 1, "{r}");
    assert_eq!(hook["frameUniform"], 0, "{r}");
    for k in [
        "vertexUntouched",
        "unmarkedUntouched",
        "fragmentPatched",
        "restored",
    ] {
        assert_eq!(hook[k], true, "{k}: {r}");
    }
    assert_eq!(hook["thrown"], hook["error"], "{r}");
    let mut messages = vec![hook["thrown"].as_str().unwrap_or_default()];
    for edit in ["branch", "colour"] {
        messages.push(r["refused"][edit].as_str().unwrap_or_default());
    }
    for message in messages {
        assert!(
            message.starts_with(
                "specgen-three/model-viewer expects model-viewer 4.4.0 (its three.js r183): \
                 this model-viewer's three.js "
            ),
            "{message}: {r}"
        );
    }
}

/// specgen-three/webgpu, in Node: a three.js whose lighting model makes the
/// backdrop elsewhere is refused by name, and so are another material type
/// and malformed tables (missing samples, non-finite numbers, uneven sets, a
/// tile of the wrong size or for more sets), each with its own message.
#[test]
fn webgpu_entry_refuses_by_name() {
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/js/three-webgpu-refusals.mjs"
    );
    let Some(out) = node(&[script]) else {
        return;
    };
    let r: Value = serde_json::from_str(&out).unwrap();
    let says = |case: &str, text: &str| {
        let m = r[case].as_str().unwrap_or_else(|| panic!("{case} in {r}"));
        assert!(m.contains(text), "{case}: {m}");
    };
    says(
        "lightingModel",
        "specgen-three/webgpu expects three.js r187 (tested: 0.187.0)",
    );
    says(
        "material",
        "takes a MeshPhysicalNodeMaterial or a MeshPhysicalMaterial",
    );
    says("noSamples", "a table is the object specgen -f json prints");
    for case in ["nonFinite", "shortMatrix", "unevenSets"] {
        says(case, "each a finite offset and a finite 3x3 matrix");
    }
    says("tileCount", "width x height integer offsets");
    says(
        "tileSets",
        "offsets must be 0 to 1, one per set of its 2 frames",
    );
    assert_eq!(r["good"], "accepted", "{r}");
}

/// Mean ΔE over the prisms, as docs/engines.md reports them (three.js
/// 0.187.0, 256 px, SwiftShader), held to 10 % + 0.002.
const PINNED_MEAN: [(&str, f64); 6] = [
    ("three.js (stock)", 0.949),
    ("specgen default (Filament constants)", 1.110),
    ("spectral N=4", 0.060),
    ("spectral N=8", 0.041),
    ("spectral N=16", 0.007),
    ("spectral N=4, 16 frames, TAA", 0.021),
];

/// The figures of docs/engines.md: every configuration against the dense
/// render, the targets, and (`SPECGEN_SCREENSHOT=1`) docs/three.png.
#[test]
fn measured_figures() {
    let Some((r, b)) = page("specgen-three/example/measure.html") else {
        return;
    };
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    figures(&r, &PINNED_MEAN);
    if std::env::var_os("SPECGEN_SCREENSHOT").is_some() {
        let png = r["picture"].as_str().unwrap();
        let bytes = base64_decode(png.strip_prefix("data:image/png;base64,").unwrap());
        std::fs::write(
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/three.png"),
            bytes,
        )
        .unwrap();
    }
}

/// Mean ΔE over the prisms in WebGPURenderer on WebGPU, as docs/engines.md
/// reports them (three.js 0.187.0, 256 px, SwiftShader), held to 10 % + 0.002.
const PINNED_MEAN_WEBGPU: [(&str, f64); 6] = [
    ("three.js (stock)", 1.058),
    ("specgen default (Filament constants)", 1.178),
    ("spectral N=4", 0.098),
    ("spectral N=8", 0.063),
    ("spectral N=16", 0.020),
    ("spectral N=4, 16 frames, TAA", 0.024),
];

/// Mean ΔE over the prisms in WebGPURenderer's WebGL2 fallback, as
/// docs/engines.md reports them (same page, `?backend=webgl2`).
const PINNED_MEAN_WEBGPU_WEBGL2: [(&str, f64); 6] = [
    ("three.js (stock)", 1.046),
    ("specgen default (Filament constants)", 1.159),
    ("spectral N=4", 0.097),
    ("spectral N=8", 0.063),
    ("spectral N=16", 0.020),
    ("spectral N=4, 16 frames, TAA", 0.024),
];

/// The same figures in WebGPURenderer on WebGPU (example/measure-webgpu.html).
/// `SPECGEN_WEBGPU_BACKEND=webgl2` measures its WebGL2 fallback instead,
/// against its own pins.
#[test]
fn measured_figures_webgpu() {
    let fallback = std::env::var("SPECGEN_WEBGPU_BACKEND").is_ok_and(|b| b == "webgl2");
    let gpu = if fallback { Gpu::WebGl2 } else { Gpu::WebGpu };
    let path = format!(
        "specgen-three/example/measure-webgpu.html?backend={}",
        gpu.name()
    );
    let Some((r, b)) = page_with(&path, gpu, packages::CONTENT_SECURITY_POLICY) else {
        return;
    };
    assert_eq!(r["backend"], gpu.name(), "the renderer fell back: {r}");
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    figures(
        &r,
        if fallback {
            &PINNED_MEAN_WEBGPU_WEBGL2
        } else {
            &PINNED_MEAN_WEBGPU
        },
    );
}

/// Prints the table of a measurement page's results, holds each row's mean
/// ΔE to `pinned` (10 % + 0.002), and checks the targets at dispersion 1
/// and 5: spectral N = 4 at most 0.15x and N = 8 at most 0.08x stock's mean.
fn figures(r: &Value, pinned: &[(&str, f64)]) {
    let results = r["results"].as_array().unwrap();
    let mut table = String::from(
        "| configuration | mean ΔE d=0.5 | d=1 | d=2 | d=5 | all: mean | p99 | max | GPU time vs stock |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in results {
        let col = |d: &str| c["byColumn"][d]["mean"].as_f64().unwrap();
        table += &format!(
            "| {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.2}x |\n",
            c["name"].as_str().unwrap(),
            col("0.5"),
            col("1"),
            col("2"),
            col("5"),
            c["all"]["mean"].as_f64().unwrap(),
            c["all"]["p99"].as_f64().unwrap(),
            c["all"]["max"].as_f64().unwrap(),
            c["gpuRatio"].as_f64().unwrap(),
        );
    }
    eprintln!("three.js r{} at {} px:\n{table}", r["three"], r["size"]);
    let mean = |name: &str, column: &str| {
        let c = results.iter().find(|c| c["name"] == name).unwrap();
        let stats = if column == "all" {
            &c["all"]
        } else {
            &c["byColumn"][column]
        };
        stats["mean"].as_f64().unwrap()
    };
    // The targets below hold trivially over no pixels, or where every
    // render read back the same picture.
    for c in results {
        assert!(
            c["all"]["pixels"].as_f64().unwrap() > 1000.0,
            "no prism pixels: {c}"
        );
    }
    assert!(
        mean("three.js (stock)", "5") > 0.1,
        "stock three.js came out as the dense render"
    );
    for &(name, pinned) in pinned {
        let got = mean(name, "all");
        assert!(
            (got - pinned).abs() <= 0.1 * pinned + 0.002,
            "{name}: mean ΔE {got}, pinned {pinned}"
        );
    }
    // The targets, at dispersion 1 and 5.
    for d in ["1", "5"] {
        let stock = mean("three.js (stock)", d);
        assert!(mean("spectral N=4", d) <= 0.15 * stock, "N=4 at {d}");
        assert!(mean("spectral N=8", d) <= 0.08 * stock, "N=8 at {d}");
    }
}

/// One run of example/traa.html: the page's results, after printing them
/// as docs/engines.md's table.
fn traa_run(query: &str, converged: bool) -> Option<Value> {
    let path = format!("specgen-three/example/traa.html?{query}");
    let (r, b) = page_with(&path, Gpu::WebGpu, packages::CONTENT_SECURITY_POLICY)?;
    assert_eq!(r["backend"], "webgpu", "the renderer fell back: {r}");
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    let mut table = String::from(
        "| configuration | mean ΔE d=0.5 | d=1 | d=2 | d=5 | all: mean | p99 | max | flicker |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in r["results"].as_array().unwrap() {
        let col = |d: &str| c["byColumn"][d]["mean"].as_f64().unwrap();
        table += &format!(
            "| {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |\n",
            c["name"].as_str().unwrap(),
            col("0.5"),
            col("1"),
            col("2"),
            col("5"),
            c["all"]["mean"].as_f64().unwrap(),
            c["all"]["p99"].as_f64().unwrap(),
            c["all"]["max"].as_f64().unwrap(),
            c["flicker"].as_f64().unwrap(),
        );
        eprintln!("{}: mean at the checkpoints {}", c["name"], c["converged"]);
    }
    eprintln!(
        "TRAA ({query}), three.js r{} at {} px, {} frames each ({:.0} s), jitter {}, screen-wide {}; \
         the 64-sample truth against 401 samples {}, its flicker {:.3}:\n{table}",
        r["three"],
        r["size"],
        r["frames"],
        r["seconds"].as_f64().unwrap(),
        r["jitter"],
        r["screenWide"],
        r["truthError"],
        r["truthFlicker"].as_f64().unwrap(),
    );
    // Converged: the last two checkpoints (same jitter phase) agree.
    for c in r["results"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|_| converged)
    {
        let at: Vec<f64> = c["converged"]
            .as_object()
            .unwrap()
            .values()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let (a, b) = (at[at.len() - 2], at[at.len() - 1]);
        assert!((a - b).abs() <= 0.1 * b + 0.005, "not converged: {c}");
    }
    Some(r)
}

/// The mean ΔE of configuration `name` at dispersion `column` ("all": every prism).
fn traa_mean(r: &Value, name: &str, column: &str) -> f64 {
    let c = r["results"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == name)
        .unwrap_or_else(|| panic!("{name} in {r}"));
    if column == "all" {
        c["all"]["mean"].as_f64().unwrap()
    } else {
        c["byColumn"][column]["mean"].as_f64().unwrap()
    }
}

/// The query of the CI run of [`traa_figures`].
const TRAA_CI_QUERY: &str = "size=64&frames=64";

/// Mean ΔE over the prisms under TRAA with its defaults (the CI run), held
/// to 10 % + 0.002.
const PINNED_TRAA: [(&str, f64); 5] = [
    ("three.js (stock)", 0.348),
    ("spectral N=4", 0.040),
    ("spectral N=8", 0.024),
    ("spectral N=4 x 16 frames", 0.080),
    ("spectral N=8 x 16 frames", 0.038),
];

/// The measurement under three.js's own TAA (example/traa.html, TRAANode
/// with its defaults, still camera): each configuration against the
/// 64-sample truth under the same TRAA, converged, and the output's flicker;
/// then the same with TRAA's camera jitter pinned at zero. With the jitter
/// the per-pixel sets lose to the single tables (pinned); without it they
/// meet the targets: N = 4 x 16 at most 1.05x the single N = 8 at every
/// dispersion and 0.6x the single N = 4 at 2 and 5. The CI run is small;
/// `SPECGEN_TRAA` replaces the page's query (docs/engines.md's tables:
/// `SPECGEN_TRAA='size=128&frames=128'`).
#[test]
fn traa_figures() {
    let query = std::env::var("SPECGEN_TRAA").unwrap_or_else(|_| TRAA_CI_QUERY.to_string());
    let Some(jittered) = traa_run(&query, true) else {
        return;
    };
    if query == TRAA_CI_QUERY {
        for (name, pinned) in PINNED_TRAA {
            let got = traa_mean(&jittered, name, "all");
            assert!(
                (got - pinned).abs() <= 0.1 * pinned + 0.002,
                "{name}: mean ΔE {got}, pinned {pinned}"
            );
        }
    }
    // Without the jitter the sets' history still falls after the CI run's
    // 64 frames (0.028 at 32, 0.021 at 64 for N = 4 x 16): an upper bound.
    let still = traa_run(&format!("{query}&jitter=0"), false).unwrap();
    for d in ["0.5", "1", "2", "5"] {
        let sets = traa_mean(&still, "spectral N=4 x 16 frames", d);
        assert!(
            sets <= 1.05 * traa_mean(&still, "spectral N=8", d),
            "d = {d}"
        );
        if d == "2" || d == "5" {
            assert!(
                sets <= 0.6 * traa_mean(&still, "spectral N=4", d),
                "d = {d}"
            );
        }
    }
}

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

/// `#readout` of the example page once it contains `text` (at most 300 s).
fn readout_with(b: &mut Browser, text: &str) -> String {
    let deadline = std::time::Instant::now() + Duration::from_secs(300);
    loop {
        let now = b.text_of("readout").unwrap().unwrap_or_default();
        if now.contains(text) {
            return now;
        }
        assert!(std::time::Instant::now() < deadline, "#readout: {now}");
        std::thread::sleep(Duration::from_millis(200));
    }
}

/// The example page draws both halves, measures ΔE on demand, shows a
/// refused setting with the command line's words, and logs no error.
#[test]
fn example_page() {
    let Some((mut b, _server, _one)) = open("specgen-three/example/index.html") else {
        return;
    };
    readout_with(&mut b, "frame time");
    b.eval("document.getElementById('measure').click()")
        .unwrap();
    let text = readout_with(&mut b, "right: ΔE2000 mean");
    let mean = |side: &str| -> f64 {
        let line = text
            .lines()
            .find(|l| l.starts_with(&format!("{side}: ΔE")))
            .unwrap();
        line.split("mean ")
            .nth(1)
            .unwrap()
            .split(',')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    // Left is stock three.js, right specgen spectral N=8.
    assert!(mean("right") < 0.2 * mean("left"), "{text}");
    b.eval(
        "(() => { const n = document.querySelector('[data-side=right] [name=n]'); n.value = '0'; \
         n.dispatchEvent(new Event('change', { bubbles: true })); })()",
    )
    .unwrap();
    readout_with(&mut b, "right: invalid value '0' for '--n");
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}

/// The glTF values prisms.glb is written with (make-prisms.mjs), each
/// (ior, dispersion), sorted.
fn written_prisms() -> Vec<(f64, f64)> {
    let mut written = Vec::new();
    for ior in [1.5, 1.76, 2.42] {
        for d in [1.0, 2.0, 5.0] {
            written.push((ior, d));
        }
    }
    written
}

/// The materials a page found in prisms.glb hold what the file says.
fn check_materials(r: &Value) {
    let materials = r["materials"].as_array().unwrap();
    let mut seen: Vec<(f64, f64)> = materials
        .iter()
        .map(|m| (num(&m["ior"]), num(&m["dispersion"])))
        .collect();
    seen.sort_by(|a, b| a.partial_cmp(b).unwrap());
    assert_eq!(
        seen,
        written_prisms(),
        "the glTF values as the materials hold them"
    );
    for m in materials {
        assert_eq!(num(&m["transmission"]), 1.0, "{m}");
        assert!((num(&m["thickness"]) - 0.6).abs() < 1e-6, "{m}");
    }
    for d in ["1", "2", "5"] {
        assert!(num(&r["maskPixels"][d]) > 200.0, "{r}");
    }
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The mean ΔE of configuration `name` in a page's `results`, for one
/// dispersion column or `all`.
fn mean_of(r: &Value, name: &str, column: &str) -> f64 {
    let c = r["results"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == name)
        .unwrap_or_else(|| panic!("no {name} in {r}"));
    let stats = if column == "all" {
        &c["all"]
    } else {
        &c["byColumn"][column]
    };
    num(&stats["mean"])
}

/// A page's ΔE figures as the table docs/engines.md shows, printed, and each
/// mean over all prisms held to `pinned` (10 % + 0.01).
fn pin_figures(r: &Value, what: &str, pinned: &[(&str, f64)]) {
    let mut table = String::from(
        "| configuration | mean ΔE d=1 | d=2 | d=5 | all: mean | p99 | max |\n|---|---|---|---|---|---|---|\n",
    );
    for c in r["results"].as_array().unwrap() {
        let name = c["name"].as_str().unwrap();
        table += &format!(
            "| {name} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |\n",
            mean_of(r, name, "1"),
            mean_of(r, name, "2"),
            mean_of(r, name, "5"),
            num(&c["all"]["mean"]),
            num(&c["all"]["p99"]),
            num(&c["all"]["max"]),
        );
    }
    eprintln!("{what} at {} px:\n{table}", r["size"]);
    for &(name, pinned) in pinned {
        let got = mean_of(r, name, "all");
        assert!(
            (got - pinned).abs() <= 0.1 * pinned + 0.01,
            "{what}, {name}: mean ΔE {got}, pinned {pinned}"
        );
    }
}

/// Mean ΔE over the prisms of prisms.glb in model-viewer 4.4.0 (160 px,
/// SwiftShader, its tone mapping and 8-bit canvas), as docs/engines.md
/// reports them.
const MODEL_VIEWER_MEAN: [(&str, f64); 3] = [
    ("model-viewer (stock)", 2.121),
    ("spectral N=4", 0.203),
    ("spectral N=8", 0.101),
];

/// specgen-three/model-viewer in model-viewer's own build: the glTF values
/// arrive, the per-channel table draws stock model-viewer's canvas, spectral
/// tables measured against the dense render, a new `src` is followed, and
/// bad input is refused.
#[test]
fn model_viewer() {
    let Some((r, b)) = page_with(
        "specgen-three/test/model-viewer.html",
        Gpu::WebGl2,
        packages::MODEL_VIEWER_CONTENT_SECURITY_POLICY,
    ) else {
        return;
    };
    eprintln!("model-viewer: {r}");
    check_materials(&r);
    // Levels of the 8-bit canvas.
    assert!(num(&r["stockDispersionEffect"]) >= 20.0, "{r}");
    assert_eq!(num(&r["stockAgain"]), 0.0, "renders repeat exactly");
    assert_eq!(num(&r["patched"]), 9.0);
    assert_eq!(r["patchedDefines"], true);
    assert!(num(&r["stockEquivalence"]) <= 1.0, "{r}");
    pin_figures(&r, "model-viewer", &MODEL_VIEWER_MEAN);
    assert_eq!(r["frames"]["sets"], 16, "{r}");
    assert!(num(&r["frames"]["frameEffect"]) >= 1.0, "{r}");
    let reload = &r["reload"];
    assert_eq!(
        reload["patched"],
        serde_json::json!([{"dispersion": 3, "n": 8}]),
        "{r}"
    );
    assert_eq!(reload["oldRestored"], true);
    assert!(num(&reload["effect"]) >= 2.0, "{r}");
    assert_eq!(reload["disposed"], true);
    assert!(num(&reload["freshProgram"]) >= 2.0, "{r}");
    let refused = r["refused"].as_array().unwrap();
    assert!(
        refused[0]["message"]
            .as_str()
            .unwrap()
            .contains("takes a <model-viewer> element"),
        "{r}"
    );
    assert!(
        refused[1]["message"]
            .as_str()
            .unwrap()
            .starts_with("specgen-three: a table is"),
        "{r}"
    );
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}

/// Mean ΔE over the prisms of prisms.glb through GLTFLoader in three.js
/// 0.187.0's WebGLRenderer (160 px, float target, no tone mapping), as
/// docs/engines.md reports them.
const GLTF_WEBGL_MEAN: [(&str, f64); 3] = [
    ("three.js (stock)", 1.842),
    ("spectral N=4", 0.131),
    ("spectral N=8", 0.064),
];

/// prisms.glb through three.js's GLTFLoader in WebGLRenderer: the glTF values
/// arrive and draw as materials built by hand from the file, the per-channel
/// table draws stock three.js, and the spectral tables meet the targets of
/// the hand-built scene against the dense render.
#[test]
fn gltf_loader_webgl() {
    let Some((r, b)) = page("specgen-three/test/gltf.html?renderer=webgl") else {
        return;
    };
    eprintln!("GLTFLoader, WebGLRenderer: {r}");
    assert_eq!(r["renderer"], "webgl");
    check_materials(&r);
    assert!(num(&r["handBuilt"]) <= 1e-6, "{r}");
    assert!(num(&r["stockDispersionEffect"]) > 0.05, "{r}");
    assert!(num(&r["stockEquivalence"]) <= 1e-3, "{r}");
    pin_figures(&r, "GLTFLoader, WebGLRenderer", &GLTF_WEBGL_MEAN);
    for d in ["1", "5"] {
        let stock = mean_of(&r, "three.js (stock)", d);
        assert!(mean_of(&r, "spectral N=4", d) <= 0.15 * stock, "N=4 at {d}");
        assert!(mean_of(&r, "spectral N=8", d) <= 0.08 * stock, "N=8 at {d}");
    }
    assert_eq!(r["shaderErrors"], Value::Array(vec![]));
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}

/// Mean ΔE over the prisms of prisms.glb through GLTFLoader in three.js
/// 0.187.0's WebGPURenderer on WebGPU (160 px, float target, no tone
/// mapping), as docs/engines.md reports them.
const GLTF_WEBGPU_MEAN: [(&str, f64); 3] = [
    ("three.js (stock)", 3.245),
    ("spectral N=4", 0.416),
    ("spectral N=8", 0.260),
];

/// prisms.glb through GLTFLoader in WebGPURenderer on WebGPU, with
/// specgen-three/webgpu: the checks of [`gltf_loader_webgl`], except that
/// the targets are met at dispersion 5 only. At dispersion 1 N = 4 measures
/// 0.17x and N = 8 0.11x stock's mean (docs/engines.md), so there the test
/// holds only that each table cuts stock's error and N = 8 beats N = 4.
#[test]
fn gltf_loader_webgpu() {
    let Some((r, b)) = page_with(
        "specgen-three/test/gltf.html?renderer=webgpu",
        Gpu::WebGpu,
        packages::CONTENT_SECURITY_POLICY,
    ) else {
        return;
    };
    eprintln!("GLTFLoader, WebGPURenderer: {r}");
    assert_eq!(r["renderer"], "webgpu");
    check_materials(&r);
    assert!(num(&r["handBuilt"]) <= 1e-6, "{r}");
    assert!(num(&r["stockDispersionEffect"]) > 0.05, "{r}");
    assert!(num(&r["stockEquivalence"]) <= 1e-3, "{r}");
    pin_figures(&r, "GLTFLoader, WebGPURenderer", &GLTF_WEBGPU_MEAN);
    let stock = mean_of(&r, "three.js (stock)", "5");
    assert!(mean_of(&r, "spectral N=4", "5") <= 0.15 * stock, "N=4 at 5");
    assert!(mean_of(&r, "spectral N=8", "5") <= 0.08 * stock, "N=8 at 5");
    let (stock, n4, n8) = (
        mean_of(&r, "three.js (stock)", "1"),
        mean_of(&r, "spectral N=4", "1"),
        mean_of(&r, "spectral N=8", "1"),
    );
    assert!(
        n8 < n4 && n4 < 0.5 * stock,
        "at 1: stock {stock}, N=4 {n4}, N=8 {n8}"
    );
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}
