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

/// A folder whose tests load npm packages that its package.json pins
/// exactly (as devDependencies) and `npm ci` installs from its lockfile.
pub struct Pinned {
    /// The folder, relative to the repository's root.
    pub folder: &'static str,
    /// The packages (or aliases) whose installed versions must be the pinned ones.
    pub names: &'static [&'static str],
    /// What they are, for the line that asks for `npm ci`.
    pub what: &'static str,
}

/// `packages/specgen-three`: three.js, the oldest supported three.js and model-viewer.
pub const THREE: Pinned = Pinned {
    folder: "packages/specgen-three",
    names: &["three", "three-oldest", "@google/model-viewer"],
    what: "three.js and model-viewer are",
};

/// `packages/specgen-babylon`: Babylon.js and its glTF loader.
pub const BABYLON: Pinned = Pinned {
    folder: "packages/specgen-babylon",
    names: &["@babylonjs/core", "@babylonjs/loaders"],
    what: "Babylon.js is",
};

/// `packages/specgen-playcanvas`: PlayCanvas.
pub const PLAYCANVAS: Pinned = Pinned {
    folder: "packages/specgen-playcanvas",
    names: &["playcanvas"],
    what: "PlayCanvas is",
};

/// `tests/js/vite`: the bundler of packages/specgen/tests/bundle.rs.
pub const VITE: Pinned = Pinned {
    folder: "tests/js/vite",
    names: &["vite"],
    what: "Vite is",
};

fn package_json(path: &std::path::Path) -> Result<serde_json::Value, BuildError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| BuildError::Failed(format!("cannot read {}: {e}", path.display())))?;
    serde_json::from_str(&text).map_err(|e| BuildError::Failed(format!("{}: {e}", path.display())))
}

impl Pinned {
    /// The folder.
    pub fn dir(&self) -> PathBuf {
        site::root().join(self.folder)
    }

    /// The version package.json pins for `name` (an alias such as
    /// `npm:three@0.164.0` gives its version).
    pub fn pinned(&self, name: &str) -> Result<String, BuildError> {
        let path = self.dir().join("package.json");
        let json = package_json(&path)?;
        let spec = json["devDependencies"][name]
            .as_str()
            .ok_or_else(|| BuildError::Failed(format!("{} pins no {name}", path.display())))?;
        Ok(spec.rsplit('@').next().unwrap_or(spec).to_string())
    }

    /// The version installed under `node_modules/NAME`.
    pub fn installed(&self, name: &str) -> Option<String> {
        let path = self
            .dir()
            .join("node_modules")
            .join(name)
            .join("package.json");
        let json = package_json(&path).ok()?;
        json["version"].as_str().map(str::to_string)
    }

    fn ready(&self) -> Result<bool, BuildError> {
        for name in self.names {
            if self.installed(name) != Some(self.pinned(name)?) {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// Check (and with [`Tools::Install`] run `npm ci` for) every package of
    /// [`Pinned::names`] at its pinned version.
    pub fn ensure(&self, tools: Tools) -> Result<(), BuildError> {
        if self.ready()? {
            return Ok(());
        }
        let folder = self.dir();
        match tools {
            Tools::Require => Err(BuildError::Missing(format!(
                "{} not installed as pinned (cd {} && npm ci)",
                self.what,
                folder.display()
            ))),
            Tools::Install => {
                let status = Command::new("npm")
                    .args(["ci", "--no-audit", "--no-fund"])
                    .current_dir(&folder)
                    .status()
                    .map_err(|e| BuildError::Missing(format!("cannot run npm: {e}")))?;
                if status.success() && self.ready()? {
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
}
