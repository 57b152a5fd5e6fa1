//! The reference tool's exact output for the flag sets in `tests/data/reference/index.json`
//! (copied from Google Filament's `tools/specgen`): ours must match byte for byte.

use assert_cmd::Command;
use serde_json::Value;
use std::path::PathBuf;

fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/reference")
}

#[test]
fn every_reference_file_is_reproduced_byte_for_byte() {
    let index: Value =
        serde_json::from_str(&std::fs::read_to_string(reference_dir().join("index.json")).unwrap())
            .unwrap();
    let entries = index.as_array().unwrap();
    assert!(entries.len() >= 5);
    let mut failures = Vec::new();
    for entry in entries {
        let file = entry["file"].as_str().unwrap();
        let args: Vec<&str> = entry["args"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_str().unwrap())
            .collect();
        let expected = std::fs::read_to_string(reference_dir().join(file)).unwrap();
        let out = Command::cargo_bin("specgen")
            .unwrap()
            .args(&args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{file}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let got = String::from_utf8(out.stdout).unwrap();
        if got != expected {
            failures.push(format!(
                "{file} ({})\n--- got\n{got}--- expected\n{expected}",
                args.join(" ")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn default_flags_give_the_constants_filament_ships() {
    // No flags at all means -n 4 --mode fraunhofer --dispersion cauchy --format text.
    let expected = std::fs::read_to_string(
        reference_dir().join("n4-fraunhofer-420-680-cauchy-analytic-correct.text"),
    )
    .unwrap();
    Command::cargo_bin("specgen")
        .unwrap()
        .assert()
        .success()
        .stdout(expected);
}
