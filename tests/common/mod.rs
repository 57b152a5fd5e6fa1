//! What the integration tests that run the real binary share.

use assert_cmd::Command;

/// The binary under test.
pub(crate) fn specgen() -> Command {
    Command::cargo_bin("specgen").unwrap()
}

/// Run with `args`, expect a refusal whose single stderr line mentions `needle`.
pub(crate) fn refused(args: &[&str], needle: &str) {
    let out = specgen().args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    assert_eq!(
        stderr.lines().count(),
        1,
        "{args:?}: not one line: {stderr}"
    );
    assert!(
        stderr.contains(needle),
        "{args:?}: {stderr:?} lacks {needle:?}"
    );
}
