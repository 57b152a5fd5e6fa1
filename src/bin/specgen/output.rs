//! Where a command's output goes, decided and checked before any work is done.
//!
//! `--output` behaves as the shell's `>` would, except that a regular file is
//! replaced atomically:
//! - `-` (or no `--output`) is standard output;
//! - an existing character device, FIFO or socket is opened and written in
//!   place (`-o /dev/null`, `-o /dev/stdout`, a named pipe's reader);
//! - a symbolic link is followed and its target replaced, the link kept;
//! - a regular file is replaced by renaming a complete temporary file
//!   (`.specgen-XXXXXX`, in the same directory) over it, so a reader or a
//!   concurrent writer only ever sees a whole file. It keeps its mode and,
//!   when run as root, its owner and group. A file with several hard links is
//!   written in place instead, so that every name keeps seeing it;
//! - a new file gets mode 0666 minus the umask, as `>` would create it;
//! - a target the user could not write with `>` is refused, as is one whose
//!   directory does not let the temporary file be created beside it.
//!
//! No message names the temporary file. SIGINT and SIGTERM remove it before
//! the process exits (see [`crate::interrupt`]).

use std::fs::{self, File, Metadata};
use std::io::{self, BufWriter, Write};
use std::os::unix::fs::{FileTypeExt, MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};

/// How many symbolic links are followed before giving up (Linux's limit).
const MAX_LINKS: usize = 40;

/// A checked destination.
#[derive(Debug)]
pub(crate) struct Output {
    dest: Dest,
    /// The path as the user wrote it, for messages.
    shown: Option<PathBuf>,
    /// The flag that named it, for messages.
    flag: &'static str,
}

#[derive(Debug)]
enum Dest {
    Stdout,
    /// Opened for writing (truncating) only once the work is done.
    InPlace(PathBuf),
    /// A regular file, replaced atomically; `existing` when it exists.
    Replace {
        target: PathBuf,
        existing: Option<Metadata>,
    },
}

fn fail(flag: &str, path: &Path, why: impl std::fmt::Display) -> String {
    format!("cannot write {flag} '{}': {why}", path.display())
}

/// An I/O error as a message that never shows a path (tempfile's errors
/// carry the temporary file's).
pub(crate) fn plain(e: &io::Error) -> String {
    if let Some(code) = e.raw_os_error() {
        // "Permission denied (os error 13)" as "permission denied".
        let text = io::Error::from_raw_os_error(code).to_string();
        let text = text.split(" (os error").next().unwrap_or(&text);
        let mut chars = text.chars();
        return match chars.next() {
            Some(first) => first.to_lowercase().chain(chars).collect(),
            None => text.to_string(),
        };
    }
    if let Some(inner) = e.get_ref().and_then(|i| i.downcast_ref::<io::Error>()) {
        return plain(inner);
    }
    match e.kind() {
        io::ErrorKind::InvalidData | io::ErrorKind::Other => e.to_string(),
        kind => kind.to_string(),
    }
}

fn parent(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Whether the effective user may access `path` as `access` asks (the
/// kernel's answer: permissions, ACLs, read-only file systems, root).
fn may(path: &Path, access: rustix::fs::Access) -> bool {
    rustix::fs::accessat(rustix::fs::CWD, path, access, rustix::fs::AtFlags::EACCESS).is_ok()
}

/// Follow the symbolic links of the last component of `path` as far as they
/// go; where they end (possibly at a name that does not exist yet).
fn follow(flag: &str, path: &Path) -> Result<PathBuf, String> {
    let mut current = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match fs::symlink_metadata(&current) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = fs::read_link(&current).map_err(|e| fail(flag, path, plain(&e)))?;
                current = if link.is_absolute() {
                    link
                } else {
                    parent(&current).join(link)
                };
            }
            _ => return Ok(current),
        }
    }
    Err(fail(flag, path, "too many levels of symbolic links"))
}

impl Output {
    /// Decide where `path` (`None` or `-`: standard output) is written and
    /// check that it can be, before any work is done.
    pub(crate) fn open(path: Option<&Path>) -> Result<Output, String> {
        Output::open_as("--output", path)
    }

    /// [`Output::open`] for the file of another flag, named in messages.
    pub(crate) fn open_as(flag: &'static str, path: Option<&Path>) -> Result<Output, String> {
        let Some(path) = path.filter(|p| p.as_os_str() != "-") else {
            return Ok(Output {
                dest: Dest::Stdout,
                shown: None,
                flag,
            });
        };
        let shown = Some(path.to_path_buf());
        let write = rustix::fs::Access::WRITE_OK;
        let dest = match fs::metadata(path) {
            Ok(m) if m.is_dir() => return Err(fail(flag, path, "it is a directory")),
            Ok(m) if !m.is_file() => {
                let t = m.file_type();
                if !(t.is_char_device() || t.is_fifo() || t.is_socket() || t.is_block_device()) {
                    return Err(fail(flag, path, "it is not a file"));
                }
                if !may(path, write) {
                    return Err(fail(flag, path, "permission denied"));
                }
                Dest::InPlace(path.to_path_buf())
            }
            Ok(m) => {
                // canonicalize also resolves /proc's links (-o /dev/stdout
                // when standard output is a file).
                let target = fs::canonicalize(path).map_err(|e| fail(flag, path, plain(&e)))?;
                if !may(&target, write) {
                    return Err(fail(flag, path, "permission denied"));
                }
                if m.nlink() > 1 {
                    Dest::InPlace(target)
                } else {
                    check_directory(flag, path, &target)?;
                    Dest::Replace {
                        target,
                        existing: Some(m),
                    }
                }
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                let target = follow(flag, path)?;
                let dir = parent(&target);
                if !dir.is_dir() {
                    return Err(fail(
                        flag,
                        path,
                        format!("the directory '{}' does not exist", parent(path).display()),
                    ));
                }
                check_directory(flag, path, &target)?;
                Dest::Replace {
                    target,
                    existing: None,
                }
            }
            Err(e) => return Err(fail(flag, path, plain(&e))),
        };
        Ok(Output { dest, shown, flag })
    }

    /// Write what `produce` writes to the destination. A closed pipe on
    /// standard output is not an error (the reader has what it wanted).
    pub(crate) fn write(
        &self,
        produce: impl FnOnce(&mut dyn Write) -> io::Result<()>,
    ) -> Result<(), String> {
        let shown = self.shown.as_deref().unwrap_or(Path::new("-"));
        match &self.dest {
            Dest::Stdout => {
                let stdout = io::stdout().lock();
                let mut w = BufWriter::with_capacity(1 << 16, stdout);
                match produce(&mut w).and_then(|()| w.flush()) {
                    Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
                        Err(format!("cannot write to standard output: {}", plain(&e)))
                    }
                    _ => Ok(()),
                }
            }
            Dest::InPlace(path) => {
                let file = File::create(path).map_err(|e| fail(self.flag, shown, plain(&e)))?;
                let mut w = BufWriter::with_capacity(1 << 16, &file);
                produce(&mut w)
                    .and_then(|()| w.flush())
                    .map_err(|e| fail(self.flag, shown, plain(&e)))
            }
            Dest::Replace { target, existing } => replace(target, existing.as_ref(), produce)
                .map_err(|e| fail(self.flag, shown, plain(&e))),
        }
    }

    /// Whether `self` and `other` are one file, however their paths are
    /// spelled (standard output is no file).
    pub(crate) fn same_file(&self, other: &Output) -> bool {
        let file = |dest: &Dest| match dest {
            Dest::Stdout => None,
            Dest::InPlace(path) | Dest::Replace { target: path, .. } => {
                Some(fs::canonicalize(parent(path)).ok()?.join(path.file_name()?))
            }
        };
        matches!((file(&self.dest), file(&other.dest)), (Some(a), Some(b)) if a == b)
    }

    /// Write `bytes` (see [`Output::write`]).
    pub(crate) fn write_bytes(&self, bytes: &[u8]) -> Result<(), String> {
        self.write(|w| w.write_all(bytes))
    }
}

/// The temporary file is created beside `target`: its directory must let us.
fn check_directory(flag: &str, path: &Path, target: &Path) -> Result<(), String> {
    use rustix::fs::Access;
    let dir = parent(target);
    if !may(dir, Access::WRITE_OK | Access::EXEC_OK) {
        return Err(fail(
            flag,
            path,
            format!(
                "the directory '{}' is not writable (the file is replaced whole, through a new file beside it)",
                parent(path).display()
            ),
        ));
    }
    Ok(())
}

/// Write through a temporary file beside `target`, renamed over it only once
/// everything is written and on disk.
fn replace(
    target: &Path,
    existing: Option<&Metadata>,
    produce: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let mode = match existing {
        // Set below, once the owner is; created private meanwhile.
        Some(_) => 0o600,
        // The kernel applies the umask, as it does for `>`.
        None => 0o666,
    };
    let file = tempfile::Builder::new()
        .prefix(".specgen-")
        .permissions(fs::Permissions::from_mode(mode))
        .tempfile_in(parent(target))?;
    let guard = crate::interrupt::Pending::register(file.path());
    if let Some(m) = existing {
        if rustix::process::geteuid().is_root() {
            std::os::unix::fs::fchown(file.as_file(), Some(m.uid()), Some(m.gid()))?;
        } else {
            // Keep the group where the user belongs to it, as `>` does.
            let _ = std::os::unix::fs::fchown(file.as_file(), None, Some(m.gid()));
        }
        // After chown, which may clear the set-id bits; writing as `>` clears them too.
        let kept = m.permissions().mode() & 0o1777;
        file.as_file()
            .set_permissions(fs::Permissions::from_mode(kept))?;
    }
    {
        let mut w = BufWriter::with_capacity(1 << 16, file.as_file());
        produce(&mut w)?;
        w.flush()?;
    }
    file.as_file().sync_all()?;
    guard.persist(file, target)
}
