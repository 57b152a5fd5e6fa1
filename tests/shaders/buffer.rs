//! The buffer form: the WGSL validates with naga, the GLSL compiles with
//! glslangValidator (GLSL ES 3.00 as WebGL2 takes it, and to SPIR-V for
//! Vulkan) and naga, the HLSL with glslangValidator; the data holds the
//! table's f32 numbers exactly, and reading it as the documented layout says
//! (a storage buffer, a raw buffer, a texture row by row) gives the very
//! constants the constant form holds and the library's combination.

use crate::naga_eval::{constant_values, parse_wgsl, validate};
use crate::tables::*;
use crate::tools::{glslang, require_glslang};
use specgen::Choice;
use specgen::emit::buffer::{self, TEXELS_PER_ROW};
use specgen::emit::{EmitOptions, Format};
use specgen::{Config, Frames, Method, Spectral};

fn spectral(samples: usize, frames: usize) -> Frames {
    let config = Config {
        method: Method::Spectral(Spectral {
            frames,
            ..Spectral::default()
        }),
        ..Config::spectral(samples)
    };
    specgen::generate_frames(&config).expect("a valid configuration")
}

/// Tables small and large: one frame, several, and past every constant limit
/// (16 × 86 = 1376 matrices, past Tint's; 16 × 128 = 2048, past ANGLE's too).
fn tables() -> Vec<Frames> {
    let mut out: Vec<Frames> = probe_tables().into_iter().map(Frames::from).collect();
    out.extend(sequences());
    out.push(spectral(16, 86));
    out.push(spectral(16, 128));
    out
}

fn buffer_code(frames: &Frames, format: Format, snippet: bool) -> String {
    let mut out = Vec::new();
    let options = EmitOptions {
        snippet,
        ..EmitOptions::default()
    };
    buffer::write_buffer_frames(frames, format, options, &mut out).unwrap();
    String::from_utf8(out).unwrap()
}

/// The frame argument of the helpers, or nothing with one frame.
fn frame_argument(frames: &Frames, suffix: &str) -> String {
    if frames.len() > 1 {
        format!("{}{suffix}, ", counter(frames.len() - 1, frames.len()))
    } else {
        String::new()
    }
}

fn wgsl_shader(frames: &Frames, snippet: bool) -> String {
    let n = frames.samples_per_frame();
    let frame = frame_argument(frames, "u");
    let body = if snippet {
        format!(
            "    let s = {};\n    \
             return vec4<f32>(specgen_combine({frame}s), specgen_ior(1.5, 40.0, {frame}1u) \
             + specgen_ior_gltf(1.6, 0.5, {frame}{}u));\n",
            crate::wgsl::inputs(n),
            n - 1
        )
    } else {
        "    return vec4<f32>(specgen_k(SPECGEN_ENTRIES - 1u) * vec3<f32>(0.5), specgen_offset(0u));\n"
            .to_string()
    };
    format!(
        "{}@fragment\nfn fs_main() -> @location(0) vec4<f32> {{\n{body}}}\n",
        buffer_code(frames, Format::Wgsl, snippet)
    )
}

#[test]
fn wgsl_validates_with_naga() {
    for frames in tables() {
        for snippet in [false, true] {
            let source = wgsl_shader(&frames, snippet);
            let module = parse_wgsl(&source);
            validate(&module, &format!("WGSL, {}:\n{source}", describe(&frames)));
            assert!(
                !module
                    .constants
                    .iter()
                    .any(|(_, c)| c.name.as_deref() == Some("K")),
                "the buffer form holds no constant K"
            );
        }
    }
}

/// The GLSL buffer form inside a fragment shader after `version`.
fn glsl_shader(frames: &Frames, version: &str) -> String {
    let n = frames.samples_per_frame();
    let frame = frame_argument(frames, "");
    let out = if version.contains("es") {
        "out vec4 o;"
    } else {
        "layout(location = 0) out vec4 o;"
    };
    format!(
        "{version}\nprecision highp float;\nprecision highp int;\n{}{out}\nvoid main() {{\n    \
         vec3 s[{n}] = vec3[{n}]({});\n    \
         o = vec4(specgenCombine({frame}s), specgenIor(1.5, 40.0, {frame}1) \
         + specgenIorGltf(1.6, 0.5, {frame}{}));\n}}\n",
        buffer_code(frames, Format::Glsl, true),
        vec3_list(&probe_inputs(n), "vec3", ""),
        n - 1
    )
}

#[test]
fn glsl_compiles_for_webgl2_and_vulkan() {
    // (naga's GLSL front end does not take the precision of a sampler.)
    if !require_glslang() {
        return;
    }
    for (i, frames) in tables().into_iter().enumerate() {
        // GLSL ES 3.00, as WebGL2 compiles it (no SPIR-V).
        let path = crate::tools::scratch(&format!("buffer-es-{i}.frag"));
        std::fs::write(&path, glsl_shader(&frames, "#version 300 es")).unwrap();
        crate::tools::run(
            std::process::Command::new("glslangValidator")
                .args(["-S", "frag"])
                .arg(&path),
            &format!("glslangValidator (ES 3.00), {}", describe(&frames)),
        );
        // Vulkan: the texture takes a binding.
        glslang(
            &glsl_shader(&frames, "#version 450"),
            &format!("buffer-vk-{i}.frag"),
            &[],
        );
    }
}

#[test]
fn hlsl_compiles_with_glslang() {
    if !require_glslang() {
        return;
    }
    for (i, frames) in tables().into_iter().enumerate() {
        let n = frames.samples_per_frame();
        let frame = frame_argument(&frames, "");
        let source = format!(
            "{}float4 main() : SV_Target0\n{{\n    \
             float3 s[{n}] = {{ {} }};\n    \
             return float4(specgenCombine({frame}s), specgenIor(1.5, 40.0, {frame}1) \
             + specgenIorGltf(1.6, 0.5, {frame}{}));\n}}\n",
            buffer_code(&frames, Format::Hlsl, true),
            vec3_list(&probe_inputs(n), "float3", ""),
            n - 1
        );
        glslang(&source, &format!("buffer-{i}.hlsl"), &["-D", "-e", "main"]);
    }
}

#[test]
fn formats_without_a_buffer_form_are_refused_before_writing() {
    let frames = spectral(4, 2);
    for format in [
        Format::Text,
        Format::Json,
        Format::Cpp,
        Format::Rust,
        Format::Msl,
    ] {
        let mut out = Vec::new();
        let e = buffer::write_buffer_frames(&frames, format, EmitOptions::default(), &mut out)
            .unwrap_err();
        assert_eq!(
            e.kind(),
            std::io::ErrorKind::InvalidInput,
            "{}",
            format.name()
        );
        assert!(out.is_empty());
    }
}

/// The data as little-endian f32.
fn floats(bytes: &[u8]) -> Vec<f32> {
    bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

#[test]
fn the_data_holds_every_number_as_f32_and_zeros_elsewhere() {
    for frames in tables() {
        let bytes = buffer::data(&frames);
        let entries = frames.len() * frames.samples_per_frame();
        assert_eq!(bytes.len() % (16 * TEXELS_PER_ROW), 0, "whole texture rows");
        assert!(bytes.len() >= 52 * entries);
        let f = floats(&bytes);
        let mut expected = vec![0.0f32; f.len()];
        for (i, s) in frames.iter().flat_map(|t| &t.samples).enumerate() {
            for r in 0..3 {
                for c in 0..3 {
                    // Column c of K_i is texel 3i + c, row r its component r.
                    expected[4 * (3 * i + c) + r] = s.matrix.0[r][c] as f32;
                }
            }
            expected[12 * entries + i] = s.offset as f32;
        }
        // Bit for bit, so a -0.0 or a NaN could not pass for another number.
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&f), bits(&expected), "{}", describe(&frames));
    }
}

/// K and the offsets as each reader of the documented layout finds them:
/// matrices by columns, entry after entry, then the offsets.
fn read(bytes: &[u8], entries: usize, reader: Reader) -> Vec<f64> {
    let f = floats(bytes);
    let float_at = |byte: usize| f64::from(f[byte / 4]);
    // A texture TEXELS_PER_ROW wide: texel t at (t % W, t / W), rows one
    // after the other in the file.
    let texel = |t: usize| {
        let (x, y) = (t % TEXELS_PER_ROW, t / TEXELS_PER_ROW);
        let at = 16 * (y * TEXELS_PER_ROW + x);
        [0, 1, 2, 3].map(|k| float_at(at + 4 * k))
    };
    let mut out = Vec::new();
    for i in 0..entries {
        for c in 0..3 {
            match reader {
                // WGSL's storage struct, std430, HLSL's Load3(48 i + 16 c).
                Reader::Buffer => out.extend((0..3).map(|r| float_at(48 * i + 16 * c + 4 * r))),
                Reader::Texture => out.extend(&texel(3 * i + c)[..3]),
            }
        }
    }
    for i in 0..entries {
        out.push(match reader {
            Reader::Buffer => float_at(48 * entries + 4 * i),
            Reader::Texture => texel(3 * entries + i / 4)[i % 4],
        });
    }
    out
}

#[derive(Clone, Copy, Debug)]
enum Reader {
    Buffer,
    Texture,
}

#[test]
fn reading_the_data_as_documented_gives_the_constants_of_the_constant_form() {
    for frames in tables() {
        let entries = frames.len() * frames.samples_per_frame();
        // What naga evaluates the constant form's K and offsets to; past the
        // 2047 elements naga takes in one array constructor, the JSON's
        // numbers rounded to f32, as the constant form's literals are.
        let constants = if entries <= 2047 {
            let module = parse_wgsl(&frames_code(&frames, Format::Wgsl, false));
            let mut constants = constant_values(&module, "K");
            constants.extend(constant_values(&module, "offsets"));
            constants
        } else {
            expected_frame_numbers(&frames, true)
                .iter()
                .map(|&v| f64::from(v as f32))
                .collect()
        };
        let bytes = buffer::data(&frames);
        for reader in [Reader::Buffer, Reader::Texture] {
            let got = read(&bytes, entries, reader);
            assert_eq!(got.len(), constants.len());
            for (i, (g, w)) in got.iter().zip(&constants).enumerate() {
                assert_eq!(
                    g.to_bits(),
                    w.to_bits(),
                    "{reader:?}, {}: value {i}",
                    describe(&frames)
                );
            }
        }
    }
}

#[test]
fn the_combination_over_the_data_is_the_librarys() {
    // The helpers' arithmetic on the CPU, on what a shader reads: per frame,
    // Σ K_n s_n clamped at 0, and the two IORs of the probe.
    for frames in tables() {
        let (m, n) = (frames.len(), frames.samples_per_frame());
        let values = read(&buffer::data(&frames), m * n, Reader::Texture);
        let (k, offsets) = values.split_at(9 * m * n);
        let s = probe_inputs(n);
        for (f, table) in frames.iter().enumerate() {
            let mut c = [0.0f64; 3];
            for j in 0..n {
                let at = 9 * (f * n + j);
                for r in 0..3 {
                    c[r] += (0..3)
                        .map(|col| k[at + 3 * col + r] * s[j][col])
                        .sum::<f64>();
                }
            }
            let o = |j: usize| offsets[f * n + j];
            let ior = 1.5 + (0.5 / 40.0) * o(1) + 1.6 + 0.6 * (0.5 / 20.0) * o(n - 1);
            let got = [c[0].max(0.0), c[1].max(0.0), c[2].max(0.0), ior];
            assert_probe(&format!("data, frame {f}"), table, &got);
        }
    }
}

#[test]
fn the_code_names_the_counts_the_data_is_laid_out_for() {
    let frames = spectral(16, 128);
    let wgsl = buffer_code(&frames, Format::Wgsl, false);
    assert!(
        wgsl.contains("const SPECGEN_ENTRIES: u32 = 2048;"),
        "{wgsl}"
    );
    assert!(wgsl.contains("K: array<mat3x3<f32>, 2048>,"), "{wgsl}");
    let glsl = buffer_code(&frames, Format::Glsl, false);
    assert!(glsl.contains(&format!(
        "const int SPECGEN_TEXELS_PER_ROW = {TEXELS_PER_ROW};"
    )));
    assert!(glsl.contains("const int SPECGEN_FRAMES = 128;"), "{glsl}");
    // The code is small: the numbers are in the data.
    assert!(wgsl.len() < 40_000, "{} bytes", wgsl.len());
}

#[test]
fn naga_takes_at_most_2047_entries_in_one_array_constructor() {
    // The limit docs/shaders.md gives for naga: 16 × 127 = 2032 parse as
    // constants, 16 × 128 = 2048 do not, whatever the layout's automatic choice.
    let parse = |frames: &Frames| {
        naga::front::wgsl::parse_str(&frames_code(frames, Format::Wgsl, false))
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    assert_eq!(parse(&spectral(16, 127)), Ok(()));
    let refused = parse(&spectral(16, 128)).unwrap_err();
    assert!(refused.contains("maximum of 2047 elements"), "{refused}");
}

/// With several frames the buffer form's snippet ends with the same per-pixel
/// set tile and helper as the constant form, in every language that has both.
#[test]
fn the_set_helper_is_the_constant_forms() {
    let frames = spectral(4, 16);
    let options = EmitOptions {
        snippet: true,
        ..EmitOptions::default()
    };
    for format in [Format::Wgsl, Format::Glsl, Format::Hlsl] {
        let constants = specgen::emit::emit_frames(&frames, format, options);
        let buffer = buffer_code(&frames, format, true);
        let start = constants
            .find("SPECGEN_TILE_WIDTH")
            .and_then(|i| constants[..i].rfind('\n'))
            .unwrap_or_else(|| panic!("{format:?}: no tile in the constant form"));
        let helper = &constants[start..];
        assert!(
            helper.contains("SPECGEN_TILE[") || helper.contains("SPECGEN_TILE ["),
            "{format:?}: {helper}"
        );
        assert!(buffer.ends_with(helper), "{format:?}:\n{buffer}");
    }
    // One frame: no tile.
    let single = spectral(4, 1);
    assert!(!buffer_code(&single, Format::Wgsl, true).contains("SPECGEN_TILE"));
}
