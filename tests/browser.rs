//! The playground in a real browser: headless Chromium, WebGPU through
//! SwiftShader's Vulkan and WebGL2, driven over the DevTools protocol.
//!
//! Each backend gets one browser (a fresh profile) that loads the page for
//! several addresses and checks what the page promises: `#status` ready with
//! the backend asked for, the GPU matching the library's CPU model of its
//! shader within 1e-3 (`verify`), the code panel byte for byte what the
//! `specgen` binary prints for the same flags, refusals worded as the binary
//! words them while the last good render stays, and no error on the console.
//!
//! Needs Chromium and the site's tools (the wasm32 target and wasm-bindgen-cli
//! at Cargo.lock's version): with `CI` set a missing one fails the test,
//! otherwise the test says what is missing and passes without running.
//! `SPECGEN_SCREENSHOT=1` also writes the README's picture, docs/playground.png.

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;
use std::time::Duration;
use xtask::browser::{Browser, Gpu, find_chromium};
use xtask::serve::Server;
use xtask::site::{self, Tools};

/// Longest wait for one render (SwiftShader draws on the CPU).
const READY_TIMEOUT: Duration = Duration::from_secs(120);

struct Site {
    url: String,
    chromium: PathBuf,
    _server: Server,
}

/// The built site, served; `None` (after saying why) when a tool is missing
/// outside CI.
fn site() -> Option<&'static Site> {
    static SITE: OnceLock<Result<Site, String>> = OnceLock::new();
    let site = SITE.get_or_init(|| {
        let chromium =
            find_chromium().ok_or("no Chromium on the PATH (Debian: apt-get install chromium)")?;
        let dist = site::build(Tools::Require).map_err(|e| e.to_string())?;
        let server = Server::start(&dist, 0).map_err(|e| e.to_string())?;
        Ok(Site {
            url: server.url(),
            chromium,
            _server: server,
        })
    });
    match site {
        Ok(site) => Some(site),
        Err(why) if std::env::var_os("CI").is_some() => panic!("browser tests need: {why}"),
        Err(why) => {
            eprintln!("SKIPPED: browser tests need {why}");
            None
        }
    }
}

/// What `specgen ARGS` prints; it must succeed.
fn cli(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_specgen"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "specgen {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The line `specgen ARGS` refuses them with, without its `specgen: `.
fn cli_refusal(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_specgen"))
        .args(args)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "specgen {args:?} was not refused"
    );
    let stderr = String::from_utf8(out.stderr).unwrap();
    stderr
        .trim_end()
        .strip_prefix("specgen: ")
        .unwrap_or_else(|| panic!("{stderr}"))
        .to_string()
}

/// Pages that render, with the flags that give the same constants. Between
/// them: N = 3, 4, 8, 32, both methods, 1 and 4 frames, both IOR helpers and
/// every output format.
const CASES: &[(&str, &[&str])] = &[
    (
        "n=3&format=glsl&snippet",
        &["--n", "3", "--format", "glsl", "--snippet"],
    ),
    ("", &[]),
    (
        "n=8&method=spectral&format=wgsl&snippet",
        &[
            "--n",
            "8",
            "--method",
            "spectral",
            "--format",
            "wgsl",
            "--snippet",
        ],
    ),
    (
        "n=4&method=spectral&material=N-SF11&frames=4&format=json&gltf-dispersion=0.6",
        &[
            "--n",
            "4",
            "--method",
            "spectral",
            "--material",
            "N-SF11",
            "--frames",
            "4",
            "--format",
            "json",
        ],
    ),
    (
        "n=8&mode=gaussian&min=400&max=700&format=hlsl&debug&snippet",
        &[
            "--n",
            "8",
            "--mode",
            "gaussian",
            "--min",
            "400",
            "--max",
            "700",
            "--format",
            "hlsl",
            "--debug",
            "--snippet",
        ],
    ),
    (
        "n=32&method=spectral&frames=4&format=msl&snippet&reference-line=d",
        &[
            "--n",
            "32",
            "--method",
            "spectral",
            "--frames",
            "4",
            "--reference-line",
            "d",
            "--format",
            "msl",
            "--snippet",
        ],
    ),
    (
        "n=4&mode=linear&cmf=cie1964&no-correct&format=cpp&snippet&background=judging",
        &[
            "--n",
            "4",
            "--mode",
            "linear",
            "--cmf",
            "cie1964",
            "--no-correct",
            "--format",
            "cpp",
            "--snippet",
        ],
    ),
    (
        "n=32&method=spectral&basis=fitted&format=rust&snippet&spread=48",
        &[
            "--n",
            "32",
            "--method",
            "spectral",
            "--basis",
            "fitted",
            "--format",
            "rust",
            "--snippet",
        ],
    ),
];

/// Refusals, as control changes after a good render: (control, value, the
/// flags the binary refuses).
const REFUSALS: &[(&str, &str, &[&str])] = &[
    ("c-n", "0", &["--n", "0"]),
    ("c-n", "5", &["--n", "5"]),
    ("c-frames", "4", &["--frames", "4"]),
];

fn status(b: &mut Browser) -> Value {
    b.wait_ready(READY_TIMEOUT).unwrap()
}

fn set_control(b: &mut Browser, id: &str, value: &str) {
    b.eval(&format!(
        "(() => {{ const e = document.getElementById({id}); e.value = {value}; \
         e.dispatchEvent(new Event('change')); }})()",
        id = Value::from(id),
        value = Value::from(value)
    ))
    .unwrap();
}

fn timings(b: &mut Browser) -> (f64, f64) {
    let v = b
        .eval("[document.getElementById('timings').dataset.gpuMs, document.getElementById('timings').dataset.cpuMs]")
        .unwrap();
    let ms = |i: usize| {
        v[i].as_str()
            .and_then(|s| s.parse().ok())
            .unwrap_or(f64::NAN)
    };
    (ms(0), ms(1))
}

fn check_backend(gpu: Gpu) {
    let Some(site) = site() else { return };
    let mut b = Browser::launch(&site.chromium, gpu, (1400, 1000)).unwrap();
    let backend = gpu.name();
    for (query, args) in CASES {
        let url = format!(
            "{}?{query}{}backend={backend}&verify",
            site.url,
            if query.is_empty() { "" } else { "&" }
        );
        b.navigate(&url).unwrap();
        let s = status(&mut b);
        assert_eq!(s["error"], Value::Null, "{url}: {s}");
        assert_eq!(s["backend"], backend, "{url}");
        let mean = s["mean_delta_e"].as_f64().unwrap_or(f64::NAN);
        assert!(mean.is_finite() && mean > 0.0, "{url}: mean ΔE {mean}");
        let diff = s["gpu_cpu_max_abs_diff"].as_f64().unwrap_or(f64::NAN);
        assert!(diff <= 1e-3, "{url}: GPU vs CPU model {diff}");
        let live = b.eval("specgenLiveAgreement()").unwrap();
        let (over, pixels) = (
            live["pixels_over"].as_u64().unwrap(),
            live["pixels"].as_u64().unwrap(),
        );
        assert!(
            pixels > 0 && over * 1000 < pixels,
            "{url}: the live render is not the model's: {live}"
        );
        let code = b.text_of("code").unwrap().unwrap();
        assert_eq!(
            code,
            cli(args),
            "{url}: the code panel is not the binary's output"
        );
        let command = b.text_of("command").unwrap().unwrap();
        let expected = std::iter::once("specgen")
            .chain(args.iter().copied())
            .collect::<Vec<_>>()
            .join(" ");
        assert_eq!(command, expected, "{url}");
        eprintln!(
            "{backend} {query:?}: mean ΔE {mean:.4}, bench GPU vs CPU model {diff:.3e}, live: {over} of {pixels} pixels beyond 1e-3"
        );
    }

    // Changes within the page: render time per change, then refusals that
    // keep the last good render.
    b.navigate(&format!("{}?method=spectral&backend={backend}", site.url))
        .unwrap();
    status(&mut b);
    for n in ["4", "8", "32", "4"] {
        set_control(&mut b, "c-n", n);
        let s = status(&mut b);
        assert_eq!(s["error"], Value::Null, "n = {n}: {s}");
        let (gpu_ms, cpu_ms) = timings(&mut b);
        eprintln!(
            "{backend} change to N = {n} (spectral, 512x512): GPU {gpu_ms:.1} ms, CPU truth + ΔE {cpu_ms:.1} ms"
        );
    }
    set_control(&mut b, "c-method", "diagonal");
    let good = status(&mut b);
    assert_eq!(good["error"], Value::Null, "{good}");
    let code = b.text_of("code").unwrap().unwrap();
    assert_eq!(code, cli(&[]), "back to the defaults");
    for (control, value, args) in REFUSALS {
        set_control(&mut b, control, value);
        let s = status(&mut b);
        assert_eq!(s["error"], cli_refusal(args), "{control} = {value}");
        assert_eq!(
            s["mean_delta_e"], good["mean_delta_e"],
            "the last good render stays"
        );
        assert_eq!(
            b.text_of("code").unwrap().unwrap(),
            code,
            "the last good code stays"
        );
        assert_eq!(
            b.text_of("error").unwrap().unwrap(),
            format!("specgen: {}", s["error"].as_str().unwrap())
        );
        // Back to the good value.
        set_control(&mut b, control, if *control == "c-n" { "4" } else { "1" });
        assert_eq!(status(&mut b)["error"], Value::Null);
    }
    // An empty range is refused in every mode, as the binary does.
    b.navigate(&format!("{}?min=700&max=400&backend={backend}", site.url))
        .unwrap();
    let s = status(&mut b);
    assert_eq!(s["error"], cli_refusal(&["--min", "700", "--max", "400"]));

    if gpu == Gpu::WebGpu {
        b.navigate(&format!(
            "{}?n=8&method=spectral&format=wgsl&snippet&backend={backend}",
            site.url
        ))
        .unwrap();
        status(&mut b);
        let png = b.screenshot(1400).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        std::fs::write(root.join("target").join("playground.png"), &png).unwrap();
        if std::env::var_os("SPECGEN_SCREENSHOT").is_some() {
            std::fs::write(root.join("docs").join("playground.png"), &png).unwrap();
        }
    }
    assert!(
        b.errors.is_empty(),
        "the console shows errors: {:#?}",
        b.errors
    );
    for w in &b.warnings {
        eprintln!("{backend} console warning: {w}");
    }
}

#[test]
fn the_page_renders_and_verifies_with_webgpu() {
    check_backend(Gpu::WebGpu);
}

#[test]
fn the_page_renders_and_verifies_with_webgl2() {
    check_backend(Gpu::WebGl2);
}
