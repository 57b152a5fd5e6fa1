//! The Vite project of tests/bundle.rs (`tests/js/vite/`): a page a user
//! of the JavaScript packages writes, with `specgen` and `specgen-three`
//! linked from `packages/` and three.js and Vite pinned by its lockfile.

use crate::site::{self, BuildError, Tools};
use std::path::PathBuf;
use std::process::Command;

/// `tests/js/vite/`.
pub fn dir() -> PathBuf {
    site::root().join("tests").join("js").join("vite")
}

fn package_json(path: PathBuf) -> Result<serde_json::Value, BuildError> {
    let text = std::fs::read_to_string(&path)
        .map_err(|e| BuildError::Failed(format!("cannot read {}: {e}", path.display())))?;
    serde_json::from_str(&text).map_err(|e| BuildError::Failed(format!("{}: {e}", path.display())))
}

/// The Vite version the project's package.json pins.
pub fn pinned_vite() -> Result<String, BuildError> {
    let json = package_json(dir().join("package.json"))?;
    json["devDependencies"]["vite"]
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| BuildError::Failed("tests/js/vite/package.json pins no vite".into()))
}

/// The version installed under the project's `node_modules/vite`.
pub fn installed_vite() -> Option<String> {
    let json = package_json(dir().join("node_modules").join("vite").join("package.json")).ok()?;
    json["version"].as_str().map(str::to_string)
}

/// Check (and with [`Tools::Install`] run `npm ci` for) the pinned Vite.
pub fn ensure_vite(tools: Tools) -> Result<(), BuildError> {
    let wanted = pinned_vite()?;
    if installed_vite().as_deref() == Some(wanted.as_str()) {
        return Ok(());
    }
    match tools {
        Tools::Require => Err(BuildError::Missing(format!(
            "Vite {wanted} is not installed as pinned (cd {} && npm ci)",
            dir().display()
        ))),
        Tools::Install => {
            let status = Command::new("npm")
                .args(["ci", "--no-audit", "--no-fund"])
                .current_dir(dir())
                .status()
                .map_err(|e| BuildError::Missing(format!("cannot run npm: {e}")))?;
            if status.success() && installed_vite().as_deref() == Some(wanted.as_str()) {
                Ok(())
            } else {
                Err(BuildError::Failed(format!(
                    "npm ci in {} failed ({status})",
                    dir().display()
                )))
            }
        }
    }
}

/// `vite build` of the project into its `dist/`, which is returned. Needs
/// the package's WebAssembly ([`crate::packages::build_js`]) first.
pub fn build() -> Result<PathBuf, BuildError> {
    let vite = dir()
        .join("node_modules")
        .join("vite")
        .join("bin")
        .join("vite.js");
    let out = Command::new("node")
        .arg(vite)
        .args(["build", "--logLevel", "warn"])
        .current_dir(dir())
        .output()
        .map_err(|e| BuildError::Missing(format!("cannot run node: {e}")))?;
    if !out.status.success() {
        return Err(BuildError::Failed(format!(
            "vite build failed ({}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    Ok(dir().join("dist"))
}
