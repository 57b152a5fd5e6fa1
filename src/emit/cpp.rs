//! C++: for one frame, the reference tool's layout, a `const std::array<double,
//! 9>` per sample (column by column, as GLSL's `mat3` constructor takes them)
//! and a `std::array` of offsets. Several frames need arrays indexed at run
//! time, so they are written as `K`, an array of M·N such matrices, and an
//! M·N-entry `offsets`, each double with the fewest digits that read back
//! exactly.

use super::number::f64_literal as literal;
use super::options::EmitOptions;
use super::writer::{
    COMBINE_COMMENT, FRAMES, Opening, SAMPLES, SET_COMMENT, Writer, columns, entry_count,
    frame_parameter, framed, ior_entry, set_tile, tile_rows, write_c_ior, write_closing_notes,
    write_frame_distances, write_matrices, write_offsets, write_preamble, write_reference,
};
use crate::table::Table;
use std::fmt::{self, Write};

/// The C++ writer.
pub(super) struct Cpp;

fn padded(value: f64) -> String {
    let text = literal(value);
    if text.starts_with('-') {
        text
    } else {
        format!(" {text}")
    }
}

impl Writer for Cpp {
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
                |i, body| format!("const std::array<double, 9> K{i} = {{\n{body}\n}}"),
                |n, list| format!("const std::array<double, {n}> offsets = {{{list}}}"),
            )?;
        } else {
            write_arrays(out, frames, options)?;
            write_frame_distances(out, frames)?;
        }
        if options.snippet {
            write_helpers(out, frames)?;
        }
        write_closing_notes(out, frames)
    }
}

/// The arrays of a sequence: the opening comment, M and N, K and the offsets.
fn write_arrays(out: &mut dyn Write, frames: &[Table], options: EmitOptions) -> fmt::Result {
    let opening =
        Opening::new("K[n] is a 3x3 matrix stored by columns: K[n][3 * c + r] is row r, column c.");
    write_preamble(out, frames, options, &opening, |k, n| {
        format!("K[{k}] * s[{n}]")
    })?;
    let (m, n, len) = (frames.len(), frames[0].samples.len(), entry_count(frames));
    writeln!(
        out,
        "const std::size_t {FRAMES} = {m};\nconst std::size_t {SAMPLES} = {n};"
    )?;
    writeln!(
        out,
        "const std::array<std::array<double, 9>, {len}> K = {{{{"
    )?;
    write_matrices(out, frames, false, |k| {
        let [c0, c1, c2] = columns(k, padded);
        format!("{{\n        {c0},\n        {c1},\n        {c2}\n    }}")
    })?;
    writeln!(out, "}}}};")?;
    write!(out, "const std::array<double, {len}> offsets = ")?;
    write_offsets(out, frames, literal, "{", "}", "")?;
    writeln!(out, ";")
}

/// The helpers in C++, `static` because the constants above have internal
/// linkage: an `inline` function using them, in a header included by two
/// translation units, would break the one definition rule. One frame's
/// matrices are separate constants, which the combination reaches through an
/// array of pointers.
fn write_helpers(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    let framed = framed(frames);
    let n = frames[0].samples.len();
    out.write_str("// Needs <algorithm>, <array> and <cstddef>.\n")?;
    let read = format!("offsets[{}]", ior_entry(framed, FRAMES, SAMPLES));
    write_c_ior(
        out,
        framed,
        ["static inline ", "double", "std::size_t", ""],
        &read,
    )?;
    let frame = frame_parameter(framed, "std::size_t frame");
    writeln!(
        out,
        "{COMBINE_COMMENT}\
         // s[n][c] is channel c of sample n; each K_n above is stored by columns.\n\
         static inline std::array<double, 3> specgenCombine({frame}const std::array<std::array<double, 3>, {n}>& s) {{"
    )?;
    let (matrices, matrix, bound) = if framed {
        (
            format!("    const std::size_t k = (frame % {FRAMES}) * {SAMPLES};\n"),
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
    write!(
        out,
        "{matrices}    \
         std::array<double, 3> colour{{}};\n    \
         for (std::size_t n = 0; n < {bound}; ++n)\n        \
             for (std::size_t c = 0; c < 3; ++c)\n            \
                 for (std::size_t r = 0; r < 3; ++r)\n                \
                     colour[r] += {matrix}[3 * c + r] * s[n][c];\n    \
         for (double& v : colour)\n        \
             v = std::max(v, 0.0);\n    \
         return colour;\n}}\n"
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
const std::size_t SPECGEN_TILE_WIDTH = {w};
const std::size_t SPECGEN_TILE_HEIGHT = {h};
const std::array<std::size_t, {len}> SPECGEN_TILE = {{
{rows}
}};
static inline std::size_t specgenSet(std::size_t frame, std::size_t x, std::size_t y) {{
    const std::size_t t = SPECGEN_TILE[(y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + x % SPECGEN_TILE_WIDTH];
    return (frame % {FRAMES} + t) % {FRAMES};
}}
",
        rows = tile_rows(&tile, "", ""),
    )
}
