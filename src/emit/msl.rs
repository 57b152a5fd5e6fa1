//! Metal Shading Language: program-scope `constant` arrays. `metal::float3x3`
//! is built from three column vectors, as GLSL's `mat3` is, and `K[n] * s` is
//! the row-major product. Names are spelled with `metal::` so the block does
//! not depend on `using namespace metal;`; literals carry `f` because Metal has
//! no `double`. Several frames make both arrays M·N long.

use super::helpers::{Combine, Helpers, SetSpelling, combine_entry};
use super::shader::{Arrays, Code, Dialect, MatrixSpelling, f32_literal, f32_padded};

const ARRAYS: Arrays = Arrays {
    dialect: DIALECT,
    matrix: MATRIX,
    k_open: |len| format!("constant metal::float3x3 K[{len}] = {{"),
    k_close: "};",
    offsets_decl: |len| format!("constant float offsets[{len}] = "),
    offsets_brackets: (|_| "{".to_string(), "}", " "),
    literal,
};

const DIALECT: Dialect = Dialect {
    offsets: "offsets",
    term: |k, n| format!("K[{k}] * s[{n}]"),
    orientation: "K[n] is metal::float3x3, built from its columns; K[n] * s is the row-major product. Needs <metal_stdlib>.",
    frames: "SPECGEN_FRAMES",
    samples: "SPECGEN_SAMPLES",
    count: |name, value| format!("constant int {name} = {value};"),
};

fn literal(value: f64) -> String {
    format!("{}f", f32_literal(value))
}

fn padded(value: f64) -> String {
    format!("{}f", f32_padded(value))
}

const MATRIX: MatrixSpelling = MatrixSpelling {
    open: "metal::float3x3(",
    close: ")",
    vector: ("metal::float3(", ")"),
    by_rows: false,
    trailing_commas: false,
    number: padded,
};

const SET: SetSpelling = SetSpelling {
    count: DIALECT.count,
    open: |len, _, _| format!("constant int SPECGEN_TILE[{len}] = {{"),
    row: (|_| "".to_string(), ""),
    close: "};",
    function: "int specgenSet(int frame, int x, int y) {\n    int t = SPECGEN_TILE[(y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + x % SPECGEN_TILE_WIDTH];\n    return (frame % SPECGEN_FRAMES + t) % SPECGEN_FRAMES;\n}\n",
};

/// The helpers: GLSL's, with Metal's vector type, `f` literals and the
/// colours passed by reference.
const HELPERS: Helpers = Helpers {
    float_suffix: "f",
    colour: "metal::float3",
    seen: |n| format!("thread const metal::float3 (&s)[{n}]"),
    combine: Combine::Unrolled {
        first: "int k = ",
        declare: "metal::float3 c = ",
        matrix: |framed, i| format!("K[{}]", combine_entry(framed, i, "")),
        term: |k, i| format!("{k} * s[{i}]"),
        clamp: "metal::max(c, metal::float3(0.0f))",
    },
    set: &SET,
    ..super::glsl::HELPERS
};

pub(super) const CODE: Code = Code {
    reference: None,
    arrays: ARRAYS,
    helpers: HELPERS,
};
