//! Rust, for build-time generation (`include!` the file or paste it): `pub const`
//! arrays of f32, each K_n row-major as `K[n][row][column]`, the orientation of
//! the JSON `matrix`. Several frames make both arrays M·N long.

use super::helpers::{Combine, Helpers, SetSpelling};
use super::shader::{Arrays, Code, Dialect, MatrixSpelling, f32_literal, f32_padded};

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

/// The helpers in Rust: expression bodies, the combination as iterators
/// over the frame's matrices.
const HELPERS: Helpers = Helpers {
    preface: "",
    function: |ret, name, params| format!("pub fn {name}({params}) -> {ret} {{"),
    parameter: |ty, name| format!("{name}: {ty}"),
    names: ["specgen_ior", "specgen_ior_gltf", "specgen_combine"],
    ior_parameters: ["base_ior", "abbe", "dispersion"],
    scalar: "f32",
    index: "usize",
    float_suffix: "",
    result: |e| e.to_string(),
    offset: |i| format!("OFFSETS[{i}]"),
    counts: ("FRAMES", "SAMPLES"),
    colour: "[f32; 3]",
    seen: |n| format!("s: &[[f32; 3]; {n}]"),
    combine_note: "",
    combine: Combine::Loop(|_, framed| {
        let matrices = if framed {
            "K[(frame % FRAMES) * SAMPLES..]"
        } else {
            "K"
        };
        format!(
            "    let mut colour = [0.0f32; 3];\n    \
             for (k, seen) in {matrices}.iter().zip(s) {{\n        \
                 for (out, row) in colour.iter_mut().zip(k) {{\n            \
                     *out += row[0] * seen[0] + row[1] * seen[1] + row[2] * seen[2];\n        \
                 }}\n    \
             }}\n    \
             colour.map(|v| v.max(0.0))\n}}\n"
        )
    }),
    set: &SET,
};

pub(super) const CODE: Code = Code {
    reference: None,
    arrays: ARRAYS,
    helpers: HELPERS,
};
