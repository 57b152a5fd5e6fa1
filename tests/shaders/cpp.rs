//! C++: the reference layout with its helpers, compiled and run.

use crate::tables::*;
use crate::tools::{compile_and_run_cxx, require_cxx};
use specgen::emit::Format;

#[test]
fn helpers_compile_and_match_the_library() {
    let Some(cxx) = require_cxx() else { return };
    for table in probe_tables() {
        let n = table.samples.len();
        let inputs: Vec<String> = probe_inputs(n)
            .iter()
            .map(|s| format!("{{{:?}, {:?}, {:?}}}", s[0], s[1], s[2]))
            .collect();
        let source = format!(
            "#include <algorithm>\n#include <array>\n#include <cstddef>\n#include <cstdio>\n{}\
             int main() {{\n    \
             const std::array<std::array<double, 3>, {n}> s = {{{{{}}}}};\n    \
             const std::array<double, 3> c = specgenCombine(s);\n    \
             std::printf(\"%.17g %.17g %.17g %.17g\\n\", c[0], c[1], c[2], \
             specgenIor(1.5, 40.0, 1) + specgenIorGltf(1.6, 0.5, {}));\n}}\n",
            code(&table, Format::Cpp, true),
            inputs.join(", "),
            n - 1
        );
        let got = compile_and_run_cxx(&cxx, &source, &format!("cpp-{n}"));
        // The reference layout's 8 decimals limit the agreement.
        let want = probe_expected(&table);
        for k in 0..4 {
            assert!((got[k] - want[k]).abs() <= 1e-6, "C++: {got:?} vs {want:?}");
        }
    }
}

#[test]
fn frames_compiles_and_matches_each_frame() {
    let Some(cxx) = require_cxx() else { return };
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let inputs: Vec<String> = probe_inputs(n)
            .iter()
            .map(|s| format!("{{{:?}, {:?}, {:?}}}", s[0], s[1], s[2]))
            .collect();
        let source = format!(
            "#include <algorithm>\n#include <array>\n#include <cstddef>\n#include <cstdio>\n{}\
             int main() {{\n    \
             const std::array<std::array<double, 3>, {n}> s = {{{{{}}}}};\n    \
             for (std::size_t f = 0; f < SPECGEN_FRAMES; ++f) {{\n        \
             const std::size_t frame = f + 2 * SPECGEN_FRAMES;\n        \
             const std::array<double, 3> c = specgenCombine(frame, s);\n        \
             std::printf(\"%.17g %.17g %.17g %.17g\\n\", c[0], c[1], c[2], \
             specgenIor(1.5, 40.0, frame, 1) + specgenIorGltf(1.6, 0.5, frame, {}));\n    }}\n}}\n",
            frames_code(&frames, Format::Cpp, true),
            inputs.join(", "),
            n - 1
        );
        let got = compile_and_run_cxx(&cxx, &source, &format!("cpp-frames-{m}-{n}"));
        assert_eq!(got.len(), 4 * m);
        for (f, (table, got)) in frames.iter().zip(got.chunks(4)).enumerate() {
            // Exact doubles: only the order of the additions differs.
            let want = probe_expected(table);
            for k in 0..4 {
                assert!(
                    (got[k] - want[k]).abs() <= 1e-12,
                    "C++, {}, frame {f}: {got:?} vs {want:?}",
                    describe(&frames)
                );
            }
        }
    }
}
