//! The `specgen` binary for the tests of the crates beside it (the
//! playground's, the JavaScript package's, the engine integrations'), which
//! compare what a page or a package produces with what the binary prints.
//! Cargo sets `CARGO_BIN_EXE_specgen` only for the binary's own package, so
//! these tests ask Cargo for it.

use crate::site::{self, BuildError};
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

/// The `specgen` binary of the workspace's dev profile, built (or found up
/// to date) by `cargo build --bin specgen` once per process.
pub fn specgen() -> Result<PathBuf, BuildError> {
    static BUILT: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    BUILT
        .get_or_init(|| {
            let root = site::root();
            let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
            let status = Command::new(cargo)
                .current_dir(&root)
                .args(["build", "--quiet", "--locked", "--package", "specgen"])
                .args(["--bin", "specgen"])
                .status()
                .map_err(|e| format!("cannot run cargo build --bin specgen: {e}"))?;
            if !status.success() {
                return Err(format!("cargo build --bin specgen failed ({status})"));
            }
            let target = std::env::var_os("CARGO_TARGET_DIR")
                .map(PathBuf::from)
                .unwrap_or_else(|| root.join("target"));
            Ok(target
                .join("debug")
                .join(format!("specgen{}", std::env::consts::EXE_SUFFIX)))
        })
        .clone()
        .map_err(BuildError::Failed)
}

/// A command that runs [`specgen`]; panics when it cannot be built.
pub fn command() -> Command {
    Command::new(specgen().unwrap_or_else(|e| panic!("{e}")))
}
