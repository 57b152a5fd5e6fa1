//! HLSL (Unity, Unreal, Direct3D): `static const` arrays. HLSL's `float3x3`
//! constructor takes its arguments row by row (GLSL's `mat3` takes columns), so
//! each K_n is listed by rows and applied as `mul(K[n], s)`. Several frames make
//! both arrays M·N long.

use super::helpers::{Combine, Helpers, SetSpelling, combine_entry};
use super::shader::{Arrays, Code, Dialect, MatrixSpelling, f32_literal, f32_padded};

const ARRAYS: Arrays = Arrays {
    dialect: DIALECT,
    matrix: MATRIX,
    k_open: |len| format!("static const float3x3 K[{len}] = {{"),
    k_close: "};",
    offsets_decl: |len| format!("static const float offsets[{len}] = "),
    offsets_brackets: (|_| "{".to_string(), "}", " "),
    literal: f32_literal,
};

const DIALECT: Dialect = Dialect {
    offsets: "offsets",
    term: |k, n| format!("mul(K[{k}], s[{n}])"),
    orientation: "K[n] is float3x3, listed by rows (HLSL's constructor order); apply it as mul(K[n], s).",
    frames: "SPECGEN_FRAMES",
    samples: "SPECGEN_SAMPLES",
    count: |name, value| format!("static const int {name} = {value};"),
};

const MATRIX: MatrixSpelling = MatrixSpelling {
    open: "float3x3(",
    close: ")",
    vector: ("", ""),
    by_rows: true,
    trailing_commas: false,
    number: f32_padded,
};

pub(super) const SET: SetSpelling = SetSpelling {
    count: DIALECT.count,
    open: |len, _, _| format!("static const int SPECGEN_TILE[{len}] = {{"),
    row: (|_| "".to_string(), ""),
    close: "};",
    function: "int specgenSet(int frame, int2 pixel) {\n    int t = SPECGEN_TILE[(pixel.y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + pixel.x % SPECGEN_TILE_WIDTH];\n    return (frame % SPECGEN_FRAMES + t) % SPECGEN_FRAMES;\n}\n",
};

/// The helpers: GLSL's, with HLSL's vector type and `mul`.
pub(super) const HELPERS: Helpers = Helpers {
    colour: "float3",
    seen: |n| format!("float3 s[{n}]"),
    combine: Combine::Unrolled {
        first: "int k = ",
        declare: "float3 c = ",
        matrix: |framed, i| format!("K[{}]", combine_entry(framed, i, "")),
        term: |k, i| format!("mul({k}, s[{i}])"),
        clamp: "max(c, 0.0)",
    },
    set: &SET,
    ..super::glsl::HELPERS
};

pub(super) const CODE: Code = Code {
    reference: None,
    arrays: ARRAYS,
    helpers: HELPERS,
};
