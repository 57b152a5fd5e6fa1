//! Writing `--output` files: checked before any work, replaced atomically.

use std::io::Write;
use std::path::Path;

fn fail(path: &Path, why: impl std::fmt::Display) -> String {
    format!("cannot write --output '{}': {why}", path.display())
}

fn parent(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Refuse an output path that cannot be written, before any work is done.
pub fn check_writable(path: &Path) -> Result<(), String> {
    if path.is_dir() {
        return Err(fail(path, "it is a directory"));
    }
    let dir = parent(path);
    if !dir.is_dir() {
        return Err(fail(
            path,
            format!("the directory '{}' does not exist", dir.display()),
        ));
    }
    Ok(())
}

/// Write through a temporary file beside `path`, renamed over it only once
/// everything is written, so a failure leaves any existing file as it was.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    check_writable(path)?;
    let mut file = tempfile::Builder::new()
        .prefix(".specgen-")
        .tempfile_in(parent(path))
        .map_err(|e| fail(path, e))?;
    file.write_all(bytes).map_err(|e| fail(path, e))?;
    // The temporary file is private (0600); the output is meant to be shared.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::Permissions::from_mode(0o644);
        std::fs::set_permissions(file.path(), mode).map_err(|e| fail(path, e))?;
    }
    file.as_file().sync_all().map_err(|e| fail(path, e))?;
    file.persist(path).map_err(|e| fail(path, e.error))?;
    Ok(())
}
