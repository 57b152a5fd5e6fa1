//! The JavaScript packages under `packages/`: `specgen` (the library compiled
//! to WebAssembly behind an ES module, built by `cargo xtask js`),
//! `specgen-three` and `specgen-playcanvas` (plain JavaScript; three.js and
//! PlayCanvas come from `npm ci` in their folders).
//!
//! The example page and the browser tests are served from `packages/` itself,
//! so that the pages import the very files a user installs.

use crate::site::{self, BuildError, Tools, Wasm};
use std::path::PathBuf;
use std::process::Command;
use std::sync::Mutex;

/// Policy for the pages under `packages/`: the playground's, plus the inline
/// import map that resolves `three` (allowed only from this loopback server).
pub const CONTENT_SECURITY_POLICY: &str = "default-src 'none'; \
    script-src 'self' 'unsafe-inline' 'wasm-unsafe-eval'; connect-src 'self'; style-src 'self'; \
    img-src 'self' data: blob:; object-src 'none'; base-uri 'none'; form-action 'none'; \
    frame-ancestors 'none'";

/// [`CONTENT_SECURITY_POLICY`] for the model-viewer page: model-viewer
/// 4.4.0 puts one inline `<style>` in each element's shadow root, allowed by
/// its hash and nothing else.
pub const MODEL_VIEWER_CONTENT_SECURITY_POLICY: &str = "default-src 'none'; \
    script-src 'self' 'unsafe-inline' 'wasm-unsafe-eval'; connect-src 'self'; \
    style-src 'self' 'sha256-PXtZZkJMMyc18o/DN1ZEFOJ2qEGq95IQbVaJFMOXOb0='; \
    img-src 'self' data: blob:; object-src 'none'; base-uri 'none'; form-action 'none'; \
    frame-ancestors 'none'";

/// `packages/`.
pub fn dir() -> PathBuf {
    site::root().join("packages")
}

/// The crates behind the `specgen` package's entries: `specgen` (tables)
/// and `specgen/judge` (the judging helpers), each its own WebAssembly
/// module, so that a page loads the judge only when it imports it.
pub const JS_CRATES: [&str; 2] = ["specgen-js", "specgen-judge-js"];

/// The Cargo profile the package's WebAssembly is built with (Cargo.toml).
pub const JS_PROFILE: &str = "wasm-release";

/// Build the `specgen` package's WebAssembly and bindings into
/// `packages/specgen/wasm/` ([`JS_CRATES`], each compiled for size and
/// through `wasm-opt`); returns the package's folder. Once per process:
/// tests running at once share one build instead of rewriting the files
/// another is loading.
pub fn build_js(tools: Tools) -> Result<PathBuf, BuildError> {
    static BUILT: Mutex<bool> = Mutex::new(false);
    let mut built = BUILT.lock().unwrap_or_else(|p| p.into_inner());
    let package = dir().join("specgen");
    if !*built {
        site::ensure_tools(tools)?;
        site::ensure_wasm_opt()?;
        // One cargo invocation each: built together, Cargo would unify the
        // library's features and give the tables the judge.
        for krate in JS_CRATES {
            let wasm = Wasm {
                package: krate,
                profile: JS_PROFILE,
                optimise: true,
                typescript: true,
            };
            site::bindgen(wasm, &package.join("wasm"))?;
        }
        *built = true;
    }
    Ok(package)
}

/// The version `packages/specgen-three/package.json` pins under `alias`
/// (`three`, `three-oldest` for the oldest supported three.js, or one of the
/// other [`PINNED`] packages).
pub fn pinned_three(alias: &str) -> Result<String, BuildError> {
    let path = dir().join("specgen-three").join("package.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| BuildError::Failed(format!("cannot read {}: {e}", path.display())))?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| BuildError::Failed(format!("{}: {e}", path.display())))?;
    let spec = json["devDependencies"][alias]
        .as_str()
        .ok_or_else(|| BuildError::Failed(format!("{} pins no {alias}", path.display())))?;
    Ok(spec.rsplit('@').next().unwrap_or(spec).to_string())
}

/// The version installed under `packages/specgen-three/node_modules/ALIAS`.
pub fn installed_three(alias: &str) -> Option<String> {
    let path = dir()
        .join("specgen-three")
        .join("node_modules")
        .join(alias)
        .join("package.json");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()?;
    json["version"].as_str().map(str::to_string)
}

/// The packages `packages/specgen-three`'s tests load from its
/// `node_modules/`: three.js, the oldest supported three.js and model-viewer.
pub const PINNED: [&str; 3] = ["three", "three-oldest", "@google/model-viewer"];

/// Check (and with [`Tools::Install`] run `npm ci` for) the [`PINNED`]
/// packages in `packages/specgen-three/node_modules/`.
pub fn ensure_three(tools: Tools) -> Result<(), BuildError> {
    let ready = || -> Result<bool, BuildError> {
        for alias in PINNED {
            if installed_three(alias) != Some(pinned_three(alias)?) {
                return Ok(false);
            }
        }
        Ok(true)
    };
    if ready()? {
        return Ok(());
    }
    let folder = dir().join("specgen-three");
    match tools {
        Tools::Require => Err(BuildError::Missing(format!(
            "three.js and model-viewer are not installed as pinned (cd {} && npm ci)",
            folder.display()
        ))),
        Tools::Install => {
            let status = Command::new("npm")
                .args(["ci", "--no-audit", "--no-fund"])
                .current_dir(&folder)
                .status()
                .map_err(|e| BuildError::Missing(format!("cannot run npm: {e}")))?;
            if status.success() && ready()? {
                Ok(())
            } else {
                Err(BuildError::Failed(format!(
                    "npm ci in {} failed ({status})",
                    folder.display()
                )))
            }
        }
    }
}

/// The Babylon.js packages `packages/specgen-babylon/package.json` pins.
pub const BABYLON_PACKAGES: [&str; 2] = ["@babylonjs/core", "@babylonjs/loaders"];

/// The version `packages/specgen-babylon/package.json` pins for `name`.
pub fn pinned_babylon(name: &str) -> Result<String, BuildError> {
    let path = dir().join("specgen-babylon").join("package.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| BuildError::Failed(format!("cannot read {}: {e}", path.display())))?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| BuildError::Failed(format!("{}: {e}", path.display())))?;
    json["devDependencies"][name]
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| BuildError::Failed(format!("{} pins no {name}", path.display())))
}

/// The version installed under `packages/specgen-babylon/node_modules/NAME`.
pub fn installed_babylon(name: &str) -> Option<String> {
    let path = dir()
        .join("specgen-babylon")
        .join("node_modules")
        .join(name)
        .join("package.json");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()?;
    json["version"].as_str().map(str::to_string)
}

/// Check (and with [`Tools::Install`] run `npm ci` for) the pinned Babylon.js
/// packages in `packages/specgen-babylon/node_modules/`.
pub fn ensure_babylon(tools: Tools) -> Result<(), BuildError> {
    let ready = || -> Result<bool, BuildError> {
        for name in BABYLON_PACKAGES {
            if installed_babylon(name) != Some(pinned_babylon(name)?) {
                return Ok(false);
            }
        }
        Ok(true)
    };
    if ready()? {
        return Ok(());
    }
    let folder = dir().join("specgen-babylon");
    match tools {
        Tools::Require => Err(BuildError::Missing(format!(
            "Babylon.js is not installed as pinned (cd {} && npm ci)",
            folder.display()
        ))),
        Tools::Install => {
            let status = Command::new("npm")
                .args(["ci", "--no-audit", "--no-fund"])
                .current_dir(&folder)
                .status()
                .map_err(|e| BuildError::Missing(format!("cannot run npm: {e}")))?;
            if status.success() && ready()? {
                Ok(())
            } else {
                Err(BuildError::Failed(format!(
                    "npm ci in {} failed ({status})",
                    folder.display()
                )))
            }
        }
    }
}

/// The PlayCanvas version `packages/specgen-playcanvas/package.json` pins.
pub fn pinned_playcanvas() -> Result<String, BuildError> {
    let path = dir().join("specgen-playcanvas").join("package.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| BuildError::Failed(format!("cannot read {}: {e}", path.display())))?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| BuildError::Failed(format!("{}: {e}", path.display())))?;
    json["devDependencies"]["playcanvas"]
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| BuildError::Failed(format!("{} pins no playcanvas", path.display())))
}

/// The version installed under `packages/specgen-playcanvas/node_modules/playcanvas`.
pub fn installed_playcanvas() -> Option<String> {
    let path = dir()
        .join("specgen-playcanvas")
        .join("node_modules")
        .join("playcanvas")
        .join("package.json");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()?;
    json["version"].as_str().map(str::to_string)
}

/// Check (and with [`Tools::Install`] run `npm ci` for) the pinned PlayCanvas
/// in `packages/specgen-playcanvas/node_modules/`.
pub fn ensure_playcanvas(tools: Tools) -> Result<(), BuildError> {
    let ready =
        || -> Result<bool, BuildError> { Ok(installed_playcanvas() == Some(pinned_playcanvas()?)) };
    if ready()? {
        return Ok(());
    }
    let folder = dir().join("specgen-playcanvas");
    match tools {
        Tools::Require => Err(BuildError::Missing(format!(
            "PlayCanvas is not installed as pinned (cd {} && npm ci)",
            folder.display()
        ))),
        Tools::Install => {
            let status = Command::new("npm")
                .args(["ci", "--no-audit", "--no-fund"])
                .current_dir(&folder)
                .status()
                .map_err(|e| BuildError::Missing(format!("cannot run npm: {e}")))?;
            if status.success() && ready()? {
                Ok(())
            } else {
                Err(BuildError::Failed(format!(
                    "npm ci in {} failed ({status})",
                    folder.display()
                )))
            }
        }
    }
}
