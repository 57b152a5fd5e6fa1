//! WGSL (wgpu, Bevy, WebGPU): module-scope `const` declarations, the matrices
//! as `array<mat3x3<f32>, N>` built from column vectors, the offsets as
//! `array<f32, N>`, and with `--snippet` the helper functions. Several frames
//! make both arrays M·N long. The buffer form reads the numbers from a
//! storage buffer instead.

use super::options::EmitOptions;
use super::writer::{
    COMBINE_COMMENT, FRAMES, IOR_COMMENT, IOR_GLTF_COMMENT, Opening, SAMPLES, SET_COMMENT, Writer,
    columns, entry_count, f32_literal, f32_padded, first_entry, frame_parameter, framed, ior_entry,
    set_tile, tile_rows, unrolled_entry, write_buffer_preamble, write_matrices, write_offsets,
    write_preamble, write_unrolled,
};
use crate::table::Table;
use std::fmt::{self, Write};

/// The WGSL writer.
pub(super) struct Wgsl;

impl Writer for Wgsl {
    fn write_constants(
        &self,
        out: &mut dyn Write,
        frames: &[Table],
        options: EmitOptions,
    ) -> fmt::Result {
        let opening = Opening::new(
            "K[n] is mat3x3<f32>, listed by columns (WGSL's constructor order); K[n] * s is the row-major product.",
        );
        write_preamble(out, frames, options, &opening, |k, n| {
            format!("K[{k}] * s[{n}]")
        })?;
        let (m, n, len) = (frames.len(), frames[0].samples.len(), entry_count(frames));
        if framed(frames) {
            writeln!(
                out,
                "const {FRAMES}: u32 = {m};\nconst {SAMPLES}: u32 = {n};"
            )?;
        }
        writeln!(
            out,
            "const K: array<mat3x3<f32>, {len}> = array<mat3x3<f32>, {len}>("
        )?;
        write_matrices(out, frames, false, |k| {
            let [c0, c1, c2] = columns(k, f32_padded);
            format!(
                "mat3x3<f32>(\n        vec3<f32>({c0}),\n        vec3<f32>({c1}),\n        vec3<f32>({c2})\n    )"
            )
        })?;
        writeln!(out, ");")?;
        write!(out, "const offsets: array<f32, {len}> = ")?;
        let open = format!("array<f32, {len}>(");
        write_offsets(out, frames, f32_literal, &open, ")", "")?;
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
        let opening = Opening {
            orientation: "K[n] is mat3x3<f32>, read from the storage buffer (its columns); K[n] * s is the row-major product.",
            offsets: "specgen_table.offsets",
            frames: FRAMES,
            samples: SAMPLES,
        };
        write_buffer_preamble(out, frames, options, &opening, |k, n| {
            format!("specgen_table.K[{k}] * s[{n}]")
        })?;
        let (m, n, l) = (frames.len(), frames[0].samples.len(), entry_count(frames));
        write!(
            out,
            "\
const {FRAMES}: u32 = {m};
const {SAMPLES}: u32 = {n};
const SPECGEN_ENTRIES: u32 = {l};
// The table's data (specgen --data FILE) in a storage buffer of at least 52 * {l} bytes:
// K_i's columns padded to 16 bytes each, then the offsets (docs/shaders.md, \"The buffer form\").
// Set the group and binding to your pipeline's layout.
struct SpecgenTable {{
    K: array<mat3x3<f32>, {l}>,
    offsets: array<f32, {l}>,
}}
@group(0) @binding(0) var<storage, read> specgen_table: SpecgenTable;
// Entry i = f * {SAMPLES} + n of K and of the offsets.
fn specgen_k(i: u32) -> mat3x3<f32> {{
    return specgen_table.K[i];
}}
fn specgen_offset(i: u32) -> f32 {{
    return specgen_table.offsets[i];
}}
"
        )?;
        if options.snippet {
            write_helpers(out, frames, true)?;
        }
        Ok(())
    }
}

/// The helpers; in the buffer form they read through `specgen_k` and
/// `specgen_offset`.
fn write_helpers(out: &mut dyn Write, frames: &[Table], buffer: bool) -> fmt::Result {
    let framed = framed(frames);
    let entry = ior_entry(framed, FRAMES, SAMPLES);
    let read = if buffer {
        format!("specgen_offset({entry})")
    } else {
        format!("offsets[{entry}]")
    };
    let frame = frame_parameter(framed, "frame: u32");
    let n = frames[0].samples.len();
    write!(
        out,
        "{IOR_COMMENT}\
fn specgen_ior(base_ior: f32, abbe: f32, {frame}n: u32) -> f32 {{
    return base_ior + (base_ior - 1.0) / abbe * {read};
}}
{IOR_GLTF_COMMENT}\
fn specgen_ior_gltf(base_ior: f32, dispersion: f32, {frame}n: u32) -> f32 {{
    return base_ior + (base_ior - 1.0) * (dispersion / 20.0) * {read};
}}
{COMBINE_COMMENT}\
fn specgen_combine({frame}s: array<vec3<f32>, {n}>) -> vec3<f32> {{
"
    )?;
    if buffer {
        let first = first_entry(framed, FRAMES, SAMPLES, "0u");
        write!(
            out,
            "    let first = {first};
    var seen = s;
    var c = vec3<f32>(0.0);
    for (var n = 0u; n < {SAMPLES}; n++) {{
        c += specgen_k(first + n) * seen[n];
    }}
    return max(c, vec3<f32>(0.0));
}}
"
        )?;
    } else {
        write_unrolled(
            out,
            frames,
            ["let k = ", "var c = ", "max(c, vec3<f32>(0.0))"],
            |i| format!("K[{}] * s[{i}]", unrolled_entry(framed, i, "u")),
        )?;
    }
    write_set(out, frames)
}

/// The per-pixel set helper of a sequence. naga takes at most 2047 elements
/// in one constructor, so the tile is built a row at a time.
fn write_set(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    let Some(tile) = set_tile(frames) else {
        return Ok(());
    };
    let (w, h) = (tile.width, tile.height);
    write!(
        out,
        "{SET_COMMENT}\
const SPECGEN_TILE_WIDTH: u32 = {w};
const SPECGEN_TILE_HEIGHT: u32 = {h};
const SPECGEN_TILE: array<array<u32, {w}>, {h}> = array<array<u32, {w}>, {h}>(
{rows}
);
fn specgen_set(frame: u32, pixel: vec2<u32>) -> u32 {{
    let t = SPECGEN_TILE[pixel.y % SPECGEN_TILE_HEIGHT][pixel.x % SPECGEN_TILE_WIDTH];
    return (frame % {FRAMES} + t) % {FRAMES};
}}
",
        rows = tile_rows(&tile, &format!("array<u32, {w}>("), ")"),
    )
}
