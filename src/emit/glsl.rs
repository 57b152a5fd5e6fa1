//! GLSL: for one frame, the reference tool's layout, a `const mat3` per sample
//! (constructor arguments column by column) and a `const float offsets[N]`
//! array. Several frames need arrays indexed at run time, so they are written
//! as `const mat3 K[M*N]` and `const float offsets[M*N]` with f32 literals, in
//! the style of the other shader languages.

use super::helpers::{Combine, Helpers, SetSpelling, combine_entry};
use super::reference::Spelling;
use super::shader::{Arrays, Code, Dialect, MatrixSpelling, f32_literal, f32_padded};

const REFERENCE: Spelling = Spelling {
    matrix_open: |i| format!("const mat3 K{i} = mat3("),
    matrix_close: ")",
    offsets_open: |n| format!("const float offsets[{n}] = float[]("),
    offsets_close: ")",
};

const ARRAYS: Arrays = Arrays {
    dialect: DIALECT,
    matrix: MATRIX,
    k_open: |len| format!("const mat3 K[{len}] = mat3[]("),
    k_close: ");",
    offsets_decl: |len| format!("const float offsets[{len}] = "),
    offsets_brackets: (|_| "float[](".to_string(), ")", ""),
    literal: f32_literal,
};

const DIALECT: Dialect = Dialect {
    offsets: "offsets",
    term: |k, n| format!("K[{k}] * s[{n}]"),
    orientation: "K[n] is mat3, listed by columns (GLSL's constructor order); K[n] * s is the row-major product.",
    frames: "SPECGEN_FRAMES",
    samples: "SPECGEN_SAMPLES",
    count: |name, value| format!("const int {name} = {value};"),
};

const MATRIX: MatrixSpelling = MatrixSpelling {
    open: "mat3(",
    close: ")",
    vector: ("", ""),
    by_rows: false,
    trailing_commas: false,
    number: f32_padded,
};

pub(super) const SET: SetSpelling = SetSpelling {
    count: DIALECT.count,
    open: |len, _, _| format!("const int SPECGEN_TILE[{len}] = int[]("),
    row: (|_| "".to_string(), ""),
    close: ");",
    function: "int specgenSet(int frame, ivec2 pixel) {\n    int t = SPECGEN_TILE[(pixel.y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + pixel.x % SPECGEN_TILE_WIDTH];\n    return (frame % SPECGEN_FRAMES + t) % SPECGEN_FRAMES;\n}\n",
};

/// The helpers in GLSL (and, with other types and names, in HLSL and MSL).
/// One frame's matrices are separate constants, so every term is written out.
pub(super) const HELPERS: Helpers = Helpers {
    preface: "",
    function: |ret, name, params| format!("{ret} {name}({params}) {{"),
    parameter: |ty, name| format!("{ty} {name}"),
    names: ["specgenIor", "specgenIorGltf", "specgenCombine"],
    ior_parameters: ["baseIor", "abbe", "dispersion"],
    scalar: "float",
    index: "int",
    float_suffix: "",
    result: |e| format!("return {e};"),
    offset: |i| format!("offsets[{i}]"),
    counts: ("SPECGEN_FRAMES", "SPECGEN_SAMPLES"),
    colour: "vec3",
    seen: |n| format!("vec3 s[{n}]"),
    combine_note: "",
    combine: Combine::Unrolled {
        first: "int k = ",
        declare: "vec3 c = ",
        matrix: |framed, i| {
            if framed {
                format!("K[{}]", combine_entry(true, i, ""))
            } else {
                format!("K{i}")
            }
        },
        term: |k, i| format!("{k} * s[{i}]"),
        clamp: "max(c, vec3(0.0))",
    },
    set: &SET,
};

pub(super) const CODE: Code = Code {
    reference: Some(REFERENCE),
    arrays: ARRAYS,
    helpers: HELPERS,
};
