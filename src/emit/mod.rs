//! Presentation: a [`Table`] written out in the language the user pastes it into.
//!
//! Emitters only format; every number comes from the table. `text`, `glsl` and
//! `cpp` reproduce the reference tool's layout byte for byte. Every emitter
//! takes a temporal sequence of tables (one per frame, [`emit_frames`]); a
//! sequence of one frame is written in the single-table layout of [`emit`].
//! Each code format has one writer (`glsl.rs`, `wgsl.rs`, ...) that writes
//! its constants and, where it has one, its buffer form
//! ([`EmitOptions::layout`], [`buffer`]).

pub mod buffer;
mod common;
mod cpp;
mod glsl;
mod hlsl;
mod json;
mod msl;
pub(crate) mod number;
mod options;
mod rust;
mod text;
mod wgsl;
mod writer;

pub use options::{EmitOptions, Format};

use crate::table::{Frames, Table};
use std::fmt;
use std::io::{self, Write};
use writer::Writer;

/// Write `table` in `format`.
///
/// # Panics
/// If the table holds a number that is not finite as an f32, which no table
/// from [`crate::generate`] does, or if `options` ask for the buffer form of a
/// format without one (see [`write_frames`], which returns an error instead).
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
/// sequence never has to fit in memory as text: the one entry point every
/// other writes through. [`EmitOptions::layout`] chooses between the
/// constants and the buffer form ([`buffer::Layout::uses_buffer`]). Fails,
/// before writing anything, with [`io::ErrorKind::InvalidInput`] when the
/// layout is [`buffer::Layout::Buffer`] and `format` has no buffer form, with
/// [`io::ErrorKind::InvalidData`] if a table holds a number that is not
/// finite as an f32; and with `out`'s errors.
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
    let buffer = options
        .layout
        .uses_buffer(format, writer::entry_count(frames))
        .map_err(|e| io::Error::new(io::ErrorKind::InvalidInput, e))?;
    for table in frames {
        table
            .check_finite()
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    }
    let code: &dyn Writer = match format {
        Format::Text => {
            text::write(out, frames, options)?;
            for note in common::closing_notes(&frames[0].config) {
                writeln!(out, "{note}")?;
            }
            return Ok(());
        }
        Format::Json => return json::write(out, frames),
        Format::Glsl => &glsl::Glsl,
        Format::Cpp => &cpp::Cpp,
        Format::Wgsl => &wgsl::Wgsl,
        Format::Hlsl => &hlsl::Hlsl,
        Format::Msl => &msl::Msl,
        Format::Rust => &rust::Rust,
    };
    let mut out = Adapter { out, error: None };
    let written = if buffer {
        code.write_buffer(&mut out, frames, options)
    } else {
        code.write_constants(&mut out, frames, options)
    };
    written.map_err(|fmt::Error| {
        out.error
            .take()
            .unwrap_or_else(|| io::Error::other("a code writer failed"))
    })
}

/// `out` as the [`fmt::Write`] the code writers write to, keeping the first
/// error it returns (a [`fmt::Error`] carries none).
struct Adapter<'a> {
    out: &'a mut dyn Write,
    error: Option<io::Error>,
}

impl fmt::Write for Adapter<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.out.write_all(s.as_bytes()).map_err(|e| {
            self.error = Some(e);
            fmt::Error
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ColourSpace, Config, Material};
    use buffer::Layout;

    fn with_layout(layout: Layout) -> EmitOptions {
        EmitOptions {
            snippet: true,
            layout,
            ..EmitOptions::default()
        }
    }

    #[test]
    fn the_layout_option_chooses_the_form_and_a_format_without_a_buffer_form_refuses_it() {
        let frames = Frames::from(crate::generate(&Config::default()).unwrap());
        let constants = emit_frames(&frames, Format::Wgsl, with_layout(Layout::Constants));
        let buffer = emit_frames(&frames, Format::Wgsl, with_layout(Layout::Buffer));
        assert!(!constants.contains("// Buffer form"), "{constants}");
        assert!(buffer.contains("// Buffer form"), "{buffer}");
        assert!(
            buffer.contains("var<storage, read> specgen_table"),
            "{buffer}"
        );
        // Auto keeps a small table's constants.
        let auto = emit_frames(&frames, Format::Wgsl, with_layout(Layout::Auto));
        assert_eq!(auto, constants);
        // The default is the constants.
        assert_eq!(EmitOptions::default().layout, Layout::Constants);
        let mut out = Vec::new();
        let e = write_frames(&frames, Format::Rust, with_layout(Layout::Buffer), &mut out);
        let e = e.unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
        assert!(
            e.to_string().contains("rust format has no buffer form"),
            "{e}"
        );
        assert!(out.is_empty());
    }

    /// A destination that takes `room` bytes, then fails.
    struct Full {
        room: usize,
    }

    impl Write for Full {
        fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
            if self.room == 0 {
                return Err(io::Error::new(io::ErrorKind::StorageFull, "full"));
            }
            let n = bytes.len().min(self.room);
            self.room -= n;
            Ok(n)
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn a_code_writer_returns_the_destination_s_own_error() {
        let frames = Frames::from(crate::generate(&Config::default()).unwrap());
        for format in [Format::Glsl, Format::Wgsl, Format::Cpp, Format::Rust] {
            let mut out = Full { room: 100 };
            let e = write_frames(&frames, format, with_layout(Layout::Constants), &mut out);
            assert_eq!(
                e.unwrap_err().kind(),
                io::ErrorKind::StorageFull,
                "{format:?}"
            );
        }
    }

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
