//! GLSL: for one frame, the reference tool's layout, a `const mat3` per sample
//! (constructor arguments column by column) and a `const float offsets[N]`
//! array. Several frames need arrays indexed at run time, so they are written
//! as `const mat3 K[M*N]` and `const float offsets[M*N]` with f32 literals, in
//! the style of the other shader languages. The buffer form reads the numbers
//! from an RGBA32F texture instead.

use super::buffer::TEXELS_PER_ROW;
use super::options::EmitOptions;
use super::writer::{
    COMBINE_COMMENT, FRAMES, Opening, SAMPLES, SET_COMMENT, Writer, columns, entry_count,
    f32_literal, f32_padded, first_entry, frame_parameter, framed, ior_entry, set_tile, tile_rows,
    unrolled_entry, write_buffer_preamble, write_c_ior, write_closing_notes, write_frame_distances,
    write_matrices, write_offsets, write_preamble, write_reference, write_unrolled,
};
use crate::table::Table;
use std::fmt::{self, Write};

/// The GLSL writer.
pub(super) struct Glsl;

impl Writer for Glsl {
    fn write_constants(
        &self,
        out: &mut dyn Write,
        frames: &[Table],
        options: EmitOptions,
    ) -> fmt::Result {
        if let [table] = frames {
            write_reference(
                out,
                table,
                options,
                |i, body| format!("const mat3 K{i} = mat3(\n{body}\n)"),
                |n, list| format!("const float offsets[{n}] = float[]({list})"),
            )?;
        } else {
            write_arrays(out, frames, options)?;
            write_frame_distances(out, frames)?;
        }
        if options.snippet {
            write_helpers(out, frames, false)?;
        }
        write_closing_notes(out, frames)
    }

    fn write_buffer(
        &self,
        out: &mut dyn Write,
        frames: &[Table],
        options: EmitOptions,
    ) -> fmt::Result {
        let opening = Opening::new(
            "K[n] is mat3, read from the texture by specgenK(n) (its columns); K[n] * s is the row-major product.",
        );
        write_buffer_preamble(out, frames, options, &opening, |k, n| {
            format!("K[{k}] * s[{n}]")
        })?;
        let (m, n, l, t) = (
            frames.len(),
            frames[0].samples.len(),
            entry_count(frames),
            TEXELS_PER_ROW,
        );
        write!(
            out,
            "\
const int {FRAMES} = {m};
const int {SAMPLES} = {n};
const int SPECGEN_ENTRIES = {l};
const int SPECGEN_TEXELS_PER_ROW = {t};
// The table's data (specgen --data FILE) as an RGBA32F texture {t} texels wide, read with
// texelFetch (no filtering): texel 3 * i + c is column c of K[i], the offsets follow from
// texel 3 * SPECGEN_ENTRIES, four to a texel (docs/shaders.md, \"The buffer form\").
#ifdef VULKAN
layout(set = 0, binding = 0) uniform highp sampler2D specgenTable;
#else
uniform highp sampler2D specgenTable;
#endif
highp vec4 specgenTexel(highp int t) {{
    return texelFetch(specgenTable, ivec2(t % SPECGEN_TEXELS_PER_ROW, t / SPECGEN_TEXELS_PER_ROW), 0);
}}
// Entry i = f * {SAMPLES} + n of K and of the offsets.
mat3 specgenK(highp int i) {{
    return mat3(specgenTexel(3 * i).xyz, specgenTexel(3 * i + 1).xyz, specgenTexel(3 * i + 2).xyz);
}}
highp float specgenOffset(highp int i) {{
    return specgenTexel(3 * SPECGEN_ENTRIES + i / 4)[i % 4];
}}
"
        )?;
        if options.snippet {
            write_helpers(out, frames, true)?;
        }
        Ok(())
    }
}

/// The arrays of a sequence: the opening comment, M and N, K and the offsets.
fn write_arrays(out: &mut dyn Write, frames: &[Table], options: EmitOptions) -> fmt::Result {
    let opening = Opening::new(
        "K[n] is mat3, listed by columns (GLSL's constructor order); K[n] * s is the row-major product.",
    );
    write_preamble(out, frames, options, &opening, |k, n| {
        format!("K[{k}] * s[{n}]")
    })?;
    let (m, n, len) = (frames.len(), frames[0].samples.len(), entry_count(frames));
    writeln!(out, "const int {FRAMES} = {m};\nconst int {SAMPLES} = {n};")?;
    writeln!(out, "const mat3 K[{len}] = mat3[](")?;
    write_matrices(out, frames, false, |k| {
        let [c0, c1, c2] = columns(k, f32_padded);
        format!("mat3(\n        {c0},\n        {c1},\n        {c2}\n    )")
    })?;
    writeln!(out, ");")?;
    write!(out, "const float offsets[{len}] = ")?;
    write_offsets(out, frames, f32_literal, "float[](", ")", "")?;
    writeln!(out, ";")
}

/// The helpers; in the buffer form they read through `specgenK` and
/// `specgenOffset` and index with `highp int`.
fn write_helpers(out: &mut dyn Write, frames: &[Table], buffer: bool) -> fmt::Result {
    let framed = framed(frames);
    let index = if buffer { "highp int" } else { "int" };
    let entry = ior_entry(framed, FRAMES, SAMPLES);
    let read = if buffer {
        format!("specgenOffset({entry})")
    } else {
        format!("offsets[{entry}]")
    };
    write_c_ior(out, framed, ["", "float", index, ""], &read)?;
    let frame = frame_parameter(framed, &format!("{index} frame"));
    let n = frames[0].samples.len();
    writeln!(
        out,
        "{COMBINE_COMMENT}vec3 specgenCombine({frame}vec3 s[{n}]) {{"
    )?;
    if buffer {
        let first = first_entry(framed, FRAMES, SAMPLES, "0");
        write!(
            out,
            "    highp int first = {first};
    vec3 c = vec3(0.0);
    for (highp int n = 0; n < {SAMPLES}; ++n) {{
        c += specgenK(first + n) * s[n];
    }}
    return max(c, vec3(0.0));
}}
"
        )?;
    } else {
        write_unrolled(
            out,
            frames,
            ["int k = ", "vec3 c = ", "max(c, vec3(0.0))"],
            |i| match framed {
                true => format!("K[{}] * s[{i}]", unrolled_entry(true, i, "")),
                false => format!("K{i} * s[{i}]"),
            },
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
const int SPECGEN_TILE_WIDTH = {w};
const int SPECGEN_TILE_HEIGHT = {h};
const int SPECGEN_TILE[{len}] = int[](
{rows}
);
int specgenSet(int frame, ivec2 pixel) {{
    int t = SPECGEN_TILE[(pixel.y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + pixel.x % SPECGEN_TILE_WIDTH];
    return (frame % {FRAMES} + t) % {FRAMES};
}}
",
        rows = tile_rows(&tile, "", ""),
    )
}
