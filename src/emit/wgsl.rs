//! WGSL (wgpu, Bevy, WebGPU): module-scope `const` declarations, the matrices
//! as `array<mat3x3<f32>, N>` built from column vectors, the offsets as
//! `array<f32, N>`, and with `--snippet` the helper functions. Several frames
//! make both arrays M·N long.

use super::options::EmitOptions;
use super::shader::{
    Arrays, COMBINE_COMMENT, Dialect, IOR_COMMENT, IOR_GLTF_COMMENT, MatrixSpelling, SetSpelling,
    combine_entry, f32_literal, f32_padded, set_helper, write_arrays,
};
use crate::table::Table;
use std::io::{self, Write};

const ARRAYS: Arrays = Arrays {
    dialect: DIALECT,
    matrix: MATRIX,
    k_open: |len| format!("const K: array<mat3x3<f32>, {len}> = array<mat3x3<f32>, {len}>("),
    k_close: ");",
    offsets_decl: |len| format!("const offsets: array<f32, {len}> = "),
    offsets_brackets: (|len| format!("array<f32, {len}>("), ")", ""),
    literal: f32_literal,
};

const DIALECT: Dialect = Dialect {
    offsets: "offsets",
    term: |k, n| format!("K[{k}] * s[{n}]"),
    orientation: "K[n] is mat3x3<f32>, listed by columns (WGSL's constructor order); K[n] * s is the row-major product.",
    frames: "SPECGEN_FRAMES",
    samples: "SPECGEN_SAMPLES",
    count: |name, value| format!("const {name}: u32 = {value};"),
};

const MATRIX: MatrixSpelling = MatrixSpelling {
    open: "mat3x3<f32>(",
    close: ")",
    vector: ("vec3<f32>(", ")"),
    by_rows: false,
    trailing_commas: false,
    number: f32_padded,
};

pub(super) const SET: SetSpelling = SetSpelling {
    count: DIALECT.count,
    // naga takes at most 2047 elements in one constructor: a row at a time.
    open: |_, w, h| {
        format!("const SPECGEN_TILE: array<array<u32, {w}>, {h}> = array<array<u32, {w}>, {h}>(")
    },
    row: (|w| format!("array<u32, {w}>("), ")"),
    close: ");",
    function: "fn specgen_set(frame: u32, pixel: vec2<u32>) -> u32 {\n    let t = SPECGEN_TILE[pixel.y % SPECGEN_TILE_HEIGHT][pixel.x % SPECGEN_TILE_WIDTH];\n    return (frame % SPECGEN_FRAMES + t) % SPECGEN_FRAMES;\n}\n",
};

pub(super) fn write(out: &mut dyn Write, frames: &[Table], options: EmitOptions) -> io::Result<()> {
    write_arrays(out, frames, options, &ARRAYS)?;
    if options.snippet {
        out.write_all(snippet(frames[0].samples.len(), frames.len() > 1).as_bytes())?;
        out.write_all(set_helper(frames.len(), &SET).as_bytes())?;
    }
    Ok(())
}

/// The helpers; with several frames they take the frame counter first and
/// read frame `frame % M`'s entries.
fn snippet(n: usize, framed: bool) -> String {
    let (frame, index) = if framed {
        (
            "frame: u32, ",
            "(frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES + n",
        )
    } else {
        ("", "n")
    };
    let mut out = format!(
        "{IOR_COMMENT}\
         fn specgen_ior(base_ior: f32, abbe: f32, {frame}n: u32) -> f32 {{\n    \
             return base_ior + (base_ior - 1.0) / abbe * offsets[{index}];\n}}\n\
         {IOR_GLTF_COMMENT}\
         fn specgen_ior_gltf(base_ior: f32, dispersion: f32, {frame}n: u32) -> f32 {{\n    \
             return base_ior + (base_ior - 1.0) * (dispersion / 20.0) * offsets[{index}];\n}}\n\
         {COMBINE_COMMENT}\
         fn specgen_combine({frame}s: array<vec3<f32>, {n}>) -> vec3<f32> {{\n"
    );
    let entry = |i| combine_entry(framed, i, "u");
    if framed {
        out.push_str("    let k = (frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES;\n");
    }
    out.push_str(&format!("    var c = K[{}] * s[0];\n", entry(0)));
    for i in 1..n {
        out.push_str(&format!("    c += K[{}] * s[{i}];\n", entry(i)));
    }
    out.push_str("    return max(c, vec3<f32>(0.0));\n}\n");
    out
}
