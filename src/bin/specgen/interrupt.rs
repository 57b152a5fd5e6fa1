//! SIGINT and SIGTERM: remove the temporary output file, then exit with the
//! conventional status (128 + the signal: 130, 143).
//!
//! SIGKILL cannot be caught: a process killed with it while writing leaves its
//! `.specgen-XXXXXX` temporary file beside the output (the output itself is
//! either the old file or the new one, never a mixture).

use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::iterator::Signals;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// The temporary file being written, if any.
static PENDING: Mutex<Option<PathBuf>> = Mutex::new(None);

fn pending() -> MutexGuard<'static, Option<PathBuf>> {
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Start the thread that handles SIGINT and SIGTERM. Without it (if the
/// handlers cannot be installed) the signals keep their default action.
pub(crate) fn install() {
    let Ok(mut signals) = Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            // Holding the lock: a rename in progress finishes first, and then
            // there is nothing left to remove.
            let pending = pending();
            if let Some(path) = pending.as_ref() {
                let _ = std::fs::remove_file(path);
            }
            std::process::exit(128 + signal);
        }
    });
}

/// A temporary file registered for removal on a signal, until persisted or
/// dropped.
pub(crate) struct Pending(());

impl Pending {
    /// Register `path` (one temporary file at a time).
    pub(crate) fn register(path: &Path) -> Pending {
        *pending() = Some(path.to_path_buf());
        Pending(())
    }

    /// Rename `file` over `target`, with signals held off meanwhile.
    pub(crate) fn persist(
        self,
        file: tempfile::NamedTempFile,
        target: &Path,
    ) -> std::io::Result<()> {
        std::mem::forget(self);
        let mut pending = pending();
        let result = file.persist(target).map(drop).map_err(|e| e.error);
        *pending = None;
        result
    }
}

impl Drop for Pending {
    fn drop(&mut self) {
        *pending() = None;
    }
}
