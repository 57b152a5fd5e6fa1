//! GLSL: for one frame, the reference tool's layout, a `const mat3` per sample
//! (constructor arguments column by column) and a `const float offsets[N]`
//! array. Several frames need arrays indexed at run time, so they are written
//! as `const mat3 K[M*N]` and `const float offsets[M*N]` with f32 literals, in
//! the style of the other shader languages.

use super::options::EmitOptions;
use super::reference::{self, Spelling};
use super::shader::{
    Arrays, Dialect, MatrixSpelling, SetSpelling, c_like_ior_helpers, combine_entry, f32_literal,
    f32_padded, set_helper, write_arrays, write_frame_distances,
};
use crate::table::Table;
use std::io::{self, Write};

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
/// stays intact. Every term of the sum is written out, as the single-frame
/// matrices are separate constants; with several frames the helpers take the
/// frame counter first and read frame `frame % M`'s entries.
fn snippet(n: usize, framed: bool) -> String {
    let frame = if framed { "int frame, " } else { "" };
    let mut out = c_like_ior_helpers(framed, "");
    out.push_str(&format!("vec3 specgenCombine({frame}vec3 s[{n}]) {{\n"));
    let matrix = |i| {
        if framed {
            format!("K[{}]", combine_entry(true, i, ""))
        } else {
            format!("K{i}")
        }
    };
    if framed {
        out.push_str("    int k = (frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES;\n");
    }
    out.push_str(&format!("    vec3 c = {} * s[0];\n", matrix(0)));
    for i in 1..n {
        out.push_str(&format!("    c += {} * s[{i}];\n", matrix(i)));
    }
    out.push_str("    return max(c, vec3(0.0));\n}\n");
    out
}
