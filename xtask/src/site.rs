//! `cargo xtask web`: the playground as a static site in `web/dist/`.
//!
//! The library's `specgen-web` crate is compiled for `wasm32-unknown-unknown`,
//! `wasm-bindgen --target web` writes its JavaScript bindings beside the
//! `.wasm`, and the page's own files (`web/static/`) are copied next to them.
//! No bundler: the page loads ES modules. The guides in `docs/` that the
//! page's controls link to are copied into `docs/`, and every text file gets
//! a gzip copy beside it (`app.js.gz`) for servers that send those.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The WebAssembly target.
pub const TARGET: &str = "wasm32-unknown-unknown";

/// What to do when a tool the build needs is missing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tools {
    /// Install it (`rustup target add`, `cargo install wasm-bindgen-cli`).
    Install,
    /// Report it as [`BuildError::Missing`].
    Require,
}

/// Why the site was not built.
#[derive(Debug)]
pub enum BuildError {
    /// A tool is missing (with [`Tools::Require`]): what, and how to get it.
    Missing(String),
    /// A step failed.
    Failed(String),
}

impl std::fmt::Display for BuildError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BuildError::Missing(what) | BuildError::Failed(what) => f.write_str(what),
        }
    }
}

/// The workspace root (the folder above this crate).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

/// Where the site is written.
pub fn dist() -> PathBuf {
    root().join("web").join("dist")
}

/// The version of `wasm-bindgen` that Cargo.lock pins: the CLI must match it.
pub fn locked_wasm_bindgen() -> Result<String, BuildError> {
    let lock = std::fs::read_to_string(root().join("Cargo.lock"))
        .map_err(|e| BuildError::Failed(format!("cannot read Cargo.lock: {e}")))?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line == "name = \"wasm-bindgen\"" {
            if let Some(v) = lines.next().and_then(|l| l.strip_prefix("version = \"")) {
                return Ok(v.trim_end_matches('"').to_string());
            }
        }
    }
    Err(BuildError::Failed(
        "Cargo.lock names no wasm-bindgen version".into(),
    ))
}

fn run(command: &mut Command) -> Result<(), BuildError> {
    let shown = format!("{command:?}");
    let status = command
        .status()
        .map_err(|e| BuildError::Failed(format!("cannot run {shown}: {e}")))?;
    if status.success() {
        Ok(())
    } else {
        Err(BuildError::Failed(format!("{shown} failed ({status})")))
    }
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// The installed `wasm-bindgen`'s version, if any.
pub fn installed_wasm_bindgen() -> Option<String> {
    let out = Command::new("wasm-bindgen")
        .arg("--version")
        .output()
        .ok()?;
    let text = String::from_utf8_lossy(&out.stdout);
    text.split_whitespace().nth(1).map(str::to_string)
}

fn has_target() -> bool {
    // Without rustup (a distribution's toolchain) the build itself will say.
    Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map_or(true, |o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .any(|l| l == TARGET)
        })
}

/// Check (and with [`Tools::Install`] install) the target and the CLI.
pub fn ensure_tools(tools: Tools) -> Result<(), BuildError> {
    if !has_target() {
        match tools {
            Tools::Install => run(Command::new("rustup").args(["target", "add", TARGET]))?,
            Tools::Require => {
                return Err(BuildError::Missing(format!(
                    "the {TARGET} target is not installed (rustup target add {TARGET})"
                )));
            }
        }
    }
    let wanted = locked_wasm_bindgen()?;
    let installed = installed_wasm_bindgen();
    if installed.as_deref() != Some(wanted.as_str()) {
        let have = installed.map_or("none".to_string(), |v| format!("version {v}"));
        match tools {
            Tools::Install => {
                eprintln!(
                    "installing wasm-bindgen-cli {wanted} (found {have}); this takes a few minutes"
                );
                run(cargo().args(["install", "wasm-bindgen-cli", "--version", &wanted]))?;
            }
            Tools::Require => {
                return Err(BuildError::Missing(format!(
                    "wasm-bindgen {wanted} is not installed, found {have} (cargo install wasm-bindgen-cli --version {wanted})"
                )));
            }
        }
    }
    Ok(())
}

/// Build the site into [`dist`] and return that folder.
pub fn build(tools: Tools) -> Result<PathBuf, BuildError> {
    ensure_tools(tools)?;
    let root = root();
    let dist = dist();
    let wasm = Wasm {
        package: "specgen-web",
        profile: "release",
        optimise: false,
        // The page's modules are type-checked against the bindings' `.d.ts`
        // (tools/typecheck).
        typescript: true,
    };
    bindgen(wasm, &dist)?;
    let statics = root.join("web").join("static");
    let entries = std::fs::read_dir(&statics)
        .map_err(|e| BuildError::Failed(format!("cannot read {}: {e}", statics.display())))?;
    copy_files(entries, &dist, |_| true)?;
    let docs = root.join("docs");
    let entries = std::fs::read_dir(&docs)
        .map_err(|e| BuildError::Failed(format!("cannot read {}: {e}", docs.display())))?;
    let dist_docs = dist.join("docs");
    std::fs::create_dir_all(&dist_docs)
        .map_err(|e| BuildError::Failed(format!("cannot create {}: {e}", dist_docs.display())))?;
    copy_files(entries, &dist_docs, |p| {
        p.extension().is_some_and(|e| e == "md")
    })?;
    for folder in [&dist, &dist_docs] {
        compress_texts(folder)?;
    }
    Ok(dist)
}

/// How [`bindgen`] builds a crate's WebAssembly.
#[derive(Debug, Clone, Copy)]
pub struct Wasm<'a> {
    /// The crate.
    pub package: &'a str,
    /// The Cargo profile.
    pub profile: &'a str,
    /// Whether `wasm-opt -Oz` shrinks the compiler's output ([`optimise`]).
    pub optimise: bool,
    /// Whether wasm-bindgen writes `.d.ts` files.
    pub typescript: bool,
}

/// Compile `wasm.package`'s library for [`TARGET`] and write its `--target
/// web` bindings into `out`; returns the `.wasm` written.
pub fn bindgen(wasm: Wasm, out: &Path) -> Result<PathBuf, BuildError> {
    let root = root();
    run(cargo().current_dir(&root).args([
        "build",
        "--quiet",
        "--locked",
        "--profile",
        wasm.profile,
        "--package",
        wasm.package,
        "--lib",
        "--target",
        TARGET,
    ]))?;
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let name = wasm.package.replace('-', "_");
    let built = target_dir
        .join(TARGET)
        .join(wasm.profile)
        .join(format!("{name}.wasm"));
    let input = if wasm.optimise {
        // Beside the compiler's output, under the same name: wasm-bindgen
        // names its files after its input.
        let optimised = built
            .with_file_name("wasm-opt")
            .join(format!("{name}.wasm"));
        std::fs::create_dir_all(optimised.parent().expect("a file has a folder"))
            .map_err(|e| BuildError::Failed(format!("cannot create a folder for {name}: {e}")))?;
        // Once per build of the crate: the tests that need the package each
        // ask for it.
        let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
        if modified(&optimised).is_none_or(|o| modified(&built).is_none_or(|b| o < b)) {
            optimise(&built, &optimised)?;
        }
        optimised
    } else {
        built
    };
    std::fs::create_dir_all(out)
        .map_err(|e| BuildError::Failed(format!("cannot create {}: {e}", out.display())))?;
    let mut command = Command::new("wasm-bindgen");
    command
        .arg(&input)
        .args(["--target", "web", "--out-dir"])
        .arg(out);
    if !wasm.typescript {
        command.arg("--no-typescript");
    }
    run(&mut command)?;
    Ok(out.join(format!("{name}_bg.wasm")))
}

/// The installed `wasm-opt`'s version line (binaryen's), if it runs.
pub fn installed_wasm_opt() -> Option<String> {
    let out = Command::new("wasm-opt").arg("--version").output().ok()?;
    let text = String::from_utf8_lossy(&out.stdout);
    out.status.success().then(|| text.trim().to_string())
}

/// Check that `wasm-opt` runs: a system package, not installed here.
pub fn ensure_wasm_opt() -> Result<(), BuildError> {
    match installed_wasm_opt() {
        Some(_) => Ok(()),
        None => Err(BuildError::Missing(
            "wasm-opt is not installed (binaryen; Debian: apt-get install binaryen)".into(),
        )),
    }
}

/// `wasm-opt -Oz` from `input` to `output`: on the package's tables it takes
/// 23 % off the bytes the compiler's size optimisation leaves, 7 % gzipped
/// (docs/engines.md). It runs before
/// wasm-bindgen: Debian's binaryen 108 rewrites the export of the externref
/// table that wasm-bindgen adds onto the function table, which no browser
/// loads. The features named are those rustc turns on for [`TARGET`] (since
/// 1.82).
pub fn optimise(input: &Path, output: &Path) -> Result<(), BuildError> {
    run(Command::new("wasm-opt")
        .arg("-Oz")
        .args([
            "--enable-bulk-memory",
            "--enable-nontrapping-float-to-int",
            "--enable-sign-ext",
            "--enable-mutable-globals",
            "--enable-reference-types",
            "--enable-multivalue",
        ])
        .arg(input)
        .arg("-o")
        .arg(output))
}

fn copy_files(
    entries: std::fs::ReadDir,
    to: &Path,
    wanted: impl Fn(&Path) -> bool,
) -> Result<(), BuildError> {
    for entry in entries {
        let path = entry.map_err(|e| BuildError::Failed(e.to_string()))?.path();
        if path.is_file() && wanted(&path) {
            let target = to.join(path.file_name().expect("a file has a name"));
            std::fs::copy(&path, &target)
                .map_err(|e| BuildError::Failed(format!("cannot copy {}: {e}", path.display())))?;
        }
    }
    Ok(())
}

/// The length of `bytes` gzipped at the best compression (level 9, as the
/// site's `.gz` copies; a few bytes off `gzip -9`'s), as a server sends a file.
pub fn gzipped_len(bytes: &[u8]) -> usize {
    use flate2::{Compression, write::GzEncoder};
    use std::io::Write;
    let mut encoder = GzEncoder::new(Vec::new(), Compression::best());
    encoder.write_all(bytes).expect("writing to memory");
    encoder.finish().expect("writing to memory").len()
}

/// Extensions of the files that get a gzip copy.
const COMPRESSED: [&str; 6] = ["html", "js", "css", "wasm", "md", "svg"];

/// Write `NAME.gz` beside every text or wasm file of `folder`.
fn compress_texts(folder: &Path) -> Result<(), BuildError> {
    use flate2::{Compression, write::GzEncoder};
    use std::io::Write;
    let failed = |what: &Path, e: std::io::Error| {
        BuildError::Failed(format!("cannot compress {}: {e}", what.display()))
    };
    let entries = std::fs::read_dir(folder).map_err(|e| failed(folder, e))?;
    for entry in entries {
        let path = entry.map_err(|e| failed(folder, e))?.path();
        let wanted = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| COMPRESSED.contains(&e));
        if !path.is_file() || !wanted {
            continue;
        }
        let body = std::fs::read(&path).map_err(|e| failed(&path, e))?;
        let mut encoder = GzEncoder::new(Vec::new(), Compression::best());
        encoder.write_all(&body).map_err(|e| failed(&path, e))?;
        let gz = encoder.finish().map_err(|e| failed(&path, e))?;
        let mut name = path.file_name().expect("a file has a name").to_os_string();
        name.push(".gz");
        std::fs::write(path.with_file_name(name), gz).map_err(|e| failed(&path, e))?;
    }
    Ok(())
}
