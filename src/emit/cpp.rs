//! C++: for one frame, the reference tool's layout, a `const std::array<double,
//! 9>` per sample (column by column, as GLSL's `mat3` constructor takes them)
//! and a `std::array` of offsets. Several frames need arrays indexed at run
//! time, so they are written as `K`, an array of M·N such matrices, and an
//! M·N-entry `offsets`, each double with the fewest digits that read back
//! exactly.

use super::options::EmitOptions;
use super::reference::{self, Spelling};
use super::shader::{
    Arrays, COMBINE_COMMENT, Dialect, IOR_COMMENT, IOR_GLTF_COMMENT, MatrixSpelling, SetSpelling,
    set_helper, write_arrays, write_frame_distances,
};
use crate::table::Table;
use std::io::{self, Write};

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

pub(super) fn write(out: &mut dyn Write, frames: &[Table], options: EmitOptions) -> io::Result<()> {
    let framed = frames.len() > 1;
    if let [table] = frames {
        reference::write(out, table, options, &REFERENCE)?;
    } else {
        write_arrays(out, frames, options, &ARRAYS)?;
        write_frame_distances(out, frames)?;
    }
    if options.snippet {
        out.write_all(snippet(frames[0].samples.len(), framed).as_bytes())?;
        out.write_all(set_helper(frames.len(), &SET).as_bytes())?;
    }
    Ok(())
}

/// The `--snippet` helpers, after the constants so that the reference layout
/// stays intact. `static` because the constants above have internal linkage:
/// an `inline` function using them, in a header included by two translation
/// units, would break the one definition rule. With several frames the helpers
/// take the frame counter first and read frame `frame % M`'s entries.
fn snippet(n: usize, framed: bool) -> String {
    let (frame, index) = if framed {
        (
            "std::size_t frame, ",
            "(frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES + n",
        )
    } else {
        ("", "n")
    };
    let (matrices, matrix) = if framed {
        (
            "    const std::size_t k = (frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES;\n".to_string(),
            "K[k + n]",
        )
    } else {
        let names: Vec<String> = (0..n).map(|i| format!("&K{i}")).collect();
        (
            format!(
                "    const std::array<const std::array<double, 9>*, {n}> k = {{{}}};\n",
                names.join(", ")
            ),
            "(*k[n])",
        )
    };
    format!(
        "// Needs <algorithm>, <array> and <cstddef>.\n\
         {IOR_COMMENT}\
         static inline double specgenIor(double baseIor, double abbe, {frame}std::size_t n) {{\n    \
             return baseIor + (baseIor - 1.0) / abbe * offsets[{index}];\n}}\n\
         {IOR_GLTF_COMMENT}\
         static inline double specgenIorGltf(double baseIor, double dispersion, {frame}std::size_t n) {{\n    \
             return baseIor + (baseIor - 1.0) * (dispersion / 20.0) * offsets[{index}];\n}}\n\
         {COMBINE_COMMENT}\
         // s[n][c] is channel c of sample n; each K_n above is stored by columns.\n\
         static inline std::array<double, 3> specgenCombine({frame}const std::array<std::array<double, 3>, {n}>& s) {{\n\
         {matrices}    \
             std::array<double, 3> colour{{}};\n    \
             for (std::size_t n = 0; n < {bound}; ++n)\n        \
                 for (std::size_t c = 0; c < 3; ++c)\n            \
                     for (std::size_t r = 0; r < 3; ++r)\n                \
                         colour[r] += {matrix}[3 * c + r] * s[n][c];\n    \
             for (double& v : colour)\n        \
                 v = std::max(v, 0.0);\n    \
             return colour;\n}}\n",
        bound = if framed { "s.size()" } else { "k.size()" },
    )
}
