//! Presentation: a [`Table`] written out in the language the user pastes it into.
//!
//! Emitters only format; every number comes from the table. `text`, `glsl` and
//! `cpp` reproduce the reference tool's layout byte for byte. Every emitter
//! takes a temporal sequence of tables (one per frame, [`emit_frames`]); a
//! sequence of one frame is written in the single-table layout of [`emit`].

mod cpp;
mod glsl;
mod hlsl;
mod json;
mod msl;
pub mod number;
mod reference;
mod rust;
mod shader;
mod text;
mod wgsl;

use crate::table::{Frames, Table};
use serde::Serialize;
use std::io::{self, Write};

/// Output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// Human-readable matrices (rows) and offsets; the reference tool's default.
    Text,
    /// GLSL `const mat3` / `const float[]` declarations (column order).
    Glsl,
    /// C++ `const std::array<double, N>` declarations (column order).
    Cpp,
    /// One JSON object with every setting and full-precision numbers.
    Json,
    /// WGSL `const` module-scope declarations (`mat3x3<f32>` by columns).
    Wgsl,
    /// HLSL `static const float3x3` declarations (constructor by rows, `mul(K, s)`).
    Hlsl,
    /// Metal Shading Language `constant metal::float3x3` declarations (by columns).
    Msl,
    /// Rust `pub const` arrays, `K[n][row][column]`.
    Rust,
}

impl Format {
    /// Every format, in the order `--help` lists them.
    pub const ALL: [Format; 8] = [
        Format::Text,
        Format::Glsl,
        Format::Cpp,
        Format::Json,
        Format::Wgsl,
        Format::Hlsl,
        Format::Msl,
        Format::Rust,
    ];

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Format::Text => "text",
            Format::Glsl => "glsl",
            Format::Cpp => "cpp",
            Format::Json => "json",
            Format::Wgsl => "wgsl",
            Format::Hlsl => "hlsl",
            Format::Msl => "msl",
            Format::Rust => "rust",
        }
    }
}

/// Options that change what is written but not the numbers.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EmitOptions {
    /// Also print Σ W_n and Σ K_n before the constants.
    pub debug: bool,
    /// Also write the helper functions (per-sample IOR, clamped combination)
    /// beside the constants, in the code formats.
    pub snippet: bool,
}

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
            glsl::write(out, frames, options)?;
            note.map_or(Ok(()), |n| writeln!(out, "// {n}"))
        }
        Format::Cpp => {
            cpp::write(out, frames, options)?;
            note.map_or(Ok(()), |n| writeln!(out, "// {n}"))
        }
        Format::Json => json::write(out, frames),
        Format::Wgsl => wgsl::write(out, frames, options),
        Format::Hlsl => hlsl::write(out, frames, options),
        Format::Msl => msl::write(out, frames, options),
        Format::Rust => rust::write(out, frames, options),
    }
}

/// The working space the matrices act on, one line; `None` for sRGB.
fn space_note(config: &crate::config::Config) -> Option<String> {
    let space = config.colour_space;
    (!space.is_srgb()).then(|| format!("K_n act on linear RGB of {}", space.describe()))
}

/// What the shader needs of the material the offsets come from, one line:
/// its name, n at the reference line, Abbe number and glTF `dispersion`
/// (always 20/V_d, helium d, as `KHR_materials_dispersion` defines it).
fn material_note(config: &crate::config::Config) -> Option<String> {
    let material = config.material?;
    let lines = config.reference_line.lines();
    let (n, v) = (material.reference_index(&lines), material.abbe(&lines));
    let line = config.reference_line.name();
    Some(format!(
        "Material: {} (n_{line} = {n:.5}, V_{line} = {v:.2}, glTF dispersion = 20/V_d = {:.4}): ior_n = {n:.5} + {:.6} * offsets[n]",
        material.name,
        material.gltf_dispersion(),
        (n - 1.0) / v
    ))
}

/// The `// Debug Info` block shared by the code formats, written as comments so the
/// output still compiles.
fn debug_comment(table: &Table) -> String {
    use number::{fixed_signed, general};
    let s = table.xyz_weight_sum;
    let mut out = format!(
        "// Debug Info:\n// Sum Wn: {}, {}, {}\n// Sum Kn (rows):\n",
        general(s[0]),
        general(s[1]),
        general(s[2])
    );
    for row in &table.sum.0 {
        let cells: Vec<String> = row.iter().map(|&v| fixed_signed(v)).collect();
        out.push_str(&format!("// {}\n", cells.join(" ")));
    }
    out
}

/// [`debug_comment`] of a single table, or of each frame under a line naming it.
fn write_debug_comments(out: &mut dyn Write, frames: &[Table]) -> io::Result<()> {
    if let [table] = frames {
        return out.write_all(debug_comment(table).as_bytes());
    }
    for (f, table) in frames.iter().enumerate() {
        write!(
            out,
            "// Frame {f} of {}:\n{}",
            frames.len(),
            debug_comment(table)
        )?;
    }
    Ok(())
}

/// Every sample of a sequence in the order of the flattened arrays, as
/// (entry, frame, sample): entry f·N + n is frame f's sample n.
fn entries(frames: &[Table]) -> impl Iterator<Item = (usize, usize, &crate::table::Sample)> {
    let n = frames[0].samples.len();
    frames.iter().enumerate().flat_map(move |(f, table)| {
        table
            .samples
            .iter()
            .enumerate()
            .map(move |(i, s)| (f * n + i, f, s))
    })
}

/// The wavelength label of a sample, e.g. `486.1nm`.
fn wavelength_label(lambda_nm: f64) -> String {
    format!("{lambda_nm:.1}nm")
}

/// The matrices listed column by column (GLSL's constructor order), with the
/// layout shared by the GLSL and C++ emitters.
fn column_major_body(m: &crate::colour::matrix::Mat3) -> String {
    use number::fixed_signed;
    let cols: Vec<String> = (0..3)
        .map(|c| {
            let col = m.column(c);
            format!(
                "    {}, {}, {}",
                fixed_signed(col[0]),
                fixed_signed(col[1]),
                fixed_signed(col[2])
            )
        })
        .collect();
    cols.join(",\n")
}

/// Offsets joined as the reference tool prints them (fixed, 8 decimals).
fn offsets_list(table: &Table, separator: &str) -> String {
    table
        .samples
        .iter()
        .map(|s| number::fixed(s.offset))
        .collect::<Vec<_>>()
        .join(separator)
}
