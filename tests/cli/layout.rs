//! `--layout` and `--data` at the binary: past a format's constant limit the
//! shader formats write the buffer form and its data, or refuse with one line
//! naming the limit, the count and the way out; every refusal leaves stdout
//! empty and both files as they were.

use crate::common::{refused, specgen};
use specgen::emit::buffer;

/// 16 × 86 = 1376 matrices: past Tint's 1365, within ANGLE's 1820.
const PAST_WGSL: &[&str] = &["-n", "16", "--method", "spectral", "--frames", "86"];

fn with<'a>(base: &[&'a str], more: &[&'a str]) -> Vec<&'a str> {
    base.iter().chain(more).copied().collect()
}

#[test]
fn past_the_limit_without_data_the_shader_is_refused_naming_limit_count_and_way_out() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("k.wgsl");
    let out_s = out.to_str().unwrap();
    for needle in [
        "1376 matrices",
        "1365",
        "Tint",
        "--data FILE",
        "--layout constants",
    ] {
        refused(&with(PAST_WGSL, &["-f", "wgsl", "-o", out_s]), needle);
    }
    assert!(!out.exists(), "a refused run created --output");
    // GLSL's limit is ANGLE's.
    refused(
        &[
            "-n", "16", "--method", "spectral", "--frames", "114", "-f", "glsl",
        ],
        "1824 matrices (N x frames) pass the 1820 that glsl constants compile in (ANGLE",
    );
    // Within it, constants as before.
    specgen()
        .args(with(PAST_WGSL, &["-f", "glsl"]))
        .assert()
        .success();
}

#[test]
fn layout_and_data_that_do_not_fit_are_refused_leaving_both_files() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("k.bin");
    let data_s = data.to_str().unwrap();
    let out = dir.path().join("k.txt");
    let out_s = out.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["--layout", "buffer", "-f", "cpp"],
            "invalid --layout buffer for --format cpp: the cpp format has no buffer form",
        ),
        (&["--layout", "buffer", "-f", "json"], "--layout"),
        (&["--layout", "buffer", "-f", "msl"], "--layout"),
        (
            &["--layout", "buffer", "-f", "wgsl"],
            "--layout buffer needs --data FILE",
        ),
        (&["--layout", "tiled"], "--layout"),
        (
            &["-f", "wgsl", "--data", data_s],
            "fit wgsl constants (up to 1365",
        ),
        (
            &["-f", "rust", "--data", data_s],
            "invalid --data for --format rust",
        ),
        (&["--data", data_s], "invalid --data for --format text"),
        (
            &["-f", "glsl", "--layout", "constants", "--data", data_s],
            "invalid --data with --layout constants",
        ),
        (
            &["-f", "wgsl", "--layout", "buffer", "--data", "-"],
            "invalid --data '-'",
        ),
        (
            &[
                "-f", "hlsl", "--layout", "buffer", "--data", out_s, "-o", out_s,
            ],
            "same file as --output",
        ),
        (
            &[
                "-f",
                "hlsl",
                "--layout",
                "buffer",
                "--data",
                dir.path().to_str().unwrap(),
            ],
            "cannot write --data",
        ),
        // A bad configuration is refused first, as without the flags.
        (
            &[
                "-n", "0", "-f", "wgsl", "--layout", "buffer", "--data", data_s,
            ],
            "--n",
        ),
        // The subcommands write no shader.
        (&["eval", "--layout", "buffer"], "--layout"),
    ];
    for &(args, needle) in cases {
        let args = with(args, &["-o", out_s]);
        refused(&args, needle);
        assert!(!data.exists() && !out.exists(), "{args:?} created a file");
    }
    // Existing files stay as they were.
    std::fs::write(&data, "keep").unwrap();
    std::fs::write(&out, "keep").unwrap();
    refused(&["-f", "wgsl", "--data", data_s, "-o", out_s], "--data");
    refused(
        &with(
            PAST_WGSL,
            &[
                "-f", "wgsl", "--layout", "buffer", "--data", data_s, "-n", "x",
            ],
        ),
        "--n",
    );
    // The same file spelled another way.
    std::fs::create_dir(dir.path().join("sub")).unwrap();
    let again = dir.path().join("sub/../k.txt");
    refused(
        &[
            "-f",
            "hlsl",
            "--layout",
            "buffer",
            "--data",
            again.to_str().unwrap(),
            "-o",
            out_s,
        ],
        "same file as --output",
    );
    let missing = dir.path().join("no/such/k.wgsl");
    refused(
        &with(
            PAST_WGSL,
            &[
                "-f",
                "wgsl",
                "--data",
                data_s,
                "-o",
                missing.to_str().unwrap(),
            ],
        ),
        "cannot write --output",
    );
    assert_eq!(std::fs::read_to_string(&data).unwrap(), "keep");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "keep");
}

#[test]
fn the_buffer_form_and_its_data_are_written_together() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("k.bin");
    let out = dir.path().join("k.wgsl");
    let args = with(
        PAST_WGSL,
        &[
            "-f",
            "wgsl",
            "--snippet",
            "--data",
            data.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ],
    );
    let run = specgen().args(&args).output().unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(run.stdout.is_empty());
    let code = std::fs::read_to_string(&out).unwrap();
    assert!(
        code.contains("var<storage, read> specgen_table: SpecgenTable;"),
        "{code}"
    );
    assert!(code.contains("fn specgen_combine(frame: u32, "), "{code}");
    // The data is the library's, for the same table.
    let config = specgen::cli::options([("n", "16"), ("method", "spectral"), ("frames", "86")])
        .unwrap()
        .config;
    let frames = specgen::generate_frames(&config).unwrap();
    assert_eq!(std::fs::read(&data).unwrap(), buffer::data(&frames));
    // Only the two files: no temporary file left.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);

    // On request at any size, and to standard output beside the data file.
    let small = specgen()
        .args([
            "-f",
            "glsl",
            "--layout",
            "buffer",
            "--data",
            data.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(small.status.success());
    let glsl = String::from_utf8(small.stdout).unwrap();
    assert!(
        glsl.contains("uniform highp sampler2D specgenTable;"),
        "{glsl}"
    );
    assert_eq!(
        std::fs::read(&data).unwrap(),
        buffer::data(&specgen::generate_frames(&specgen::Config::default()).unwrap())
    );

    // --layout constants keeps the constants past the limit, for a compiler
    // that takes them (naga, glslang).
    let constants = specgen()
        .args(with(PAST_WGSL, &["-f", "wgsl", "--layout", "constants"]))
        .output()
        .unwrap();
    assert!(constants.status.success());
    let text = String::from_utf8(constants.stdout).unwrap();
    assert!(text.contains("const K: array<mat3x3<f32>, 1376>"));
}
