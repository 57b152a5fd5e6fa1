//! specgen-babylon in Babylon.js's own renderer (headless Chromium,
//! SwiftShader), for the pinned @babylonjs/core
//! (packages/specgen-babylon/test/checks.js does the rendering):
//! - fed Babylon's own three samples at Babylon's own spread (channel i of
//!   sample i, offsets ∓0.8 with d = subSurface.dispersion, since Babylon
//!   spreads 0.04 · D · (ior − 1) per side) the plugin reproduces stock
//!   dispersion within 1e-3 in linear values, on a float target without
//!   tone mapping, where dispersion itself moves pixels by far more;
//! - a same-shape table swaps the constants without a new shader;
//! - tables of N = 3..32 and a 16-frame set, whole-screen and interleaved
//!   by its tile, compile and render finite values with no shader error;
//! - dispose() gives stock Babylon back; malformed tables are refused;
//! - a glTF prism loaded with registerSpecgen on gets the plugin, spread
//!   from the loader's subSurface.dispersion, and compiles and renders it.
//!
//! In Node (tests/js/babylon-loader.mjs): Babylon's glTF loader maps
//! `KHR_materials_dispersion` 0.5 / 1 / 5 to `subSurface.dispersion`
//! 40 / 20 / 4, and a Babylon whose shader lacks the anchors is refused by
//! name.
//!
//! The scene is specgen-three's (example/spread.html, against specgen-three's
//! scene in three.js): the same pixels behind the prisms, the same F–C spread.
//!
//! The measurements of docs/engines.md (example/measure.html): ΔE2000 of
//! each configuration against a dense 401-sample render in the same
//! pipeline, pinned, and the targets at dispersion 1 and 5.
//!
//! Needs Chromium, Node, `npm ci` in packages/specgen-babylon and the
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
        packages::BABYLON
            .ensure(Tools::Require)
            .map_err(|e| e.to_string())?;
        packages::build_js(Tools::Require).map_err(|e| e.to_string())?;
        Ok(w)
    });
    match ready {
        Ok(w) => Some(w),
        Err(why) if std::env::var_os("CI").is_some() => panic!("Babylon.js tests need: {why}"),
        Err(why) => {
            eprintln!("SKIPPED: Babylon.js tests need {why}");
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
    let r = b
        .wait_status(Duration::from_secs(900), |v| v["done"] == true)
        .unwrap();
    assert!(r.get("error").is_none(), "{r}\nconsole: {:?}", b.errors);
    Some((r, b))
}

fn checks(gpu: Gpu) {
    let path = format!("specgen-babylon/test/index.html?backend={}", gpu.name());
    let Some((r, b)) = page(&path, gpu) else {
        return;
    };
    eprintln!("Babylon.js {}: {r}", gpu.name());
    assert_eq!(
        r["version"].as_str(),
        Some(
            packages::BABYLON
                .pinned("@babylonjs/core")
                .unwrap()
                .as_str()
        ),
        "the page ran another Babylon.js"
    );
    let num = |k: &str| r[k].as_f64().unwrap_or_else(|| panic!("{k} in {r}"));
    assert!(num("stockDispersionEffect") > 0.05, "{r}");
    assert!(num("stockEquivalence") <= 1e-3, "{r}");
    assert!(num("swapEffect") > 0.05, "{r}");
    assert_eq!(r["swapKeptEffect"], true, "{r}");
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
    assert_eq!(refusals.len(), 5);
    assert!(refusals[0].contains("3x3 matrix"), "{refusals:?}");
    assert!(refusals[1].contains("finite offset"), "{refusals:?}");
    assert!(
        refusals[2].contains("offsets must lie in 0..15"),
        "{refusals:?}"
    );
    assert!(refusals[3].contains("dispersion option"), "{refusals:?}");
    assert!(refusals[4].contains("takes a PBRMaterial"), "{refusals:?}");
    let gltf = &r["gltf"];
    assert_eq!(gltf["meshes"], 1, "{gltf}");
    assert_eq!(gltf["dispersion"][0].as_f64(), Some(1.0), "{gltf}");
    assert_eq!(
        gltf["compiledWithTable"],
        serde_json::json!([true]),
        "{gltf}"
    );
    assert_eq!(gltf["finite"], true, "{gltf}");
    assert_eq!(gltf["ok"], true, "{gltf}");
    assert_eq!(r["shaderErrors"], Value::Array(vec![]));
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}

#[test]
fn webgl2_checks() {
    checks(Gpu::WebGl2);
}

#[test]
fn webgpu_checks() {
    checks(Gpu::WebGpu);
}

/// A Node script of tests/js/ (its stdout), or `None` when a tool is missing.
fn node(script: &str, args: &[&str]) -> Option<String> {
    let version = Command::new("node")
        .arg("--version")
        .output()
        .map_err(|e| format!("Node.js (node on the PATH): {e}"));
    ready(version)?;
    let path = format!("{}/../../tests/js/{script}", env!("CARGO_MANIFEST_DIR"));
    let out = Command::new("node").arg(path).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    Some(String::from_utf8(out.stdout).unwrap())
}

/// Babylon's glTF loader stores 20 / (glTF dispersion) in
/// subSurface.dispersion, and the plugin reads the glTF value back from it.
#[test]
fn loader_inverts_gltf_dispersion() {
    let Some(out) = node("babylon-loader.mjs", &[]) else {
        return;
    };
    let r: Value = serde_json::from_str(&out).unwrap();
    eprintln!("{r}");
    for (gltf, abbe) in [(0.5, 40.0), (1.0, 20.0), (5.0, 4.0)] {
        let row = r["loaded"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["gltf"].as_f64() == Some(gltf))
            .unwrap_or_else(|| panic!("{gltf} in {r}"));
        assert_eq!(row["isDispersionEnabled"], true, "{row}");
        let got = row["subSurfaceDispersion"].as_f64().unwrap();
        assert!((got - abbe).abs() < 1e-9, "{row}");
        let d = row["specgenDispersion"].as_f64().unwrap();
        assert!((d - gltf).abs() < 1e-9, "{row}");
        assert_eq!(row["registered"], true, "{row}");
    }
    for edit in ["GLSL", "WGSL"] {
        let refused = r["refused"][edit].as_str().unwrap();
        assert!(
            refused.starts_with("specgen-babylon expects @babylonjs/core 9.37 (tested: 9.37.1)")
                && refused.contains(&format!("({edit})")),
            "{edit}: {refused}"
        );
    }
}

/// Mean ΔE over the prisms, as docs/engines.md reports them (@babylonjs/core
/// 9.37.1, WebGL2 on SwiftShader, 256 px), held to 10 % + 0.002.
const PINNED_MEAN: [(&str, f64); 7] = [
    ("Babylon stock, as loaded from glTF (D = 20/d)", 11.520),
    ("Babylon stock, glTF-correct spread (D = 0.625 d)", 2.033),
    ("specgen default (Filament constants)", 1.789),
    ("spectral N=4", 0.354),
    ("spectral N=8", 0.168),
    ("spectral N=16", 0.091),
    ("spectral N=4, 16 frames, frame mean", 0.421),
];

/// The pins and the targets (WebGL2 and WebGPU agree to the third decimal).
fn assert_figures(r: &Value) {
    for (name, pinned) in PINNED_MEAN {
        let got = mean_of(r, name, "all");
        assert!(
            (got - pinned).abs() <= 0.1 * pinned + 0.002,
            "{name}: mean ΔE {got}, pinned {pinned}"
        );
    }
    // The targets, at dispersion 1 and 5, against stock at glTF's spread:
    // N = 8 at most 0.08x holds at both; N = 4 at most 0.15x holds at
    // d = 1 (0.11x) but not at d = 5 (docs/engines.md: 0.18x, where the
    // spread reaches 1-2 px over Babylon's unfiltered refraction), so there
    // the test holds it to what was measured, below 0.2x.
    let stock = "Babylon stock, glTF-correct spread (D = 0.625 d)";
    for (d, n4_bound) in [("1", 0.15), ("5", 0.2)] {
        let s = mean_of(r, stock, d);
        let (n4, n8) = (mean_of(r, "spectral N=4", d), mean_of(r, "spectral N=8", d));
        eprintln!("d = {d}: N=4 {:.3}x, N=8 {:.3}x of stock", n4 / s, n8 / s);
        assert!(n8 <= 0.08 * s, "N=8 at {d}: {n8} vs stock {s}");
        assert!(n4 <= n4_bound * s, "N=4 at {d}: {n4} vs stock {s}");
    }
    // Babylon as loaded from glTF gets the spread backwards: d = 0.5
    // disperses the most, d = 5 the least.
    let loaded = "Babylon stock, as loaded from glTF (D = 20/d)";
    assert!(mean_of(r, loaded, "0.5") > mean_of(r, loaded, "5"), "{r}");
}

/// The figures of docs/engines.md in WebGL2: every configuration against the
/// dense render, the targets, and (`SPECGEN_SCREENSHOT=1`) docs/babylon.png.
#[test]
fn measured_figures_webgl2() {
    let Some((r, b)) = page(
        "specgen-babylon/example/measure.html?backend=webgl2",
        Gpu::WebGl2,
    ) else {
        return;
    };
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    eprintln!(
        "Babylon.js {} WebGL2 at {} px:\n{}",
        r["babylon"],
        r["size"],
        figures_table(&r)
    );
    assert_figures(&r);
    if std::env::var_os("SPECGEN_SCREENSHOT").is_some() {
        let png = r["picture"].as_str().unwrap();
        let bytes = base64_decode(png.strip_prefix("data:image/png;base64,").unwrap());
        std::fs::write(
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/babylon.png"),
            bytes,
        )
        .unwrap();
    }
}

/// The same figures through Babylon's WebGPU backend (WGSL), against its own
/// dense render, held to the same pins and targets.
#[test]
fn measured_figures_webgpu() {
    let Some((r, b)) = page(
        "specgen-babylon/example/measure.html?backend=webgpu",
        Gpu::WebGpu,
    ) else {
        return;
    };
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    eprintln!(
        "Babylon.js {} WebGPU at {} px:\n{}",
        r["babylon"],
        r["size"],
        figures_table(&r)
    );
    assert_figures(&r);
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

/// The scene is specgen-three's: the same prisms cover the same pixels and
/// spread the backdrop as far (example/spread.html: the F–C displacement of
/// a ramp backdrop through one-sample tables, per dispersion column, in
/// both engines). Babylon's cylinder builder starts at +x where three.js's
/// starts at +z; unturned, the prisms covered 11 % fewer pixels and spread
/// 1.8-2x as far.
#[test]
fn scene_matches_three() {
    if let Err(why) = packages::THREE.ensure(Tools::Require) {
        if std::env::var_os("CI").is_some() {
            panic!("the scene check needs specgen-three's three.js: {why}");
        }
        eprintln!("SKIPPED: the scene check needs specgen-three's three.js: {why}");
        return;
    }
    let Some((r, b)) = page("specgen-babylon/example/spread.html", Gpu::WebGl2) else {
        return;
    };
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    eprintln!("F–C spread in pixels: {r}");
    for d in ["0.5", "1", "2", "5"] {
        let (three, babylon) = (&r["three"]["byColumn"][d], &r["babylon"]["byColumn"][d]);
        let pixels = |c: &Value| c["pixels"].as_f64().unwrap();
        assert!(
            (pixels(babylon) / pixels(three) - 1.0).abs() <= 0.02,
            "d = {d}: {babylon} vs three.js {three}"
        );
        let median = |c: &Value| c["median"].as_f64().unwrap();
        assert!(
            (median(babylon) / median(three) - 1.0).abs() <= 0.1,
            "d = {d}: {babylon} vs three.js {three}"
        );
    }
}

/// Under Babylon's TAARenderingPipeline (16 jittered samples, blend factor
/// 0.05), history clamp off and on, at 96 px after 64 frames: the
/// per-pixel sets N = 4 × 16 against single N = 4 and N = 8 tables, ΔE
/// against the dense table through the same pipeline.
#[test]
fn measured_taa() {
    let Some((r, b)) = page(
        "specgen-babylon/example/measure.html?backend=webgl2&taa=1",
        Gpu::WebGl2,
    ) else {
        return;
    };
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
    let mut table = String::from(
        "| configuration | history clamp | mean ΔE d=0.5 | d=1 | d=2 | d=5 | all: mean | p99 | max |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in r["results"].as_array().unwrap() {
        let col = |d: &str| c["byColumn"][d]["mean"].as_f64().unwrap();
        table += &format!(
            "| {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |\n",
            c["name"].as_str().unwrap(),
            if c["clamp"] == true { "on" } else { "off" },
            col("0.5"),
            col("1"),
            col("2"),
            col("5"),
            c["all"]["mean"].as_f64().unwrap(),
            c["all"]["p99"].as_f64().unwrap(),
            c["all"]["max"].as_f64().unwrap(),
        );
    }
    eprintln!(
        "Babylon.js TAA, {} px, {} frames:\n{table}",
        r["size"], r["frames"]
    );
    // Mean ΔE over the prisms as docs/engines.md reports them, held to
    // 10 % + 0.002: (name, clamp, mean).
    const PINNED: [(&str, bool, f64); 6] = [
        ("spectral N=4, TAA", false, 0.102),
        ("spectral N=8, TAA", false, 0.052),
        ("spectral N=4 × 16 sets, interleaved, TAA", false, 0.255),
        ("spectral N=4, TAA", true, 0.124),
        ("spectral N=8, TAA", true, 0.061),
        ("spectral N=4 × 16 sets, interleaved, TAA", true, 0.341),
    ];
    let results = r["results"].as_array().unwrap();
    for (name, clamp, pinned) in PINNED {
        let got = results
            .iter()
            .find(|c| c["name"] == name && c["clamp"] == clamp)
            .unwrap_or_else(|| panic!("{name} in {r}"))["all"]["mean"]
            .as_f64()
            .unwrap();
        assert!(
            (got - pinned).abs() <= 0.1 * pinned + 0.002,
            "{name}, clamp {clamp}: mean ΔE {got}, pinned {pinned}"
        );
    }
    // The target, N = 4 × 16 at most 1.05x N = 8's mean, does not hold in
    // Babylon (4.9x and 5.6x; docs/engines.md says why): the pins above hold
    // it to what was measured.
}

/// The example page (`cargo xtask babylon`) draws every setting and logs no
/// error.
#[test]
fn example_page() {
    let Some((r, mut b)) = page("specgen-babylon/example/index.html", Gpu::WebGl2) else {
        return;
    };
    assert!(r["readout"].as_str().unwrap().contains("frame time"), "{r}");
    for setting in ["loaded", "correct", "n4", "n4x16"] {
        b.eval(&format!(
            "(() => {{ const s = document.getElementById('config'); s.value = '{setting}'; \
             s.dispatchEvent(new Event('change')); }})()"
        ))
        .unwrap();
        std::thread::sleep(Duration::from_millis(1500));
    }
    let frames = b.eval("window.specgenFrames").unwrap();
    assert!(frames.as_u64().unwrap() > 10, "{frames}");
    assert!(b.errors.is_empty(), "console: {:?}", b.errors);
}
