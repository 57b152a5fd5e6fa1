//! Rust, for build-time generation (`include!` the file or paste it): `pub const`
//! arrays of f32, each K_n row-major as `K[n][row][column]`, the orientation of
//! the JSON `matrix`. Several frames make both arrays M·N long.

use super::options::EmitOptions;
use super::shader::{
    Arrays, COMBINE_COMMENT, Dialect, IOR_COMMENT, IOR_GLTF_COMMENT, MatrixSpelling, SetSpelling,
    f32_literal, f32_padded, set_helper, write_arrays,
};
use crate::table::Table;
use std::io::{self, Write};

const ARRAYS: Arrays = Arrays {
    dialect: DIALECT,
    matrix: MatrixSpelling {
        open: "[",
        close: "]",
        vector: ("[", "]"),
        by_rows: true,
        trailing_commas: true,
        number: f32_padded,
    },
    k_open: |len| format!("pub const K: [[[f32; 3]; 3]; {len}] = ["),
    k_close: "];",
    offsets_decl: |len| format!("pub const OFFSETS: [f32; {len}] = "),
    offsets_brackets: (|_| "[".to_string(), "]", ""),
    literal: f32_literal,
};

const DIALECT: Dialect = Dialect {
    offsets: "OFFSETS",
    term: |k, n| format!("K[{k}] * s[{n}]"),
    orientation: "K[n][r][c] (row r, column c) is how much input channel c adds to output channel r, as in the JSON matrix.",
    frames: "FRAMES",
    samples: "SAMPLES",
    count: |name, value| format!("pub const {name}: usize = {value};"),
};

const SET: SetSpelling = SetSpelling {
    count: DIALECT.count,
    open: |len, _, _| format!("pub const SPECGEN_TILE: [usize; {len}] = ["),
    row: (|_| "".to_string(), ""),
    close: "];",
    function: "pub fn specgen_set(frame: usize, x: usize, y: usize) -> usize {\n    let t = SPECGEN_TILE[(y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + x % SPECGEN_TILE_WIDTH];\n    (frame % FRAMES + t) % FRAMES\n}\n",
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
/// read frame `frame % FRAMES`'s entries.
fn snippet(n: usize, framed: bool) -> String {
    let (frame, index, matrices) = if framed {
        (
            "frame: usize, ",
            "(frame % FRAMES) * SAMPLES + n",
            "K[(frame % FRAMES) * SAMPLES..]",
        )
    } else {
        ("", "n", "K")
    };
    format!(
        "{IOR_COMMENT}\
         pub fn specgen_ior(base_ior: f32, abbe: f32, {frame}n: usize) -> f32 {{\n    \
             base_ior + (base_ior - 1.0) / abbe * OFFSETS[{index}]\n}}\n\
         {IOR_GLTF_COMMENT}\
         pub fn specgen_ior_gltf(base_ior: f32, dispersion: f32, {frame}n: usize) -> f32 {{\n    \
             base_ior + (base_ior - 1.0) * (dispersion / 20.0) * OFFSETS[{index}]\n}}\n\
         {COMBINE_COMMENT}\
         pub fn specgen_combine({frame}s: &[[f32; 3]; {n}]) -> [f32; 3] {{\n    \
             let mut colour = [0.0f32; 3];\n    \
             for (k, seen) in {matrices}.iter().zip(s) {{\n        \
                 for (out, row) in colour.iter_mut().zip(k) {{\n            \
                     *out += row[0] * seen[0] + row[1] * seen[1] + row[2] * seen[2];\n        \
                 }}\n    \
             }}\n    \
             colour.map(|v| v.max(0.0))\n}}\n"
    )
}
