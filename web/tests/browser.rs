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
//! Beside that: the phone and desktop layouts (no element wider than a
//! 390 px window, the pictures side by side above the fold at 1280 × 800), the
//! page without any GPU interface, addresses with tracking keys and bad first
//! addresses, tables too large for shader constants and settings that would
//! freeze a tab, a lost GPU device, Back and Forward, and no Content Security
//! Policy violation anywhere.
//!
//! Needs Chromium and the site's tools (the wasm32 target and wasm-bindgen-cli
//! at Cargo.lock's version): with `CI` set a missing one fails the test,
//! otherwise the test says what is missing and passes without running.
//! `SPECGEN_SCREENSHOT=1` also writes the pictures of docs/playground.md
//! (docs/playground.png, the whole page at 1280 px; docs/playground-390.png;
//! docs/playground-1280.png, the first 800 px).

use serde_json::Value;
use std::path::PathBuf;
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
    let out = xtask::binary::command().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "specgen {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The line `specgen ARGS` refuses them with, without its `specgen: `.
fn cli_refusal(args: &[&str]) -> String {
    let out = xtask::binary::command().args(args).output().unwrap();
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
        // A box average: 44 frames of TAA at 128 matrices would pass the
        // page's budget on SwiftShader.
        "n=32&method=spectral&frames=4&format=msl&snippet&reference-line=d&box",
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

/// A working space other than sRGB: the background is brought into it and
/// the picture back to sRGB for display, as an engine does.
const P3_CASE: (&str, &[&str]) = (
    "n=8&method=spectral&colour-space=display-p3&format=glsl",
    &[
        "--n",
        "8",
        "--method",
        "spectral",
        "--colour-space",
        "display-p3",
        "--format",
        "glsl",
    ],
);

/// Refusals, as control changes after a good render: (control, value, the
/// flags the binary refuses).
const REFUSALS: &[(&str, &str, &[&str])] =
    &[("c-n", "0", &["--n", "0"]), ("c-n", "5", &["--n", "5"])];

fn status(b: &mut Browser) -> Value {
    b.wait_ready(READY_TIMEOUT).unwrap()
}

/// Records every Content Security Policy violation of a document in
/// `window.specgenViolations`, before the page's own scripts run.
const WATCH_CSP: &str = "window.specgenViolations = []; \
    document.addEventListener('securitypolicyviolation', (e) => \
    window.specgenViolations.push(e.violatedDirective + ' ' + e.blockedURI + ' ' + (e.target && e.target.nodeName) + ' ' + e.sample + ' ' + e.sourceFile + ':' + e.lineNumber));";

/// A browser for `gpu` that records CSP violations.
fn browser(site: &Site, gpu: Gpu, size: (u32, u32)) -> Browser {
    let mut b = Browser::launch(&site.chromium, gpu, size).unwrap();
    b.before_each_document(WATCH_CSP).unwrap();
    b
}

/// One browser at a time: SwiftShader rasterises on the CPU, and several at
/// once would only slow each other (and their timings) down.
fn one_at_a_time() -> std::sync::MutexGuard<'static, ()> {
    static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    SERIAL
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// The page must have run without a CSP violation and without a console error.
fn assert_clean(b: &mut Browser, what: &str) {
    let violations = b.eval("window.specgenViolations").unwrap();
    assert_eq!(violations, serde_json::json!([]), "{what}: CSP violations");
    assert!(
        b.errors.is_empty(),
        "{what}: the console shows errors: {:#?}",
        b.errors
    );
}

/// Load `query` and wait until the page is ready.
fn load(b: &mut Browser, site: &Site, query: &str) -> Value {
    b.navigate(&format!("{}?{query}", site.url)).unwrap();
    status(b)
}

/// Wait for the render after the one `before` reported.
fn next_render(b: &mut Browser, before: &Value) -> Value {
    let count = before["renders"].as_u64().unwrap();
    b.wait_status(READY_TIMEOUT, |s| {
        s["ready"] == true && s["renders"].as_u64().is_some_and(|n| n > count)
    })
    .unwrap()
}

fn visible(b: &mut Browser, id: &str) -> bool {
    b.eval(&format!(
        "(() => {{ const e = document.getElementById({}); return !!e && !e.hidden && e.getClientRects().length > 0; }})()",
        Value::from(id)
    ))
    .unwrap()
        == true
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
    let _serial = one_at_a_time();
    let backend = gpu.name();

    // Time to ready, cold: a fresh browser's first load of the defaults.
    let mut b = browser(site, gpu, (1400, 1000));
    let started = std::time::Instant::now();
    let s = load(&mut b, site, &format!("backend={backend}"));
    let polled = started.elapsed().as_secs_f64() * 1e3;
    assert_eq!(s["error"], Value::Null, "{s}");
    assert_eq!(s["gpu"], Value::Null, "{s}");
    let ready_ms = b
        .eval("Number(document.getElementById('timings').dataset.readyMs)")
        .unwrap();
    eprintln!(
        "{backend} time to ready, cold: {ready_ms} ms after navigation start ({polled:.0} ms from the navigate command)"
    );

    for (query, args) in CASES.iter().chain([&P3_CASE]) {
        let url = format!(
            "{}?{query}{}backend={backend}&verify",
            site.url,
            if query.is_empty() { "" } else { "&" }
        );
        b.navigate(&url).unwrap();
        let s = status(&mut b);
        assert_eq!(s["error"], Value::Null, "{url}: {s}");
        assert_eq!(s["gpu"], Value::Null, "{url}: {s}");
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
            pixels > 0 && over * live_bound(&s) < pixels,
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
    // What spectral does not read is disabled and stays off the command line.
    assert_eq!(
        b.eval("document.getElementById('c-mode').disabled")
            .unwrap(),
        true
    );
    set_control(&mut b, "c-method", "diagonal");
    let good = status(&mut b);
    assert_eq!(good["error"], Value::Null, "{good}");
    assert_eq!(
        b.eval("document.getElementById('c-mode').disabled")
            .unwrap(),
        false
    );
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
        assert!(visible(&mut b, "error"));
        // Back to the good value.
        set_control(&mut b, control, "4");
        assert_eq!(status(&mut b)["error"], Value::Null);
    }
    // Frames are disabled under diagonal; an address that sets them anyway
    // is refused as the binary refuses them.
    let s = load(&mut b, site, &format!("frames=4&backend={backend}"));
    assert_eq!(s["error"], cli_refusal(&["--frames", "4"]));
    // An empty range is refused in every mode, as the binary does.
    let s = load(&mut b, site, &format!("min=700&max=400&backend={backend}"));
    assert_eq!(s["error"], cli_refusal(&["--min", "700", "--max", "400"]));

    check_addresses(&mut b, site, backend);
    check_history(&mut b, site, backend);
    check_large_tables(&mut b, site, backend);
    check_lost_device(&mut b, site, backend);

    assert_clean(&mut b, backend);
    for w in &b.warnings {
        eprintln!("{backend} console warning: {w}");
    }
}

/// Tracking keys, a bad first address and a very long value.
fn check_addresses(b: &mut Browser, site: &Site, backend: &str) {
    let s = load(
        b,
        site,
        &format!("n=3&fbclid=IwAR0abc&utm_source=share&backend={backend}"),
    );
    assert_eq!(s["error"], Value::Null, "tracking keys are ignored: {s}");
    assert_eq!(b.text_of("code").unwrap().unwrap(), cli(&["--n", "3"]));
    assert!(visible(b, "ignored"));
    let notice = b.text_of("ignored").unwrap().unwrap();
    assert!(
        notice.contains("fbclid") && notice.contains("utm_source"),
        "{notice}"
    );
    // A bad first address: the error above the defaults' render.
    let s = load(b, site, &format!("n=0&backend={backend}"));
    assert_eq!(s["error"], cli_refusal(&["--n", "0"]));
    assert!(
        s["mean_delta_e"].as_f64().is_some_and(|m| m > 0.0),
        "the defaults are drawn: {s}"
    );
    assert_eq!(s["gpu"], Value::Null, "{s}");
    assert_eq!(b.text_of("code").unwrap().unwrap(), cli(&[]));
    assert!(visible(b, "error"));
    assert!(!b.text_of("caption").unwrap().unwrap().is_empty());
    // A bad page key is refused before any GPU set-up, the defaults drawn.
    let s = load(b, site, "backend=foo");
    assert_eq!(
        s["error"],
        "invalid value 'foo' for backend (allowed: auto, webgpu, webgl2)"
    );
    assert!(s["mean_delta_e"].as_f64().is_some(), "{s}");
    // A 100 kB value is cut in the message as the binary cuts it.
    let long = "7".repeat(100_000);
    let s = load(b, site, &format!("min={long}&backend={backend}"));
    assert_eq!(s["error"], cli_refusal(&["--min", &long]));
    assert!(s["error"].as_str().unwrap().len() < 200, "{s}");
}

/// Back and Forward move through settings and restore them.
fn check_history(b: &mut Browser, site: &Site, backend: &str) {
    let spectral = |n: &'static str| ["--n", n, "--method", "spectral"];
    let first = load(b, site, &format!("n=8&method=spectral&backend={backend}"));
    set_control(b, "c-n", "3");
    let second = next_render(b, &first);
    assert_eq!(second["error"], Value::Null);
    set_control(b, "c-format", "wgsl");
    let third = next_render(b, &second);
    let with_wgsl = [&spectral("3")[..], &["--format", "wgsl"]].concat();
    assert_eq!(b.text_of("code").unwrap().unwrap(), cli(&with_wgsl));
    b.eval("history.back()").unwrap();
    let back = next_render(b, &third);
    assert_eq!(back["error"], Value::Null);
    assert_eq!(b.text_of("code").unwrap().unwrap(), cli(&spectral("3")));
    assert_eq!(
        b.eval("document.getElementById('c-format').value").unwrap(),
        "text"
    );
    b.eval("history.back()").unwrap();
    let back = next_render(b, &back);
    assert_eq!(b.text_of("code").unwrap().unwrap(), cli(&spectral("8")));
    assert_eq!(b.eval("document.getElementById('c-n').value").unwrap(), "8");
    b.eval("history.forward()").unwrap();
    next_render(b, &back);
    assert_eq!(b.text_of("code").unwrap().unwrap(), cli(&spectral("3")));
    assert_eq!(
        b.eval("location.search").unwrap(),
        format!("?n=3&method=spectral&backend={backend}")
    );
}

/// Tables past the shader compiler's limit, a render that would take minutes
/// on a software rasteriser, and the largest setting: each is said, the code
/// is complete (or offered whole as a download), and the next small setting
/// draws on the GPU again without a reload.
fn check_large_tables(b: &mut Browser, site: &Site, backend: &str) {
    // Past the compiler's limit for constants (1365 matrices in Tint, 1820 in
    // ANGLE) the page compiles the buffer form, which this browser takes; on
    // SwiftShader 2048 matrices over 128 frames would take minutes, so the
    // live render is refused before any work, the CPU model shown, the code
    // complete.
    let args = ["--n", "16", "--frames", "128", "--method", "spectral"];
    let s = load(
        b,
        site,
        &format!("n=16&frames=128&method=spectral&backend={backend}"),
    );
    assert_eq!(s["error"], Value::Null, "{s}");
    let why = s["gpu"].as_str().unwrap_or_default();
    assert!(
        why.contains("2048 matrices") && why.contains("rasterises on the CPU"),
        "{s}"
    );
    assert!(visible(b, "gpu-notice"));
    assert_eq!(b.text_of("label-live").unwrap().unwrap(), "CPU model");
    assert_eq!(b.text_of("code").unwrap().unwrap(), cli(&args));
    assert_eq!(
        b.eval("specgenCompileCheck()").unwrap(),
        Value::Null,
        "{backend} compiles the buffer form of 2048 matrices"
    );
    // In a shader format the code panel is the buffer form the command line
    // writes with --data, and the data downloads as the binary writes it.
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("specgen-data.bin");
    let wgsl = [&args[..], &["--format", "wgsl"]].concat();
    load(
        b,
        site,
        &format!("n=16&frames=128&method=spectral&format=wgsl&backend={backend}"),
    );
    assert_eq!(
        b.text_of("command").unwrap().unwrap(),
        "specgen --n 16 --method spectral --frames 128 --format wgsl --data specgen-data.bin"
    );
    let code = cli(&[&wgsl[..], &["--data", data.to_str().unwrap()]].concat());
    assert_eq!(b.text_of("code").unwrap().unwrap(), code);
    assert!(visible(b, "download-data"));
    let bytes = b
        .eval("Array.from(specgenPlayground().tableData())")
        .unwrap();
    let bytes: Vec<u8> = serde_json::from_value(bytes).unwrap();
    assert_eq!(
        bytes,
        std::fs::read(&data).unwrap(),
        "the page's data is the binary's"
    );
    // Past the page's limits, the compiler's own refusal is said clearly, not
    // drawn broken.
    b.eval("for (const l of Object.values(specgenLimits)) { l.matrices = 1e9; l.software.budgetSeconds = 1e9; l.software.frameSeconds = 1e9; }")
        .unwrap();
    set_control(b, "c-n", "17");
    let s = next_render(b, &s);
    assert_eq!(s["error"], Value::Null, "{s}");
    let why = s["gpu"].as_str().unwrap_or_default();
    assert!(
        why.contains("did not compile") && why.contains("2176 matrices"),
        "{s}"
    );
    assert_eq!(b.text_of("label-live").unwrap().unwrap(), "CPU model");
    // N = 16 over 64 frames compiles, but SwiftShader would take minutes:
    // refused before any work, with the reason.
    let started = std::time::Instant::now();
    let s = load(
        b,
        site,
        &format!("n=16&frames=64&method=spectral&backend={backend}"),
    );
    let seconds = started.elapsed().as_secs_f64();
    eprintln!(
        "{backend} n=16&frames=64: {seconds:.1} s to ready; gpu: {}",
        s["gpu"]
    );
    assert_eq!(s["error"], Value::Null, "{s}");
    let why = s["gpu"].as_str().unwrap_or_default();
    assert!(
        why.contains("rasterises on the CPU") && why.contains("1024 matrices"),
        "{s}"
    );
    // The code panel shows at most 2 MiB; the download has it all.
    let args = ["--n", "1024", "--frames", "16", "--method", "spectral"];
    let s = load(
        b,
        site,
        &format!("n=1024&frames=16&method=spectral&backend={backend}"),
    );
    assert_eq!(s["error"], Value::Null, "{s}");
    let shown = b
        .eval("[document.getElementById('code').textContent.length, Number(document.getElementById('code').dataset.truncated)]")
        .unwrap();
    let (shown, total) = (shown[0].as_u64().unwrap(), shown[1].as_u64().unwrap());
    let full = cli(&args);
    assert_eq!(
        full.len() as u64,
        total,
        "the download's size is the binary's output"
    );
    assert!(
        shown <= 2 * 1024 * 1024 && shown * 2 > 2 * 1024 * 1024,
        "{shown} of {total}"
    );
    let head = b.text_of("code").unwrap().unwrap();
    assert!(head.ends_with('\n'), "cut at a line end");
    let download = b
        .eval("new TextDecoder().decode(specgenPlayground().codeBytes())")
        .unwrap();
    let download = download.as_str().unwrap();
    assert!(
        download.starts_with(&head),
        "the panel is the download's head"
    );
    // WebAssembly's float functions may round a last digit differently from
    // the native binary's (one wavelength of 16 384 prints 419.1 instead of
    // 419.0 here): the texts agree everywhere else.
    assert_eq!(download.len(), full.len());
    let differ: Vec<(u8, u8)> = download
        .bytes()
        .zip(full.bytes())
        .filter(|(a, b)| a != b)
        .collect();
    assert!(
        differ.len() < 64
            && differ
                .iter()
                .all(|(a, b)| a.is_ascii_digit() && b.is_ascii_digit()),
        "{} bytes differ: {:?}",
        differ.len(),
        &differ[..differ.len().min(10)]
    );
    // The largest setting the command line takes is refused before any work
    // (it would hold the tab for a minute); the next one draws, no reload.
    let started = std::time::Instant::now();
    set_control(b, "c-frames", "1024");
    let refused = next_render(b, &s);
    eprintln!(
        "{backend} n=1024&frames=1024: refused in {:.2} s",
        started.elapsed().as_secs_f64()
    );
    let why = refused["error"].as_str().unwrap_or_default();
    assert!(
        why.starts_with("the page builds at most 16384 matrices")
            && why.contains("specgen --n 1024 --method spectral --frames 1024"),
        "{refused}"
    );
    assert_eq!(
        refused["mean_delta_e"], s["mean_delta_e"],
        "the last render stays"
    );
    set_control(b, "c-n", "4");
    set_control(b, "c-frames", "1");
    let s = b
        .wait_status(READY_TIMEOUT, |s| {
            s["ready"] == true && s["gpu"].is_null() && s["error"].is_null()
        })
        .unwrap();
    assert_eq!(s["backend"], backend, "{s}");
    assert_eq!(s["layout"], "constants", "{s}");
    // The buffer form drawn and verified: with the page's limit for constants
    // at 0, a table small enough for SwiftShader is read from the storage
    // buffer (WebGPU) or float texture (WebGL2).
    let s = load(
        b,
        site,
        &format!("n=8&frames=4&method=spectral&material=N-BK7&verify&box&backend={backend}"),
    );
    assert_eq!(s["layout"], "constants", "{s}");
    let constants = s["gpu_cpu_max_abs_diff"].as_f64().unwrap();
    b.eval(&format!(
        "for (const l of Object.values(specgenLimits)) l.matrices = 0; \
         history.pushState(null, '', '?n=9&frames=4&method=spectral&material=N-BK7&verify&box&backend={backend}'); \
         window.dispatchEvent(new PopStateEvent('popstate'));"
    ))
    .unwrap();
    let s = next_render(b, &s);
    assert_eq!(
        (&s["error"], &s["gpu"]),
        (&Value::Null, &Value::Null),
        "{s}"
    );
    assert_eq!(s["layout"], "buffer", "{s}");
    let diff = s["gpu_cpu_max_abs_diff"].as_f64().unwrap();
    eprintln!(
        "{backend} buffer form, 9 × 4: GPU vs CPU model {diff:e} (constants, 8 × 4: {constants:e})"
    );
    assert!(diff <= 1e-3, "{s}");
    let live = b.eval("specgenLiveAgreement()").unwrap();
    assert_eq!(live["pixels_over"], 0, "{live}");
}

/// A lost device or context is set up again and the render drawn again.
fn check_lost_device(b: &mut Browser, site: &Site, backend: &str) {
    let before = load(b, site, &format!("n=8&method=spectral&backend={backend}"));
    assert_eq!(b.eval("specgenLoseGpu()").unwrap(), true);
    let after = next_render(b, &before);
    assert_eq!(after["gpu"], Value::Null, "{after}");
    assert_eq!(after["backend"], backend);
    assert_eq!(after["mean_delta_e"], before["mean_delta_e"]);
    let live = b.eval("specgenLiveAgreement()").unwrap();
    assert_eq!(live["pixels_over"], 0, "{live}");
}

/// Several frames accumulate with the engine TAA model by default: each pixel
/// its own set of the library's interleave tile, an exponential history
/// clipped in YCoCg. The GPU's history matches the library's CPU model of it
/// (taa::History over the same frames) on the bench and the live scene; α
/// and γ are controls refused in `specgen eval --taa`'s words; the box
/// average is a switch, and what it draws differs from TAA inside the glass.
fn check_taa(gpu: Gpu) {
    let Some(site) = site() else { return };
    let _serial = one_at_a_time();
    let backend = gpu.name();
    let mut b = browser(site, gpu, (1400, 1000));
    let query = format!("n=4&method=spectral&frames=4&verify&backend={backend}");
    let started = std::time::Instant::now();
    let s = load(&mut b, site, &query);
    let taa_ms = started.elapsed().as_millis();
    assert_eq!(s["error"], Value::Null, "{s}");
    assert_eq!(s["gpu"], Value::Null, "{s}");
    assert_eq!(s["accumulate"], "taa", "{s}");
    assert_eq!(s["frames_drawn"], 44, "0.9^44 < 1 %: {s}");
    let (frame_diff, history) = check_taa_verified(&mut b, &s);
    eprintln!(
        "{backend} TAA n=4 frames=4 (44 drawn): {taa_ms} ms to ready, bench: one frame of per-pixel sets GPU vs CPU model {frame_diff:.3e}, the history {history}"
    );
    // The controls: the command line's defaults, enabled under TAA.
    let controls = b
        .eval("['c-alpha', 'c-gamma', 'c-box'].map((id) => { const e = document.getElementById(id); return e && [e.value, e.disabled, e.checked]; })")
        .unwrap();
    assert_eq!(
        controls,
        serde_json::json!([
            ["0.1", false, false],
            ["1", false, false],
            ["on", false, false]
        ])
    );
    // A bad α is refused as the command line refuses it; a good one is drawn.
    set_control(&mut b, "c-alpha", "0");
    let s = status(&mut b);
    assert_eq!(
        s["error"],
        cli_refusal(&["eval", "--taa", "--alpha", "0"]),
        "{s}"
    );
    set_control(&mut b, "c-alpha", "0.5");
    let s = status(&mut b);
    assert_eq!(s["error"], Value::Null, "{s}");
    assert_eq!(s["frames_drawn"], 7, "0.5^7 < 1 %: {s}");
    check_taa_verified(&mut b, &s);
    set_control(&mut b, "c-gamma", "9");
    let s = status(&mut b);
    assert_eq!(
        s["error"],
        cli_refusal(&["eval", "--taa", "--gamma", "9"]),
        "{s}"
    );
    set_control(&mut b, "c-gamma", "2");
    let s = status(&mut b);
    assert_eq!(s["error"], Value::Null, "{s}");
    let search = b.eval("location.search").unwrap();
    assert!(
        search.as_str().unwrap().contains("alpha=0.5&gamma=2"),
        "{search}"
    );
    check_taa_verified(&mut b, &s);
    // Back to the defaults, keep the picture, then the box average.
    set_control(&mut b, "c-alpha", "");
    set_control(&mut b, "c-gamma", "");
    let taa = status(&mut b);
    assert_eq!(taa["frames_drawn"], 44, "{taa}");
    assert_eq!(
        b.eval("specgenLiveImage().then((a) => { window.taaImage = a; return a.length; })")
            .unwrap(),
        512 * 512 * 4
    );
    b.eval("(() => { const e = document.getElementById('c-box'); e.checked = true; e.dispatchEvent(new Event('change')); })()")
        .unwrap();
    let s = next_render(&mut b, &taa);
    assert_eq!(s["error"], Value::Null, "{s}");
    assert_eq!(s["accumulate"], "box", "{s}");
    assert_eq!(s["frames_drawn"], 4, "{s}");
    let box_diff = s["gpu_cpu_max_abs_diff"].as_f64().unwrap_or(f64::NAN);
    assert!(box_diff <= 1e-3, "box: GPU vs CPU model {box_diff}");
    assert_eq!(
        b.eval("document.getElementById('c-alpha').disabled")
            .unwrap(),
        true,
        "α is not read by a box average"
    );
    // Where the sets differ (inside the glass) the two pictures differ; off
    // the glass (the rows above the prism's apex) every frame is the
    // background, which both keep except where variance clipping softens a
    // region's edge.
    let apart = b
        .eval("specgenLiveImage().then((a) => { let inside = 0, same = 0; \
               for (let y = 0; y < 512; y++) for (let x = 0; x < 512; x++) { let d = 0; \
                 for (let k = 0; k < 3; k++) { const i = 4 * (512 * y + x) + k; d = Math.max(d, Math.abs(a[i] - taaImage[i])); } \
                 if (y > 300 && y < 400 && x > 200 && x < 312) inside = Math.max(inside, d); \
                 if (y < 40 && d <= 1e-6) same++; } \
               return [inside, same / (40 * 512)]; })")
        .unwrap();
    let (inside, same) = (apart[0].as_f64().unwrap(), apart[1].as_f64().unwrap());
    eprintln!(
        "{backend} box average (4 frames): bench GPU vs CPU model {box_diff:.3e}; TAA vs box: inside the glass up to {inside:.3e}, above it {:.1} % of pixels within 1e-6",
        100.0 * same
    );
    assert!(
        inside > 1e-3,
        "TAA is not the box average inside the glass: {inside}"
    );
    assert!(same > 0.8, "off the glass both are the background: {same}");
    // TAA read from the buffer form (the page's limit for constants at 0).
    b.eval(&format!(
        "for (const l of Object.values(specgenLimits)) l.matrices = 0; \
         history.pushState(null, '', '?n=4&frames=4&method=spectral&verify&backend={backend}'); \
         window.dispatchEvent(new PopStateEvent('popstate'));"
    ))
    .unwrap();
    let s = next_render(&mut b, &s);
    assert_eq!(
        (&s["error"], &s["gpu"]),
        (&Value::Null, &Value::Null),
        "{s}"
    );
    assert_eq!(
        (&s["layout"], &s["accumulate"]),
        (&"buffer".into(), &"taa".into()),
        "{s}"
    );
    let (frame_diff, history) = check_taa_verified(&mut b, &s);
    eprintln!("{backend} TAA, buffer form: one frame {frame_diff:.3e}, the history {history}");
    assert_clean(&mut b, &format!("{backend} TAA"));
}

/// The live render matches the CPU model within 1e-3 on all but one pixel in
/// this many: a sample landing within rounding of a region's edge may fetch
/// the texel beside it, which a box average weighs 1/M at that pixel (0.1 %);
/// under TAA the fetch also moves its neighbours' clipping box, on every frame
/// it recurs (0.5 %).
fn live_bound(s: &Value) -> u64 {
    if s["accumulate"] == "taa" { 200 } else { 1000 }
}

/// What a verification under TAA promises: one frame of per-pixel sets and
/// the whole history on the bench within 1e-3 of the CPU model, and the live
/// render's history within 1e-3 on all but 0.5 % of pixels ([`live_bound`]).
/// Returns the largest difference and the figures.
fn check_taa_verified(b: &mut Browser, s: &Value) -> (f64, Value) {
    let diff = s["gpu_cpu_max_abs_diff"].as_f64().unwrap_or(f64::NAN);
    assert!(diff <= 1e-3, "TAA: GPU vs CPU model {diff}: {s}");
    let history = s["taa_history"].clone();
    assert_eq!(history["pixels_over"], 0, "{s}");
    assert!(
        history["frame_max_abs_diff"].as_f64().unwrap() <= diff,
        "{s}"
    );
    let live = b.eval("specgenLiveAgreement()").unwrap();
    let (over, pixels) = (
        live["pixels_over"].as_u64().unwrap(),
        live["pixels"].as_u64().unwrap(),
    );
    assert!(
        pixels > 0 && over * live_bound(s) < pixels,
        "the live TAA history is not the model's: {live}"
    );
    (diff, serde_json::json!({ "bench": history, "live": live }))
}

#[test]
fn frames_accumulate_with_taa_by_default_on_webgpu() {
    check_taa(Gpu::WebGpu);
}

#[test]
fn frames_accumulate_with_taa_by_default_on_webgl2() {
    check_taa(Gpu::WebGl2);
}

#[test]
fn the_page_renders_and_verifies_with_webgpu() {
    check_backend(Gpu::WebGpu);
}

#[test]
fn the_page_renders_and_verifies_with_webgl2() {
    check_backend(Gpu::WebGl2);
}

/// The elements that stick out of the window (not counting what a scrolling
/// box clips), as "tag#id: left..right" lines.
const OVERFLOW: &str = "(() => {
  const w = document.documentElement.clientWidth;
  const clipped = (e) => { for (let p = e.parentElement; p; p = p.parentElement) {
    const o = getComputedStyle(p).overflowX; if (o !== 'visible') return p !== document.documentElement && p !== document.body; } return false; };
  const out = [];
  for (const e of document.body.querySelectorAll('*')) {
    if (clipped(e)) continue;
    const r = e.getBoundingClientRect();
    if (r.width > 0 && (r.right > w + 0.5 || r.left < -0.5)) out.push(`${e.tagName.toLowerCase()}#${e.id}.${e.className}: ${r.left}..${r.right}`);
  }
  return { width: w, scroll: document.documentElement.scrollWidth, out };
})()";

#[test]
fn the_page_fits_a_phone_and_a_desktop() {
    let Some(site) = site() else { return };
    let _serial = one_at_a_time();
    let root = site::root();
    let mut b = browser(site, Gpu::WebGpu, (1280, 800));
    for (width, height) in [(390, 844), (360, 740)] {
        b.viewport(width, height, true).unwrap();
        let s = load(&mut b, site, "n=8&method=spectral&backend=webgpu");
        assert_eq!(s["error"], Value::Null, "{s}");
        let layout = b.eval(OVERFLOW).unwrap();
        assert_eq!(layout["width"], width, "{layout}");
        assert_eq!(
            layout["scroll"], width,
            "no horizontal scroll at {width} px: {layout}"
        );
        assert_eq!(layout["out"], serde_json::json!([]), "at {width} px");
        if width == 390 {
            let png = b.screenshot(6000).unwrap();
            if std::env::var_os("SPECGEN_SCREENSHOT").is_some() {
                std::fs::write(root.join("docs").join("playground-390.png"), &png).unwrap();
            }
        }
    }
    b.viewport(1280, 800, false).unwrap();
    let s = load(&mut b, site, "n=8&method=spectral&backend=webgpu");
    assert_eq!(s["error"], Value::Null, "{s}");
    let layout = b.eval(OVERFLOW).unwrap();
    assert_eq!(layout["out"], serde_json::json!([]), "at 1280 px");
    // The render (with the truth beside it in the split) and the ΔE map side
    // by side, above the fold.
    let boxes = b
        .eval("['fig-split', 'heat'].map((id) => { const r = document.getElementById(id).getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; })")
        .unwrap();
    let (split, heat) = (&boxes[0], &boxes[1]);
    let at = |v: &Value, i: usize| v[i].as_f64().unwrap();
    assert!(at(heat, 0) >= at(split, 2), "side by side: {boxes}");
    assert!((at(heat, 1) - at(split, 1)).abs() < 2.0, "{boxes}");
    assert!(
        at(split, 3) <= 800.0 && at(heat, 3) <= 800.0,
        "above the fold: {boxes}"
    );
    // Nothing in a control is cut off: every control fits its row.
    let cut = b
        .eval("[...document.querySelectorAll('.control')].filter((r) => r.scrollWidth > r.clientWidth + 1).map((r) => r.dataset.key)")
        .unwrap();
    assert_eq!(cut, serde_json::json!([]));
    let png = b.screenshot(800).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    if std::env::var_os("SPECGEN_SCREENSHOT").is_some() {
        std::fs::write(root.join("docs").join("playground-1280.png"), &png).unwrap();
        let query = "n=8&method=spectral&format=wgsl&snippet&backend=webgpu";
        assert_eq!(load(&mut b, site, query)["error"], Value::Null);
        let whole = b.screenshot(4000).unwrap();
        std::fs::write(root.join("docs").join("playground.png"), &whole).unwrap();
    }
    // Copy buttons say what happened, whether or not the browser lets them.
    b.eval("document.getElementById('copy-command').click()")
        .unwrap();
    let result = b
        .wait_status(Duration::from_secs(5), |_| true)
        .and_then(|_| {
            std::thread::sleep(Duration::from_millis(300));
            b.eval("document.getElementById('copy-command-done').dataset.result ?? null")
        })
        .unwrap();
    assert!(result == "copied" || result == "failed", "{result}");
    assert!(!b.text_of("copy-command-done").unwrap().unwrap().is_empty());
    assert_clean(&mut b, "layout");
}

#[test]
fn without_a_gpu_the_code_plot_and_truth_still_work() {
    let Some(site) = site() else { return };
    let _serial = one_at_a_time();
    let mut b = browser(site, Gpu::None, (1280, 800));
    let args = ["--n", "8", "--method", "spectral", "--format", "wgsl"];
    let s = load(&mut b, site, "n=8&method=spectral&format=wgsl");
    assert_eq!(s["error"], Value::Null, "{s}");
    assert_eq!(s["backend"], Value::Null, "{s}");
    let why = s["gpu"].as_str().unwrap_or_default();
    assert!(why.contains("no WebGPU or WebGL2"), "{s}");
    assert!(visible(&mut b, "gpu-notice"));
    assert!(s["mean_delta_e"].as_f64().is_some_and(|m| m > 0.0), "{s}");
    assert_eq!(b.text_of("code").unwrap().unwrap(), cli(&args));
    assert_eq!(
        b.text_of("command").unwrap().unwrap(),
        "specgen --n 8 --method spectral --format wgsl"
    );
    assert_eq!(
        b.eval("document.querySelectorAll('#plot svg').length")
            .unwrap(),
        1
    );
    assert_eq!(b.text_of("label-live").unwrap().unwrap(), "CPU model");
    assert_eq!(b.eval("document.getElementById('c-n').value").unwrap(), "8");
    // Changes still work.
    set_control(&mut b, "c-n", "4");
    let s = next_render(&mut b, &s);
    assert_eq!(s["error"], Value::Null);
    assert_eq!(
        b.text_of("code").unwrap().unwrap(),
        cli(&["--n", "4", "--method", "spectral", "--format", "wgsl"])
    );
    assert_clean(&mut b, "no GPU");
}
