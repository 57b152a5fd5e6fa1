//! WGSL (wgpu, Bevy, WebGPU): module-scope `const` declarations, the matrices
//! as `array<mat3x3<f32>, N>` built from column vectors, the offsets as
//! `array<f32, N>`, and with `--snippet` the helper functions. Several frames
//! make both arrays M·N long.

use super::helpers::{Combine, Helpers, SetSpelling, combine_entry};
use super::shader::{Arrays, Code, Dialect, MatrixSpelling, f32_literal, f32_padded};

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

/// The helpers in WGSL: unsigned indices, every term written out.
pub(super) const HELPERS: Helpers = Helpers {
    preface: "",
    function: |ret, name, params| format!("fn {name}({params}) -> {ret} {{"),
    parameter: |ty, name| format!("{name}: {ty}"),
    names: ["specgen_ior", "specgen_ior_gltf", "specgen_combine"],
    ior_parameters: ["base_ior", "abbe", "dispersion"],
    scalar: "f32",
    index: "u32",
    float_suffix: "",
    result: |e| format!("return {e};"),
    offset: |i| format!("offsets[{i}]"),
    counts: ("SPECGEN_FRAMES", "SPECGEN_SAMPLES"),
    colour: "vec3<f32>",
    seen: |n| format!("s: array<vec3<f32>, {n}>"),
    combine_note: "",
    combine: Combine::Unrolled {
        first: "let k = ",
        declare: "var c = ",
        matrix: |framed, i| format!("K[{}]", combine_entry(framed, i, "u")),
        term: |k, i| format!("{k} * s[{i}]"),
        clamp: "max(c, vec3<f32>(0.0))",
    },
    set: &SET,
};

pub(super) const CODE: Code = Code {
    reference: None,
    arrays: ARRAYS,
    helpers: HELPERS,
};
