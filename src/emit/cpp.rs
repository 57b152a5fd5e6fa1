//! C++: for one frame, the reference tool's layout, a `const std::array<double,
//! 9>` per sample (column by column, as GLSL's `mat3` constructor takes them)
//! and a `std::array` of offsets. Several frames need arrays indexed at run
//! time, so they are written as `K`, an array of M·N such matrices, and an
//! M·N-entry `offsets`, each double with the fewest digits that read back
//! exactly.

use super::helpers::{Combine, Helpers, SetSpelling};
use super::reference::Spelling;
use super::shader::{Arrays, Code, Dialect, MatrixSpelling};

const REFERENCE: Spelling = Spelling {
    matrix_open: |i| format!("const std::array<double, 9> K{i} = {{"),
    matrix_close: "}",
    offsets_open: |n| format!("const std::array<double, {n}> offsets = {{"),
    offsets_close: "}",
};

const ARRAYS: Arrays = Arrays {
    dialect: DIALECT,
    matrix: MATRIX,
    k_open: |len| format!("const std::array<std::array<double, 9>, {len}> K = {{{{"),
    k_close: "}};",
    offsets_decl: |len| format!("const std::array<double, {len}> offsets = "),
    offsets_brackets: (|_| "{".to_string(), "}", ""),
    literal,
};

const DIALECT: Dialect = Dialect {
    offsets: "offsets",
    term: |k, n| format!("K[{k}] * s[{n}]"),
    orientation: "K[n] is a 3x3 matrix stored by columns: K[n][3 * c + r] is row r, column c.",
    frames: "SPECGEN_FRAMES",
    samples: "SPECGEN_SAMPLES",
    count: |name, value| format!("const std::size_t {name} = {value};"),
};

use super::number::f64_literal as literal;

fn padded(value: f64) -> String {
    let text = literal(value);
    if text.starts_with('-') {
        text
    } else {
        format!(" {text}")
    }
}

const MATRIX: MatrixSpelling = MatrixSpelling {
    open: "{",
    close: "}",
    vector: ("", ""),
    by_rows: false,
    trailing_commas: false,
    number: padded,
};

const SET: SetSpelling = SetSpelling {
    count: DIALECT.count,
    open: |len, _, _| format!("const std::array<std::size_t, {len}> SPECGEN_TILE = {{"),
    row: (|_| "".to_string(), ""),
    close: "};",
    function: "static inline std::size_t specgenSet(std::size_t frame, std::size_t x, std::size_t y) {\n    const std::size_t t = SPECGEN_TILE[(y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + x % SPECGEN_TILE_WIDTH];\n    return (frame % SPECGEN_FRAMES + t) % SPECGEN_FRAMES;\n}\n",
};

/// The helpers in C++, `static` because the constants above have internal
/// linkage: an `inline` function using them, in a header included by two
/// translation units, would break the one definition rule. One frame's
/// matrices are separate constants, which the combination reaches through an
/// array of pointers.
const HELPERS: Helpers = Helpers {
    preface: "// Needs <algorithm>, <array> and <cstddef>.\n",
    function: |ret, name, params| format!("static inline {ret} {name}({params}) {{"),
    parameter: |ty, name| format!("{ty} {name}"),
    names: ["specgenIor", "specgenIorGltf", "specgenCombine"],
    ior_parameters: ["baseIor", "abbe", "dispersion"],
    scalar: "double",
    index: "std::size_t",
    float_suffix: "",
    result: |e| format!("return {e};"),
    offset: |i| format!("offsets[{i}]"),
    counts: ("SPECGEN_FRAMES", "SPECGEN_SAMPLES"),
    colour: "std::array<double, 3>",
    seen: |n| format!("const std::array<std::array<double, 3>, {n}>& s"),
    combine_note: "// s[n][c] is channel c of sample n; each K_n above is stored by columns.\n",
    combine: Combine::Loop(|n, framed| {
        let (matrices, matrix, bound) = if framed {
            (
                "    const std::size_t k = (frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES;\n"
                    .to_string(),
                "K[k + n]",
                "s.size()",
            )
        } else {
            let names: Vec<String> = (0..n).map(|i| format!("&K{i}")).collect();
            (
                format!(
                    "    const std::array<const std::array<double, 9>*, {n}> k = {{{}}};\n",
                    names.join(", ")
                ),
                "(*k[n])",
                "k.size()",
            )
        };
        format!(
            "{matrices}    \
             std::array<double, 3> colour{{}};\n    \
             for (std::size_t n = 0; n < {bound}; ++n)\n        \
                 for (std::size_t c = 0; c < 3; ++c)\n            \
                     for (std::size_t r = 0; r < 3; ++r)\n                \
                         colour[r] += {matrix}[3 * c + r] * s[n][c];\n    \
             for (double& v : colour)\n        \
                 v = std::max(v, 0.0);\n    \
             return colour;\n}}\n"
        )
    }),
    set: &SET,
};

pub(super) const CODE: Code = Code {
    reference: Some(REFERENCE),
    arrays: ARRAYS,
    helpers: HELPERS,
};
