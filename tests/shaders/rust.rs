//! Rust: rustc builds the constants as a library and the helpers into a probe.

use crate::tables::*;
use crate::tools::{check_rust_library, run_rust_program, rustc};
use specgen::emit::Format;

#[test]
fn numbers_agree_with_json_listed_by_rows() {
    assert_numbers(Format::Rust, false);
}

#[test]
fn compiles_and_its_combination_matches_the_library() {
    let rustc = rustc();
    for table in probe_tables() {
        let n = table.samples.len();
        let inputs: Vec<String> = probe_inputs(n)
            .iter()
            .map(|s| format!("[{:?}, {:?}, {:?}]", s[0], s[1], s[2]))
            .collect();
        let source = format!(
            "{}\nfn main() {{\n    \
             let s: [[f32; 3]; {n}] = [{}];\n    \
             let c = specgen_combine(&s);\n    \
             let ior = specgen_ior(1.5, 40.0, 1) + specgen_ior_gltf(1.6, 0.5, {});\n    \
             println!(\"{{:e}} {{:e}} {{:e}} {{:e}}\", c[0], c[1], c[2], ior);\n}}\n",
            code(&table, Format::Rust, true),
            inputs.join(", "),
            n - 1
        );
        let out = run_rust_program(&rustc, &format!("rust-{n}"), &source);
        let got: Vec<f64> = out.split_whitespace().map(|w| w.parse().unwrap()).collect();
        assert_probe("Rust", &table, &got);

        // Without the helpers it is still a warning-free library module.
        check_rust_library(
            &rustc,
            &format!("rust-lib-{n}"),
            &code(&table, Format::Rust, false),
        );
    }
}

#[test]
fn frames_compiles_and_matches_each_frame() {
    let rustc = rustc();
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let inputs: Vec<String> = probe_inputs(n)
            .iter()
            .map(|s| format!("[{:?}, {:?}, {:?}]", s[0], s[1], s[2]))
            .collect();
        let source = format!(
            "{}\nfn main() {{\n    \
             assert_eq!(SAMPLES, {n});\n    \
             let s: [[f32; 3]; {n}] = [{}];\n    \
             for f in 0..FRAMES {{\n        \
             let frame = f + 2 * FRAMES;\n        \
             let c = specgen_combine(frame, &s);\n        \
             let ior = specgen_ior(1.5, 40.0, frame, 1) + specgen_ior_gltf(1.6, 0.5, frame, {});\n        \
             println!(\"{{:e}} {{:e}} {{:e}} {{:e}}\", c[0], c[1], c[2], ior);\n    }}\n}}\n",
            frames_code(&frames, Format::Rust, true),
            inputs.join(", "),
            n - 1
        );
        let out = run_rust_program(&rustc, &format!("rust-frames-{m}-{n}"), &source);
        let got: Vec<f64> = out.split_whitespace().map(|w| w.parse().unwrap()).collect();
        assert_frame_probes("Rust", &frames, &got);

        check_rust_library(
            &rustc,
            &format!("rust-frames-lib-{m}-{n}"),
            &frames_code(&frames, Format::Rust, false),
        );
    }
}
