//! GLSL: naga validates and evaluates, glslangValidator compiles and spirv-opt
//! folds the helpers' result.

use crate::naga_eval::{constant_values, parse_glsl, validate};
use crate::tables::*;
use crate::tools::{folded_output, glslang, require_glslang};
use specgen::Table;
use specgen::emit::Format;

/// The emitted GLSL inside a minimal fragment shader that uses every constant.
fn shader(table: &Table, snippet: bool) -> String {
    let n = table.samples.len();
    let inputs = format!("vec3[{n}]({})", vec3_list(&probe_inputs(n), "vec3", ""));
    let body = if snippet {
        format!(
            "    vec3 s[{n}] = {inputs};\n    \
             o = vec4(specgenCombine(s), specgenIor(1.5, 40.0, 1) + specgenIorGltf(1.6, 0.5, {}));\n",
            n - 1
        )
    } else {
        let terms: Vec<String> = (0..n).map(|i| format!("K{i} * vec3(0.5)")).collect();
        format!("    o = vec4({}, offsets[{}]);\n", terms.join(" + "), n - 1)
    };
    format!(
        "#version 450\n{}layout(location = 0) out vec4 o;\nvoid main() {{\n{body}}}\n",
        code(table, Format::Glsl, snippet)
    )
}

#[test]
fn parses_and_validates_in_a_fragment_shader() {
    for config in configs() {
        let table = table(config);
        for snippet in [false, true] {
            let source = shader(&table, snippet);
            validate(&parse_glsl(&source), &format!("GLSL:\n{source}"));
        }
    }
}

#[test]
fn matrices_are_columns_as_naga_evaluates_them() {
    for table in probe_tables() {
        let module = parse_glsl(&shader(&table, true));
        for s in &table.samples {
            let want: Vec<f64> = (0..3).flat_map(|c| s.matrix.column(c)).collect();
            let got = constant_values(&module, &format!("K{}", s.index));
            // The reference layout prints 8 decimals.
            assert_eq!(got.len(), 9);
            for (g, w) in got.iter().zip(&want) {
                assert!(
                    (g - w).abs() <= 5e-9 + 1e-7 * w.abs(),
                    "K{}: {got:?} vs {want:?}",
                    s.index
                );
            }
        }
    }
}

#[test]
fn helpers_compiled_by_glslang_match_the_library() {
    if !require_glslang() {
        return;
    }
    for config in configs().into_iter().step_by(7) {
        let table = table(config);
        glslang(&shader(&table, false), "plain.frag", &[]);
    }
    for table in probe_tables() {
        let spv = glslang(
            &shader(&table, true),
            &format!("glsl-{}.frag", table.samples.len()),
            &[],
        );
        let got = folded_output(&spv);
        // The reference layout's 8 decimals limit the agreement.
        let want = probe_expected(&table);
        for k in 0..4 {
            assert!(
                (got[k] - want[k]).abs() <= 1e-6,
                "GLSL: {got:?} vs {want:?}"
            );
        }
    }
}

/// The emitted GLSL of a sequence inside a minimal fragment shader: the
/// helpers drawing frame `f`, or (without them) a use of the last entries.
fn frames_shader(frames: &specgen::Frames, snippet: bool, f: usize) -> String {
    let (m, n) = (frames.len(), frames[0].samples.len());
    let body = if snippet {
        let frame = counter(f, m);
        format!(
            "    vec3 s[{n}] = vec3[{n}]({});\n    \
             o = vec4(specgenCombine({frame}, s), \
             specgenIor(1.5, 40.0, {frame}, 1) + specgenIorGltf(1.6, 0.5, {frame}, {}));\n",
            vec3_list(&probe_inputs(n), "vec3", ""),
            n - 1
        )
    } else {
        let last = m * n - 1;
        format!("    o = vec4(K[0] * vec3(0.5) + K[{last}] * vec3(0.5), offsets[{last}]);\n")
    };
    format!(
        "#version 450\n{}layout(location = 0) out vec4 o;\nvoid main() {{\n{body}}}\n",
        frames_code(frames, Format::Glsl, snippet)
    )
}

#[test]
fn frames_validates_with_naga_and_holds_every_frame() {
    for frames in sequences() {
        for snippet in [false, true] {
            let source = frames_shader(&frames, snippet, frames.len() - 1);
            let module = parse_glsl(&source);
            validate(&module, &format!("GLSL:\n{source}"));
            assert_f32_equal(
                &constant_values(&module, "K"),
                &frames_column_major(&frames),
                &format!("GLSL K, {}", describe(&frames)),
            );
            assert_f32_equal(
                &constant_values(&module, "offsets"),
                &frames_offsets(&frames),
                &format!("GLSL offsets, {}", describe(&frames)),
            );
        }
    }
}

#[test]
fn frames_helpers_compiled_by_glslang_match_each_frame() {
    if !require_glslang() {
        return;
    }
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        glslang(
            &frames_shader(&frames, false, 0),
            &format!("frames-plain-{m}-{n}.frag"),
            &[],
        );
        for (f, table) in frames.iter().enumerate() {
            let spv = glslang(
                &frames_shader(&frames, true, f),
                &format!("frames-{m}-{n}-{f}.frag"),
                &[],
            );
            assert_probe(
                &format!("GLSL via glslang, {}, frame {f}", describe(&frames)),
                table,
                &folded_output(&spv),
            );
        }
    }
}
