//! Metal Shading Language: program-scope `constant` arrays. `metal::float3x3`
//! is built from three column vectors, as GLSL's `mat3` is, and `K[n] * s` is
//! the row-major product. Names are spelled with `metal::` so the block does
//! not depend on `using namespace metal;`; literals carry `f` because Metal has
//! no `double`. Several frames make both arrays M·N long.

use super::options::EmitOptions;
use super::writer::{
    COMBINE_COMMENT, FRAMES, Opening, SAMPLES, SET_COMMENT, Writer, columns, entry_count,
    f32_literal, f32_padded, frame_parameter, framed, ior_entry, set_tile, tile_rows,
    unrolled_entry, write_c_ior, write_matrices, write_offsets, write_preamble, write_unrolled,
};
use crate::table::Table;
use std::fmt::{self, Write};

/// The Metal writer.
pub(super) struct Msl;

fn literal(value: f64) -> String {
    format!("{}f", f32_literal(value))
}

fn padded(value: f64) -> String {
    format!("{}f", f32_padded(value))
}

impl Writer for Msl {
    fn write_constants(
        &self,
        out: &mut dyn Write,
        frames: &[Table],
        options: EmitOptions,
    ) -> fmt::Result {
        let opening = Opening::new(
            "K[n] is metal::float3x3, built from its columns; K[n] * s is the row-major product. Needs <metal_stdlib>.",
        );
        write_preamble(out, frames, options, &opening, |k, n| {
            format!("K[{k}] * s[{n}]")
        })?;
        let (m, n, len) = (frames.len(), frames[0].samples.len(), entry_count(frames));
        if framed(frames) {
            writeln!(
                out,
                "constant int {FRAMES} = {m};\nconstant int {SAMPLES} = {n};"
            )?;
        }
        writeln!(out, "constant metal::float3x3 K[{len}] = {{")?;
        write_matrices(out, frames, false, |k| {
            let [c0, c1, c2] = columns(k, padded);
            format!(
                "metal::float3x3(\n        metal::float3({c0}),\n        metal::float3({c1}),\n        metal::float3({c2})\n    )"
            )
        })?;
        writeln!(out, "}};")?;
        write!(out, "constant float offsets[{len}] = ")?;
        write_offsets(out, frames, literal, "{", "}", " ")?;
        writeln!(out, ";")?;
        if options.snippet {
            write_helpers(out, frames)?;
        }
        Ok(())
    }
}

/// The helpers: GLSL's, with Metal's vector type, `f` literals and the
/// colours passed by reference.
fn write_helpers(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    let framed = framed(frames);
    let read = format!("offsets[{}]", ior_entry(framed, FRAMES, SAMPLES));
    write_c_ior(out, framed, ["", "float", "int", "f"], &read)?;
    let frame = frame_parameter(framed, "int frame");
    let n = frames[0].samples.len();
    writeln!(
        out,
        "{COMBINE_COMMENT}metal::float3 specgenCombine({frame}thread const metal::float3 (&s)[{n}]) {{"
    )?;
    write_unrolled(
        out,
        frames,
        [
            "int k = ",
            "metal::float3 c = ",
            "metal::max(c, metal::float3(0.0f))",
        ],
        |i| format!("K[{}] * s[{i}]", unrolled_entry(framed, i, "")),
    )?;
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
constant int SPECGEN_TILE_WIDTH = {w};
constant int SPECGEN_TILE_HEIGHT = {h};
constant int SPECGEN_TILE[{len}] = {{
{rows}
}};
int specgenSet(int frame, int x, int y) {{
    int t = SPECGEN_TILE[(y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + x % SPECGEN_TILE_WIDTH];
    return (frame % {FRAMES} + t) % {FRAMES};
}}
",
        rows = tile_rows(&tile, "", ""),
    )
}
