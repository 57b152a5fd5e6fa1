//! The Vite project of packages/specgen/tests/bundle.rs (`tests/js/vite/`): a page a user
//! of the JavaScript packages writes, with `specgen` and `specgen-three`
//! linked from `packages/` and three.js and Vite pinned by its lockfile.

use crate::site::BuildError;
use std::path::PathBuf;
use std::process::Command;

/// `tests/js/vite/`.
pub fn dir() -> PathBuf {
    crate::packages::VITE.dir()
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
