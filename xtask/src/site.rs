//! `cargo xtask web`: the playground as a static site in `web/dist/`.
//!
//! The library's `specgen-web` crate is compiled for `wasm32-unknown-unknown`,
//! `wasm-bindgen --target web` writes its JavaScript bindings beside the
//! `.wasm`, and the page's own files (`web/static/`) are copied next to them.
//! No bundler: the page loads ES modules.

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
    run(cargo().current_dir(&root).args([
        "build",
        "--quiet",
        "--locked",
        "--release",
        "--package",
        "specgen-web",
        "--lib",
        "--target",
        TARGET,
    ]))?;
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let wasm = target_dir
        .join(TARGET)
        .join("release")
        .join("specgen_web.wasm");
    let dist = dist();
    std::fs::create_dir_all(&dist)
        .map_err(|e| BuildError::Failed(format!("cannot create {}: {e}", dist.display())))?;
    run(Command::new("wasm-bindgen")
        .arg(&wasm)
        .args(["--target", "web", "--no-typescript", "--out-dir"])
        .arg(&dist))?;
    let statics = root.join("web").join("static");
    let entries = std::fs::read_dir(&statics)
        .map_err(|e| BuildError::Failed(format!("cannot read {}: {e}", statics.display())))?;
    for entry in entries {
        let path = entry.map_err(|e| BuildError::Failed(e.to_string()))?.path();
        if path.is_file() {
            let to = dist.join(path.file_name().expect("a file has a name"));
            std::fs::copy(&path, &to)
                .map_err(|e| BuildError::Failed(format!("cannot copy {}: {e}", path.display())))?;
        }
    }
    Ok(dist)
}
