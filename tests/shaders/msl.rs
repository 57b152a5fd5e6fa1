//! Metal: the constants against naga's own MSL translation, the helpers on a
//! C++ model of the parts of Metal they use.

use crate::naga_eval::{parse_wgsl, validate};
use crate::tables::*;
use crate::tools::{compile_and_run_cxx, require_cxx};
use specgen::emit::Format;

#[test]
fn numbers_agree_with_json() {
    assert_numbers(Format::Msl, true);
}

#[test]
fn constants_agree_with_nagas_translation_of_the_wgsl() {
    for table in probe_tables() {
        let source = crate::wgsl::probe(&table);
        let module = parse_wgsl(&source);
        let info = validate(&module, &source);
        let (naga_msl, _) = naga::back::msl::write_string(
            &module,
            &info,
            &naga::back::msl::Options::default(),
            &naga::back::msl::PipelineOptions::default(),
        )
        .unwrap();
        // naga declares the matrices as a `constant` of an array type built
        // from `metal::float3x3(metal::float3(...), ...)`, columns as ours.
        let start = naga_msl
            .find("constant type")
            .unwrap_or_else(|| panic!("no module constant in naga's MSL:\n{naga_msl}"));
        let decl_end = start + naga_msl[start..].find(";\n").unwrap();
        let naga_numbers = literals(
            &naga_msl[start..decl_end]
                .replace("f,", ",")
                .replace("f)", ")"),
        );
        let ours = code(&table, Format::Msl, false);
        let ours_k = &ours[ours.find("constant metal::float3x3 K").unwrap()
            ..ours.find("constant float offsets").unwrap()];
        let our_numbers = literals(&ours_k.replace('f', ""));
        assert!(
            naga_msl.contains("metal::float3x3(metal::float3("),
            "{naga_msl}"
        );
        assert_f32_equal(&our_numbers, &naga_numbers, "our MSL K against naga's MSL");
        assert_f32_equal(
            &our_numbers,
            &column_major(&table),
            "our MSL K against the library",
        );
    }
}

/// A stand-in for the parts of Metal the emitted block uses, with Metal's
/// semantics: `float3x3(c0, c1, c2)` takes columns and `m * v` is
/// `c0 * v.x + c1 * v.y + c2 * v.z`. Address spaces have no meaning on a CPU.
const METAL_SHIM: &str = r#"
#include <algorithm>
#include <cstdio>
#define constant const
#define thread
namespace metal {
struct float3 {
    float x, y, z;
    constexpr float3(float a, float b, float c) : x(a), y(b), z(c) {}
    constexpr explicit float3(float a) : x(a), y(a), z(a) {}
};
inline float3 operator*(float3 v, float k) { return float3(v.x * k, v.y * k, v.z * k); }
inline float3 operator+(float3 a, float3 b) { return float3(a.x + b.x, a.y + b.y, a.z + b.z); }
inline float3& operator+=(float3& a, float3 b) { a = a + b; return a; }
inline float3 max(float3 a, float3 b) {
    return float3(std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z));
}
struct float3x3 {
    float3 c0, c1, c2;
    constexpr float3x3(float3 a, float3 b, float3 c) : c0(a), c1(b), c2(c) {}
};
inline float3 operator*(const float3x3& m, float3 v) { return m.c0 * v.x + m.c1 * v.y + m.c2 * v.z; }
}
"#;

#[test]
fn helpers_on_a_model_of_metal_match_the_library() {
    let Some(cxx) = require_cxx() else { return };
    for table in probe_tables() {
        let n = table.samples.len();
        let source = format!(
            "{METAL_SHIM}{}int main() {{\n    \
             metal::float3 s[{n}] = {{{}}};\n    \
             metal::float3 c = specgenCombine(s);\n    \
             std::printf(\"%.9g %.9g %.9g %.9g\\n\", c.x, c.y, c.z, \
             specgenIor(1.5f, 40.0f, 1) + specgenIorGltf(1.6f, 0.5f, {}));\n}}\n",
            code(&table, Format::Msl, true),
            vec3_list(&probe_inputs(n), "metal::float3", "f"),
            n - 1
        );
        let got = compile_and_run_cxx(&cxx, &source, &format!("msl-{n}"));
        assert_probe("MSL model", &table, &got);
    }
}

#[test]
fn frames_constants_and_helpers_match_the_library() {
    for frames in sequences() {
        let text = frames_code(&frames, Format::Msl, false);
        let k = &text[text.find("constant metal::float3x3 K").unwrap()
            ..text.find("constant float offsets").unwrap()];
        assert_f32_equal(
            &literals(&k.replace('f', "")),
            &frames_column_major(&frames),
            &format!("MSL K, {}", describe(&frames)),
        );
    }
    let Some(cxx) = require_cxx() else { return };
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let source = format!(
            "{METAL_SHIM}{}int main() {{\n    \
             metal::float3 s[{n}] = {{{}}};\n    \
             for (int f = 0; f < SPECGEN_FRAMES; ++f) {{\n        \
             const int frame = f + 2 * SPECGEN_FRAMES;\n        \
             metal::float3 c = specgenCombine(frame, s);\n        \
             std::printf(\"%.9g %.9g %.9g %.9g\\n\", c.x, c.y, c.z, \
             specgenIor(1.5f, 40.0f, frame, 1) + specgenIorGltf(1.6f, 0.5f, frame, {}));\n    }}\n}}\n",
            frames_code(&frames, Format::Msl, true),
            vec3_list(&probe_inputs(n), "metal::float3", "f"),
            n - 1
        );
        let got = compile_and_run_cxx(&cxx, &source, &format!("msl-frames-{m}-{n}"));
        assert_frame_probes("MSL model", &frames, &got);
    }
}
