//! HLSL (Unity, Unreal, Direct3D): `static const` arrays. HLSL's `float3x3`
//! constructor takes its arguments row by row (GLSL's `mat3` takes columns), so
//! each K_n is listed by rows and applied as `mul(K[n], s)`. Several frames make
//! both arrays M·N long. The buffer form reads the numbers from a
//! `ByteAddressBuffer` instead.

use super::options::EmitOptions;
use super::writer::{
    COMBINE_COMMENT, FRAMES, Opening, SAMPLES, SET_COMMENT, Writer, entry_count, f32_literal,
    f32_padded, first_entry, frame_parameter, framed, ior_entry, rows, set_tile, tile_rows,
    unrolled_entry, write_buffer_preamble, write_c_ior, write_matrices, write_offsets,
    write_preamble, write_unrolled,
};
use crate::table::Table;
use std::fmt::{self, Write};

/// The HLSL writer.
pub(super) struct Hlsl;

/// Sample n's term of the combination, given its entry of K.
fn term(k: &str, n: usize) -> String {
    format!("mul(K[{k}], s[{n}])")
}

impl Writer for Hlsl {
    fn write_constants(
        &self,
        out: &mut dyn Write,
        frames: &[Table],
        options: EmitOptions,
    ) -> fmt::Result {
        let opening = Opening::new(
            "K[n] is float3x3, listed by rows (HLSL's constructor order); apply it as mul(K[n], s).",
        );
        write_preamble(out, frames, options, &opening, term)?;
        let (m, n, len) = (frames.len(), frames[0].samples.len(), entry_count(frames));
        if framed(frames) {
            writeln!(
                out,
                "static const int {FRAMES} = {m};\nstatic const int {SAMPLES} = {n};"
            )?;
        }
        writeln!(out, "static const float3x3 K[{len}] = {{")?;
        write_matrices(out, frames, false, |k| {
            let [r0, r1, r2] = rows(k, f32_padded);
            format!("float3x3(\n        {r0},\n        {r1},\n        {r2}\n    )")
        })?;
        writeln!(out, "}};")?;
        write!(out, "static const float offsets[{len}] = ")?;
        write_offsets(out, frames, f32_literal, "{", "}", " ")?;
        writeln!(out, ";")?;
        if options.snippet {
            write_helpers(out, frames, false)?;
        }
        Ok(())
    }

    fn write_buffer(
        &self,
        out: &mut dyn Write,
        frames: &[Table],
        options: EmitOptions,
    ) -> fmt::Result {
        let opening = Opening::new(
            "K[n] is float3x3, read from the buffer by specgenK(n); apply it as mul(K[n], s).",
        );
        write_buffer_preamble(out, frames, options, &opening, term)?;
        let (m, n, l) = (frames.len(), frames[0].samples.len(), entry_count(frames));
        write!(
            out,
            "\
static const int {FRAMES} = {m};
static const int {SAMPLES} = {n};
static const int SPECGEN_ENTRIES = {l};
// The table's data (specgen --data FILE) in a raw buffer: K[i]'s columns at byte 48 * i,
// 16 bytes apart, then the offsets from byte 48 * SPECGEN_ENTRIES (docs/shaders.md,
// \"The buffer form\"). Set the register to your root signature.
ByteAddressBuffer specgenTable : register(t0);
// Entry i = f * {SAMPLES} + n of K and of the offsets.
float3x3 specgenK(int i) {{
    uint at = 48u * uint(i);
    // float3x3's constructor takes rows: the columns, transposed.
    return transpose(float3x3(asfloat(specgenTable.Load3(at)),
                              asfloat(specgenTable.Load3(at + 16u)),
                              asfloat(specgenTable.Load3(at + 32u))));
}}
float specgenOffset(int i) {{
    return asfloat(specgenTable.Load(48u * uint(SPECGEN_ENTRIES) + 4u * uint(i)));
}}
"
        )?;
        if options.snippet {
            write_helpers(out, frames, true)?;
        }
        Ok(())
    }
}

/// The helpers: GLSL's, with HLSL's vector type and `mul`; in the buffer form
/// they read through `specgenK` and `specgenOffset`.
fn write_helpers(out: &mut dyn Write, frames: &[Table], buffer: bool) -> fmt::Result {
    let framed = framed(frames);
    let entry = ior_entry(framed, FRAMES, SAMPLES);
    let read = if buffer {
        format!("specgenOffset({entry})")
    } else {
        format!("offsets[{entry}]")
    };
    write_c_ior(out, framed, ["", "float", "int", ""], &read)?;
    let frame = frame_parameter(framed, "int frame");
    let n = frames[0].samples.len();
    writeln!(
        out,
        "{COMBINE_COMMENT}float3 specgenCombine({frame}float3 s[{n}]) {{"
    )?;
    if buffer {
        let first = first_entry(framed, FRAMES, SAMPLES, "0");
        write!(
            out,
            "    int first = {first};
    float3 c = float3(0.0, 0.0, 0.0);
    for (int n = 0; n < {SAMPLES}; ++n) {{
        c += mul(specgenK(first + n), s[n]);
    }}
    return max(c, 0.0);
}}
"
        )?;
    } else {
        write_unrolled(
            out,
            frames,
            ["int k = ", "float3 c = ", "max(c, 0.0)"],
            |i| term(&unrolled_entry(framed, i, ""), i),
        )?;
    }
    write_set(out, frames)
}

/// The per-pixel set helper of a sequence.
fn write_set(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    let Some(tile) = set_tile(frames) else {
        return Ok(());
    };
    let (w, h, len) = (tile.width, tile.height, tile.offsets.len());
    write!(
        out,
        "{SET_COMMENT}\
static const int SPECGEN_TILE_WIDTH = {w};
static const int SPECGEN_TILE_HEIGHT = {h};
static const int SPECGEN_TILE[{len}] = {{
{rows}
}};
int specgenSet(int frame, int2 pixel) {{
    int t = SPECGEN_TILE[(pixel.y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + pixel.x % SPECGEN_TILE_WIDTH];
    return (frame % {FRAMES} + t) % {FRAMES};
}}
",
        rows = tile_rows(&tile, "", ""),
    )
}
