//! Metal Shading Language: program-scope `constant` arrays. `metal::float3x3`
//! is built from three column vectors, as GLSL's `mat3` is, and `K[n] * s` is
//! the row-major product. Names are spelled with `metal::` so the block does
//! not depend on `using namespace metal;`; literals carry `f` because Metal has
//! no `double`. Several frames make both arrays M·N long.

use super::options::EmitOptions;
use super::shader::{
    Arrays, Dialect, MatrixSpelling, SetSpelling, c_like_ior_helpers, combine_entry, f32_literal,
    f32_padded, set_helper, write_arrays,
};
use crate::table::Table;
use std::io::{self, Write};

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
    let frame = if framed { "int frame, " } else { "" };
    let mut out = c_like_ior_helpers(framed, "f");
    out.push_str(&format!(
        "metal::float3 specgenCombine({frame}thread const metal::float3 (&s)[{n}]) {{\n"
    ));
    let entry = |i| combine_entry(framed, i, "");
    if framed {
        out.push_str("    int k = (frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES;\n");
    }
    out.push_str(&format!("    metal::float3 c = K[{}] * s[0];\n", entry(0)));
    for i in 1..n {
        out.push_str(&format!("    c += K[{}] * s[{i}];\n", entry(i)));
    }
    out.push_str("    return metal::max(c, metal::float3(0.0f));\n}\n");
    out
}
