//! HLSL (Unity, Unreal, Direct3D): `static const` arrays. HLSL's `float3x3`
//! constructor takes its arguments row by row (GLSL's `mat3` takes columns), so
//! each K_n is listed by rows and applied as `mul(K[n], s)`. Several frames make
//! both arrays M·N long.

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
    let mut out = c_like_ior_helpers(framed, "");
    out.push_str(&format!("float3 specgenCombine({frame}float3 s[{n}]) {{\n"));
    let entry = |i| combine_entry(framed, i, "");
    if framed {
        out.push_str("    int k = (frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES;\n");
    }
    out.push_str(&format!("    float3 c = mul(K[{}], s[0]);\n", entry(0)));
    for i in 1..n {
        out.push_str(&format!("    c += mul(K[{}], s[{i}]);\n", entry(i)));
    }
    out.push_str("    return max(c, 0.0);\n}\n");
    out
}
