//! Presentation: a [`Table`] written out in the language the user pastes it into.
//!
//! Emitters only format; every number comes from the table. `text`, `glsl` and
//! `cpp` reproduce the reference tool's layout byte for byte. Every emitter
//! takes a temporal sequence of tables (one per frame, [`emit_frames`]); a
//! sequence of one frame is written in the single-table layout of [`emit`].

pub mod buffer;
mod common;
mod cpp;
mod glsl;
mod helpers;
mod hlsl;
mod json;
mod msl;
pub(crate) mod number;
mod options;
mod reference;
mod rust;
mod shader;
mod text;
mod wgsl;

pub use options::{EmitOptions, Format};

use crate::table::{Frames, Table};
use common::{material_note, space_note};
use std::io::{self, Write};

/// Write `table` in `format`.
///
/// # Panics
/// If the table holds a number that is not finite as an f32, which no table
/// from [`crate::generate`] does (see [`write_frames`], which returns an error
/// instead).
pub fn emit(table: &Table, format: Format, options: EmitOptions) -> String {
    to_string(std::slice::from_ref(table), format, options)
}

/// Write a temporal sequence of tables (one per frame, as
/// [`crate::generate_frames`] builds them) in `format`.
///
/// With one frame this is exactly [`emit`] of that frame. With M > 1 frames of
/// N samples each:
/// - `text` writes each frame's table after a `Frame m of M:` line (m from 0);
/// - `json` writes the configuration once and a `frames` array, each entry
///   holding what the single-table object holds besides `config`;
/// - the code formats write M·N-entry arrays `K` and `offsets`, frame m's sample
///   n at entry m·N + n, with named constants for M and N; a renderer counting
///   frames uses set `frame % M`. With [`EmitOptions::snippet`] the helper
///   functions take the frame counter before the sample index.
///
/// # Panics
/// As [`emit`].
pub fn emit_frames(frames: &Frames, format: Format, options: EmitOptions) -> String {
    to_string(frames, format, options)
}

/// [`emit_frames`] written to `out` as it is produced, so that a large
/// sequence never has to fit in memory as text. Fails with
/// [`io::ErrorKind::InvalidData`] (before writing anything) if a table holds a
/// number that is not finite as an f32, and with `out`'s errors.
pub fn write_frames(
    frames: &Frames,
    format: Format,
    options: EmitOptions,
    out: &mut dyn Write,
) -> io::Result<()> {
    write_tables(frames, format, options, out)
}

fn to_string(frames: &[Table], format: Format, options: EmitOptions) -> String {
    let mut bytes = Vec::new();
    write_tables(frames, format, options, &mut bytes)
        .expect("tables are finite and writing to memory does not fail");
    String::from_utf8(bytes).expect("every emitter writes UTF-8")
}

/// [`write_frames`] on tables known to be a non-empty sequence of equal size.
fn write_tables(
    frames: &[Table],
    format: Format,
    options: EmitOptions,
    out: &mut dyn Write,
) -> io::Result<()> {
    for table in frames {
        table
            .check_finite()
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    }
    let note = material_note(&frames[0].config);
    // The working space, after the material, where the reference layouts end;
    // nothing for sRGB, whose output stays the reference tool's.
    let note = match (note, space_note(&frames[0].config)) {
        (Some(m), Some(s)) if format == Format::Text => Some(format!("{m}\n{s}")),
        (Some(m), Some(s)) => Some(format!("{m}\n// {s}")),
        (m, s) => m.or(s),
    };
    match format {
        // The reference layouts end with the material, so their usual lines keep
        // their places; JSON has a `material` object; the other formats say it
        // in their opening comment.
        Format::Text => {
            text::write(out, frames, options)?;
            note.map_or(Ok(()), |n| writeln!(out, "{n}"))
        }
        Format::Glsl => {
            shader::write_code(out, frames, options, &glsl::CODE)?;
            note.map_or(Ok(()), |n| writeln!(out, "// {n}"))
        }
        Format::Cpp => {
            shader::write_code(out, frames, options, &cpp::CODE)?;
            note.map_or(Ok(()), |n| writeln!(out, "// {n}"))
        }
        Format::Json => json::write(out, frames),
        Format::Wgsl => shader::write_code(out, frames, options, &wgsl::CODE),
        Format::Hlsl => shader::write_code(out, frames, options, &hlsl::CODE),
        Format::Msl => shader::write_code(out, frames, options, &msl::CODE),
        Format::Rust => shader::write_code(out, frames, options, &rust::CODE),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ColourSpace, Config, Material};

    #[test]
    fn the_material_and_space_notes_close_the_reference_layouts_in_their_own_syntax() {
        let config = Config {
            material: Some(Material::find("N-BK7").unwrap()),
            colour_space: ColourSpace::Rec2020,
            ..Config::default()
        };
        let table = crate::generate(&config).unwrap();
        // ITU-R BT.2020's primaries and D65, as the note spells them.
        let space = "K_n act on linear RGB of colour space rec2020 (primaries xy R 0.708 0.292, \
                     G 0.17 0.797, B 0.131 0.046; white 0.3127 0.329)";
        let last_two = |format| {
            let text = emit(&table, format, EmitOptions::default());
            let lines: Vec<String> = text.lines().map(String::from).collect();
            [
                lines[lines.len() - 2].clone(),
                lines[lines.len() - 1].clone(),
            ]
        };
        // The text layout ends with bare lines, the code layouts with comments.
        let [material, last] = last_two(Format::Text);
        assert!(
            material.starts_with("Material: N-BK7 (n_D = "),
            "{material}"
        );
        assert_eq!(last, space);
        for format in [Format::Glsl, Format::Cpp] {
            let [m, s] = last_two(format);
            assert_eq!(m, format!("// {material}"));
            assert_eq!(s, format!("// {space}"));
        }
    }
}
