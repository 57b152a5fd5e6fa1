//! WGSL: naga validates every configuration and evaluates the constants and
//! the combination; the helpers go through SPIR-V and spirv-opt's folding.

use crate::naga_eval::{constant_values, parse_wgsl, validate};
use crate::tables::*;
use crate::tools::{folded_output, require_glslang, scratch};
use specgen::emit::{EmitOptions, Format, emit, emit_frames};
use specgen::{Mode, Table};

#[test]
fn numbers_agree_with_json() {
    assert_numbers(Format::Wgsl, true);
}

#[test]
fn parses_and_validates_for_every_configuration() {
    for config in configs() {
        let table = table(config);
        for snippet in [false, true] {
            let source = code(&table, Format::Wgsl, snippet);
            validate(&parse_wgsl(&source), &format!("WGSL:\n{source}"));
        }
    }
}

#[test]
fn matrices_are_stored_by_columns_as_naga_evaluates_them() {
    for table in probe_tables() {
        let module = parse_wgsl(&code(&table, Format::Wgsl, false));
        assert_f32_equal(
            &constant_values(&module, "K"),
            &column_major(&table),
            "WGSL K",
        );
        assert_f32_equal(
            &constant_values(&module, "offsets"),
            &table.offsets(),
            "WGSL offsets",
        );
    }
}

/// The WGSL spelling of the probe's fetched colours.
pub(crate) fn inputs(n: usize) -> String {
    format!(
        "array<vec3<f32>, {n}>({})",
        vec3_list(&probe_inputs(n), "vec3<f32>", "")
    )
}

#[test]
fn combination_evaluated_by_naga_matches_the_library() {
    // naga's constant evaluator does the matrix-vector products in WGSL's own
    // semantics.
    for table in probe_tables() {
        let n = table.samples.len();
        let terms: Vec<String> = (0..n).map(|i| format!("K[{i}] * s[{i}]")).collect();
        let source = format!(
            "{}const s = {};\nconst probe = vec4<f32>(max({}, vec3<f32>(0.0)), \
             1.5 + (0.5 / 40.0) * offsets[1] + 1.6 + 0.6 * (0.5 / 20.0) * offsets[{}]);\n",
            code(&table, Format::Wgsl, false),
            inputs(n),
            terms.join(" + "),
            n - 1
        );
        let module = parse_wgsl(&source);
        assert_probe("WGSL const", &table, &constant_values(&module, "probe"));
    }
}

/// A fragment shader calling the WGSL helpers on the probe inputs.
pub(crate) fn probe(table: &Table) -> String {
    let n = table.samples.len();
    format!(
        "{}@fragment\nfn fs_main() -> @location(0) vec4<f32> {{\n    \
         let s = {};\n    \
         return vec4<f32>(specgen_combine(s), specgen_ior(1.5, 40.0, 1u) + specgen_ior_gltf(1.6, 0.5, {}u));\n}}\n",
        code(table, Format::Wgsl, true),
        inputs(n),
        n - 1
    )
}

#[test]
fn helpers_compiled_to_spirv_match_the_library() {
    if !require_glslang() {
        return;
    }
    for table in probe_tables() {
        let source = probe(&table);
        let module = parse_wgsl(&source);
        let info = validate(&module, &source);
        let words = naga::back::spv::write_vec(
            &module,
            &info,
            &naga::back::spv::Options::default(),
            Some(&naga::back::spv::PipelineOptions {
                shader_stage: naga::ShaderStage::Fragment,
                entry_point: "fs_main".to_string(),
            }),
        )
        .unwrap();
        let spv = scratch(&format!("wgsl-{}.spv", table.samples.len()));
        let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
        std::fs::write(&spv, bytes).unwrap();
        assert_probe("WGSL via SPIR-V", &table, &folded_output(&spv));
    }
}

#[test]
fn debug_comments_keep_the_module_valid() {
    let table = sized(5, Mode::Linear);
    let options = EmitOptions {
        debug: true,
        snippet: true,
        ..EmitOptions::default()
    };
    let wgsl = emit(&table, Format::Wgsl, options);
    assert!(wgsl.starts_with("// Debug Info:"), "{wgsl}");
    validate(&parse_wgsl(&wgsl), &wgsl);
    // A sequence's block names each frame.
    for frames in sequences() {
        let wgsl = emit_frames(&frames, Format::Wgsl, options);
        assert!(wgsl.starts_with("// Frame 0 of "), "{wgsl}");
        validate(&parse_wgsl(&wgsl), &wgsl);
    }
}

#[test]
fn frames_validates_and_naga_evaluates_each_frame() {
    for frames in sequences() {
        let n = frames[0].samples.len();
        for snippet in [false, true] {
            let source = frames_code(&frames, Format::Wgsl, snippet);
            validate(&parse_wgsl(&source), &format!("WGSL:\n{source}"));
        }
        let mut source = frames_code(&frames, Format::Wgsl, false);
        source.push_str(&format!("const s = {};\n", inputs(n)));
        for f in 0..frames.len() {
            let k = f * n;
            let terms: Vec<String> = (0..n).map(|i| format!("K[{}] * s[{i}]", k + i)).collect();
            source.push_str(&format!(
                "const probe{f} = vec4<f32>(max({}, vec3<f32>(0.0)), \
                 1.5 + (0.5 / 40.0) * offsets[{}] + 1.6 + 0.6 * (0.5 / 20.0) * offsets[{}]);\n",
                terms.join(" + "),
                k + 1,
                k + n - 1
            ));
        }
        let module = parse_wgsl(&source);
        assert_f32_equal(
            &constant_values(&module, "K"),
            &frames_column_major(&frames),
            &format!("WGSL K, {}", describe(&frames)),
        );
        assert_f32_equal(
            &constant_values(&module, "offsets"),
            &frames_offsets(&frames),
            &format!("WGSL offsets, {}", describe(&frames)),
        );
        for (f, table) in frames.iter().enumerate() {
            assert_probe(
                &format!("WGSL const, frame {f}"),
                table,
                &constant_values(&module, &format!("probe{f}")),
            );
        }
    }
}

#[test]
fn frames_helpers_compiled_to_spirv_match_each_frame() {
    if !require_glslang() {
        return;
    }
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        for (f, table) in frames.iter().enumerate() {
            let frame = counter(f, m);
            let source = format!(
                "{}@fragment\nfn fs_main() -> @location(0) vec4<f32> {{\n    \
                 let s = {};\n    \
                 return vec4<f32>(specgen_combine({frame}u, s), \
                 specgen_ior(1.5, 40.0, {frame}u, 1u) + specgen_ior_gltf(1.6, 0.5, {frame}u, {}u));\n}}\n",
                frames_code(&frames, Format::Wgsl, true),
                inputs(n),
                n - 1
            );
            let module = parse_wgsl(&source);
            let info = validate(&module, &source);
            let words = naga::back::spv::write_vec(
                &module,
                &info,
                &naga::back::spv::Options::default(),
                Some(&naga::back::spv::PipelineOptions {
                    shader_stage: naga::ShaderStage::Fragment,
                    entry_point: "fs_main".to_string(),
                }),
            )
            .unwrap();
            let spv = scratch(&format!("wgsl-frames-{m}-{n}-{f}.spv"));
            let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
            std::fs::write(&spv, bytes).unwrap();
            assert_probe(
                &format!("WGSL via SPIR-V, {}, frame {f}", describe(&frames)),
                table,
                &folded_output(&spv),
            );
        }
    }
}
