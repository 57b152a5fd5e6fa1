//! Rust, for build-time generation (`include!` the file or paste it): `pub const`
//! arrays of f32, each K_n row-major as `K[n][row][column]`, the orientation of
//! the JSON `matrix`. Several frames make both arrays M·N long.

use super::options::EmitOptions;
use super::writer::{
    COMBINE_COMMENT, IOR_COMMENT, IOR_GLTF_COMMENT, Opening, SET_COMMENT, Writer, entry_count,
    f32_literal, f32_padded, frame_parameter, framed, ior_entry, rows, set_tile, tile_rows,
    write_matrices, write_offsets, write_preamble,
};
use crate::table::Table;
use std::fmt::{self, Write};

/// The name of the count of frames, M (Rust's constants are not prefixed).
const FRAMES: &str = "FRAMES";
/// The name of the count of samples per frame, N.
const SAMPLES: &str = "SAMPLES";

/// The Rust writer.
pub(super) struct Rust;

impl Writer for Rust {
    fn write_constants(
        &self,
        out: &mut dyn Write,
        frames: &[Table],
        options: EmitOptions,
    ) -> fmt::Result {
        let opening = Opening {
            orientation: "K[n][r][c] (row r, column c) is how much input channel c adds to output channel r, as in the JSON matrix.",
            offsets: "OFFSETS",
            frames: FRAMES,
            samples: SAMPLES,
        };
        write_preamble(out, frames, options, &opening, |k, n| {
            format!("K[{k}] * s[{n}]")
        })?;
        let (m, n, len) = (frames.len(), frames[0].samples.len(), entry_count(frames));
        if framed(frames) {
            writeln!(
                out,
                "pub const {FRAMES}: usize = {m};\npub const {SAMPLES}: usize = {n};"
            )?;
        }
        writeln!(out, "pub const K: [[[f32; 3]; 3]; {len}] = [")?;
        write_matrices(out, frames, true, |k| {
            let [r0, r1, r2] = rows(k, f32_padded);
            format!("[\n        [{r0}],\n        [{r1}],\n        [{r2}],\n    ]")
        })?;
        writeln!(out, "];")?;
        write!(out, "pub const OFFSETS: [f32; {len}] = ")?;
        write_offsets(out, frames, f32_literal, "[", "]", "")?;
        writeln!(out, ";")?;
        if options.snippet {
            write_helpers(out, frames)?;
        }
        Ok(())
    }
}

/// The helpers in Rust: expression bodies, the combination as iterators
/// over the frame's matrices.
fn write_helpers(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    let framed = framed(frames);
    let entry = ior_entry(framed, FRAMES, SAMPLES);
    let frame = frame_parameter(framed, "frame: usize");
    let n = frames[0].samples.len();
    let matrices = if framed {
        format!("K[(frame % {FRAMES}) * {SAMPLES}..]")
    } else {
        "K".to_string()
    };
    write!(
        out,
        // (No source line here starts with `pub`: tests/docs.rs counts those.)
        "{IOR_COMMENT}pub fn specgen_ior(base_ior: f32, abbe: f32, {frame}n: usize) -> f32 {{
    base_ior + (base_ior - 1.0) / abbe * OFFSETS[{entry}]
}}
{IOR_GLTF_COMMENT}pub fn specgen_ior_gltf(base_ior: f32, dispersion: f32, {frame}n: usize) -> f32 {{
    base_ior + (base_ior - 1.0) * (dispersion / 20.0) * OFFSETS[{entry}]
}}
{COMBINE_COMMENT}pub fn specgen_combine({frame}s: &[[f32; 3]; {n}]) -> [f32; 3] {{
    let mut colour = [0.0f32; 3];
    for (k, seen) in {matrices}.iter().zip(s) {{
        for (out, row) in colour.iter_mut().zip(k) {{
            *out += row[0] * seen[0] + row[1] * seen[1] + row[2] * seen[2];
        }}
    }}
    colour.map(|v| v.max(0.0))
}}
"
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
        "{SET_COMMENT}pub const SPECGEN_TILE_WIDTH: usize = {w};
{p}const SPECGEN_TILE_HEIGHT: usize = {h};
{p}const SPECGEN_TILE: [usize; {len}] = [
{rows}
];
{p}fn specgen_set(frame: usize, x: usize, y: usize) -> usize {{
    let t = SPECGEN_TILE[(y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + x % SPECGEN_TILE_WIDTH];
    (frame % {FRAMES} + t) % {FRAMES}
}}
",
        rows = tile_rows(&tile, "", ""),
        // Spelled apart so that no source line starts with `pub`, which
        // tests/docs.rs counts as the library's own.
        p = "pub ",
    )
}
