//! HLSL: glslangValidator compiles every configuration; folding the helpers'
//! result shows the constructor is read by rows.

use crate::tables::*;
use crate::tools::{folded_output, glslang, require_glslang};
use specgen::emit::{EmitOptions, Format, emit, emit_frames};
use specgen::{Mode, Table};

#[test]
fn numbers_agree_with_json_listed_by_rows() {
    assert_numbers(Format::Hlsl, false);
}

fn shader(table: &Table) -> String {
    let n = table.samples.len();
    format!(
        "{}float4 main() : SV_Target0\n{{\n    \
         float3 s[{n}] = {{ {} }};\n    \
         return float4(specgenCombine(s), specgenIor(1.5, 40.0, 1) + specgenIorGltf(1.6, 0.5, {}));\n}}\n",
        code(table, Format::Hlsl, true),
        vec3_list(&probe_inputs(n), "float3", ""),
        n - 1
    )
}

#[test]
fn compiles_with_glslang_for_every_configuration() {
    if !require_glslang() {
        return;
    }
    for (i, config) in configs().into_iter().enumerate() {
        let table = table(config);
        let constants_only = format!(
            "{}float4 main() : SV_Target0\n{{\n    return float4(mul(K[0], float3(1.0, 1.0, 1.0)), offsets[{}]);\n}}\n",
            code(&table, Format::Hlsl, false),
            table.samples.len() - 1
        );
        glslang(
            &constants_only,
            &format!("plain-{i}.hlsl"),
            &["-D", "-e", "main"],
        );
        glslang(
            &shader(&table),
            &format!("full-{i}.hlsl"),
            &["-D", "-e", "main"],
        );
    }
}

#[test]
fn helpers_compiled_by_glslang_match_the_library() {
    // Folding mul(K[n], s[n]) shows HLSL reads the constructor by rows.
    if !require_glslang() {
        return;
    }
    for table in probe_tables() {
        let spv = glslang(
            &shader(&table),
            &format!("hlsl-{}.hlsl", table.samples.len()),
            &["-D", "-e", "main"],
        );
        assert_probe("HLSL via glslang", &table, &folded_output(&spv));
    }
}

#[test]
fn lists_each_matrix_by_rows() {
    for table in probe_tables() {
        let text = code(&table, Format::Hlsl, false);
        let blocks: Vec<&str> = text.split("float3x3(").skip(1).collect();
        assert_eq!(blocks.len(), table.samples.len());
        for (s, block) in table.samples.iter().zip(blocks) {
            let rows: Vec<Vec<f64>> = block
                .split(')')
                .next()
                .unwrap()
                .lines()
                .map(literals)
                .filter(|r| !r.is_empty())
                .collect();
            assert_eq!(rows.len(), 3, "{block}");
            for r in 0..3 {
                let want: Vec<f64> = s.matrix.0[r].to_vec();
                assert_f32_equal(&rows[r], &want, &format!("K[{}] row {r}", s.index));
            }
        }
    }
}

#[test]
fn debug_comments_keep_the_shader_compiling() {
    if !require_glslang() {
        return;
    }
    let table = sized(5, Mode::Linear);
    let options = EmitOptions {
        debug: true,
        snippet: true,
        ..EmitOptions::default()
    };
    let hlsl = format!(
        "{}float4 main() : SV_Target0 {{\n    return float4(mul(K[1], float3(1.0, 1.0, 1.0)), offsets[4]);\n}}\n",
        emit(&table, Format::Hlsl, options)
    );
    glslang(&hlsl, "debug.hlsl", &["-D", "-e", "main"]);
    let frames = &sequences()[0];
    let hlsl = format!(
        "{}float4 main() : SV_Target0 {{\n    return float4(mul(K[1], float3(1.0, 1.0, 1.0)), offsets[4]);\n}}\n",
        emit_frames(frames, Format::Hlsl, options)
    );
    assert!(
        hlsl.starts_with("// Frame 0 of 2:\n// Debug Info:"),
        "{hlsl}"
    );
    glslang(&hlsl, "debug-frames.hlsl", &["-D", "-e", "main"]);
}

#[test]
fn frames_compiles_with_glslang_and_matches_each_frame() {
    if !require_glslang() {
        return;
    }
    for frames in sequences() {
        let (m, n) = (frames.len(), frames[0].samples.len());
        let last = m * n - 1;
        let constants_only = format!(
            "{}float4 main() : SV_Target0\n{{\n    \
             return float4(mul(K[{last}], float3(1.0, 1.0, 1.0)), offsets[{last}]);\n}}\n",
            frames_code(&frames, Format::Hlsl, false),
        );
        glslang(
            &constants_only,
            &format!("frames-plain-{m}-{n}.hlsl"),
            &["-D", "-e", "main"],
        );
        for (f, table) in frames.iter().enumerate() {
            let frame = counter(f, m);
            let source = format!(
                "{}float4 main() : SV_Target0\n{{\n    \
                 float3 s[{n}] = {{ {} }};\n    \
                 return float4(specgenCombine({frame}, s), \
                 specgenIor(1.5, 40.0, {frame}, 1) + specgenIorGltf(1.6, 0.5, {frame}, {}));\n}}\n",
                frames_code(&frames, Format::Hlsl, true),
                vec3_list(&probe_inputs(n), "float3", ""),
                n - 1
            );
            let spv = glslang(
                &source,
                &format!("frames-{m}-{n}-{f}.hlsl"),
                &["-D", "-e", "main"],
            );
            assert_probe(
                &format!("HLSL via glslang, {}, frame {f}", describe(&frames)),
                table,
                &folded_output(&spv),
            );
        }
    }
}
