//! `--output` behaves as the shell's `>` would, with regular files replaced
//! atomically, and is checked before any work in every command.

use crate::common::{refused, specgen};
use std::fs;
use std::os::unix::fs::{FileTypeExt, MetadataExt, PermissionsExt};
use std::path::Path;
use std::process::{Command, Stdio};

fn bin() -> std::path::PathBuf {
    assert_cmd::cargo::cargo_bin("specgen")
}

fn ok(args: &[&str]) -> Vec<u8> {
    let out = specgen().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{args:?}: {out:?}");
    out.stdout
}

fn is_root() -> bool {
    fs::metadata("/proc/self")
        .map(|m| m.uid() == 0)
        .unwrap_or(false)
}

/// A path as a test passes it.
fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn directories_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    refused(&["-o", s(dir.path())], "it is a directory");
}

#[test]
fn dash_is_standard_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = specgen()
        .current_dir(dir.path())
        .args(["-o", "-"])
        .output()
        .unwrap();
    assert_eq!(out.stdout, ok(&[]));
    assert!(
        !dir.path().join("-").exists(),
        "-o - created a file named -"
    );
}

#[test]
fn devices_and_fifos_are_written_in_place() {
    ok(&["-o", "/dev/null"]);
    assert!(
        fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device()
    );
    let out = specgen().args(["-o", "/dev/full"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("cannot write --output '/dev/full': no space left on device"),
        "{stderr}"
    );
    assert!(!stderr.contains(".specgen"), "{stderr}");
    // /dev/stdout is standard output, whatever it is.
    let out = specgen().args(["-o", "/dev/stdout"]).output().unwrap();
    assert_eq!(out.stdout, ok(&[]));

    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let reader = Command::new("cat")
        .arg(&fifo)
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    ok(&["-f", "json", "-o", s(&fifo)]);
    let got = reader.wait_with_output().unwrap().stdout;
    assert_eq!(
        got,
        ok(&["-f", "json"]),
        "the FIFO's reader gets the output"
    );
    assert!(fs::metadata(&fifo).unwrap().file_type().is_fifo());
}

#[test]
fn links_modes_and_owners_are_kept() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("target.txt");
    fs::write(&target, "old").unwrap();
    fs::set_permissions(&target, fs::Permissions::from_mode(0o600)).unwrap();
    let link = dir.path().join("link.txt");
    std::os::unix::fs::symlink("target.txt", &link).unwrap();
    ok(&["-n", "3", "-o", s(&link)]);
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink(),
        "link kept"
    );
    assert_eq!(
        fs::read(&target).unwrap(),
        ok(&["-n", "3"]),
        "target replaced"
    );
    assert_eq!(
        fs::metadata(&target).unwrap().permissions().mode() & 0o7777,
        0o600
    );

    let hard = dir.path().join("hard.txt");
    fs::hard_link(&target, &hard).unwrap();
    ok(&["-f", "glsl", "-o", s(&hard)]);
    assert_eq!(
        fs::read(&target).unwrap(),
        ok(&["-f", "glsl"]),
        "both names see the new text"
    );
    assert_eq!(
        fs::metadata(&target).unwrap().ino(),
        fs::metadata(&hard).unwrap().ino()
    );

    // A dangling link: the file it names is created.
    let dangling = dir.path().join("dangling");
    std::os::unix::fs::symlink("created.txt", &dangling).unwrap();
    ok(&["-o", s(&dangling)]);
    assert!(dir.path().join("created.txt").is_file());
    assert!(
        fs::symlink_metadata(&dangling)
            .unwrap()
            .file_type()
            .is_symlink()
    );

    if is_root() {
        let owned = dir.path().join("owned.txt");
        fs::write(&owned, "x").unwrap();
        std::os::unix::fs::chown(&owned, Some(65534), Some(65534)).unwrap();
        ok(&["-o", s(&owned)]);
        let m = fs::metadata(&owned).unwrap();
        assert_eq!((m.uid(), m.gid()), (65534, 65534), "root keeps the owner");
    } else {
        eprintln!("skipped: keeping another user's ownership needs root");
    }
}

#[test]
fn new_files_get_0666_minus_the_umask() {
    let dir = tempfile::tempdir().unwrap();
    for (umask, mode) in [("077", 0o600), ("022", 0o644), ("002", 0o664)] {
        let path = dir.path().join(format!("new-{umask}"));
        let status = Command::new("sh")
            .args([
                "-c",
                &format!("umask {umask}; exec \"$0\" -o \"$1\""),
                s(&bin()),
                s(&path),
            ])
            .status()
            .unwrap();
        assert!(status.success());
        assert_eq!(
            fs::metadata(&path).unwrap().permissions().mode() & 0o777,
            mode,
            "umask {umask}"
        );
    }
}

/// Run `specgen args` as the unprivileged user nobody, if this process may.
fn as_nobody(args: &[&str]) -> Option<std::process::Output> {
    if !is_root() || Command::new("setpriv").arg("--version").output().is_err() {
        eprintln!("skipped: running as another user needs root and setpriv");
        return None;
    }
    Some(
        Command::new("setpriv")
            .args(["--reuid=65534", "--regid=65534", "--clear-groups"])
            .arg(bin())
            .args(args)
            .output()
            .unwrap(),
    )
}

#[test]
fn targets_the_user_could_not_write_are_refused_untouched() {
    let dir = tempfile::tempdir().unwrap();
    fs::set_permissions(dir.path(), fs::Permissions::from_mode(0o777)).unwrap();
    let root_file = dir.path().join("root.txt");
    fs::write(&root_file, "root's").unwrap();
    fs::set_permissions(&root_file, fs::Permissions::from_mode(0o644)).unwrap();
    let Some(out) = as_nobody(&["-o", s(&root_file)]) else {
        return;
    };
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("permission denied"), "{stderr}");
    assert_eq!(fs::read_to_string(&root_file).unwrap(), "root's");

    let read_only = dir.path().join("ro.txt");
    fs::write(&read_only, "mine").unwrap();
    std::os::unix::fs::chown(&read_only, Some(65534), Some(65534)).unwrap();
    fs::set_permissions(&read_only, fs::Permissions::from_mode(0o444)).unwrap();
    let out = as_nobody(&["-o", s(&read_only)]).unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(fs::read_to_string(&read_only).unwrap(), "mine");

    // A device the user may write: in place, and no temporary path in any message.
    let out = as_nobody(&["-o", "/dev/null"]).unwrap();
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let out = as_nobody(&["-o", "/dev/x"]).unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(!stderr.contains(".specgen"), "{stderr}");
    assert!(fs::read_dir(dir.path()).unwrap().all(|e| {
        !e.unwrap()
            .file_name()
            .to_string_lossy()
            .starts_with(".specgen")
    }));
}

#[test]
fn the_output_is_checked_before_any_work_in_every_command() {
    // The output is refused first although the configuration is also bad,
    // or (the last case) would take seconds and a lot of memory to compute.
    for args in [
        &["--min", "700", "--max", "600", "-o", "/nonexistent/x"][..],
        &[
            "eval",
            "--min",
            "700",
            "--max",
            "600",
            "-o",
            "/nonexistent/x",
        ],
        &[
            "plot",
            "--min",
            "700",
            "--max",
            "600",
            "-o",
            "/nonexistent/x.png",
        ],
        &[
            "preview",
            "--min",
            "700",
            "--max",
            "600",
            "-o",
            "/nonexistent/x.png",
        ],
        &["--list-materials", "-o", "/nonexistent/x"],
        // Before the images are read (they do not exist either).
        &[
            "compare",
            "/nonexistent/truth.exr",
            "/nonexistent/approx.exr",
            "-o",
            "/nonexistent/x.png",
        ],
        &[
            "-n",
            "1024",
            "--method",
            "spectral",
            "--frames",
            "1024",
            "-f",
            "json",
            "-o",
            "/nonexistent/x",
        ],
    ] {
        let out = specgen().args(args).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(
            stderr.contains("cannot write --output '/nonexistent/x"),
            "{args:?}: {stderr}"
        );
        assert!(stderr.contains("does not exist"), "{args:?}: {stderr}");
    }
}

#[test]
fn a_signal_during_the_write_removes_the_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("big.json");
    let temporary = || {
        fs::read_dir(dir.path()).unwrap().any(|e| {
            e.unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with(".specgen-")
        })
    };
    for (signal, status) in [("TERM", 143), ("INT", 130)] {
        // The signal can land after the rename (the write is then whole and
        // stays, as it should); try again until one lands during the write.
        let interrupted = (0..20).any(|_| {
            let mut child = Command::new(bin())
                .args([
                    "-n", "256", "--method", "spectral", "--frames", "64", "-f", "json", "-o",
                ])
                .arg(&target)
                .spawn()
                .unwrap();
            // Wait for the temporary file to appear: the write has begun.
            let start = std::time::Instant::now();
            while !temporary() && child.try_wait().unwrap().is_none() {
                assert!(start.elapsed().as_secs() < 300);
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            let kill = Command::new("kill")
                .args([&format!("-{signal}"), &child.id().to_string()])
                .status()
                .unwrap();
            let code = child.wait().unwrap().code();
            assert!(!temporary(), "SIG{signal} left the temporary file");
            if target.exists() {
                // Finished first: the file is the whole table.
                let text = fs::read_to_string(&target).unwrap();
                serde_json::from_str::<serde_json::Value>(&text).unwrap();
                fs::remove_file(&target).unwrap();
                return false;
            }
            assert!(kill.success());
            assert_eq!(code, Some(status), "SIG{signal}");
            true
        });
        assert!(interrupted, "SIG{signal} never landed during the write");
    }
}
