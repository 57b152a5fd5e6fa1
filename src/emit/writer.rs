//! What the code formats' writers share. Each language's file (`glsl.rs`,
//! `wgsl.rs`, ...) holds one [`Writer`] that writes its output top to bottom;
//! the pieces that read the same in every language are plain functions here:
//! the comment that opens a module, the matrices and offsets of a sequence
//! laid out as array elements, the reference tool's layout of one table, and
//! the comments and shared shapes of the `--snippet` helpers.

use super::common::{
    column_major_body, debug_comment, entries, offsets_list, wavelength_label, write_debug_comments,
};
use super::number::fixed;
use super::options::EmitOptions;
use crate::Choice;
use crate::colour::matrix::Mat3;
use crate::interleave::Interleave;
use crate::methods::Method;
use crate::table::{Sample, Table};
use std::fmt::{self, Write};

pub(super) use super::number::f32_literal;

/// The name of the count of frames, M, in every language but Rust.
pub(super) const FRAMES: &str = "SPECGEN_FRAMES";
/// The name of the count of samples per frame, N, likewise.
pub(super) const SAMPLES: &str = "SPECGEN_SAMPLES";

/// One language's writer of [`Format`](super::Format)'s code: the constant
/// form, and where the language has one the buffer form
/// ([`super::buffer::has_buffer_form`]).
pub(super) trait Writer {
    /// The constants of `frames`, then with [`EmitOptions::snippet`] the helpers.
    fn write_constants(
        &self,
        out: &mut dyn Write,
        frames: &[Table],
        options: EmitOptions,
    ) -> fmt::Result;

    /// The buffer form of `frames`: the declarations that read the data, then
    /// with [`EmitOptions::snippet`] the helpers reading through them.
    ///
    /// # Panics
    /// For a language without a buffer form, which the caller has ruled out
    /// with [`super::buffer::Layout::uses_buffer`].
    fn write_buffer(
        &self,
        _out: &mut dyn Write,
        _frames: &[Table],
        _options: EmitOptions,
    ) -> fmt::Result {
        unreachable!("the layout admits the buffer form only where a language has one")
    }
}

/// What the opening comment calls things in one language and form.
pub(super) struct Opening<'a> {
    /// How K[n] is laid out, one comment line.
    pub orientation: &'a str,
    /// The offsets as the shader reads them.
    pub offsets: &'a str,
    /// The name of the count of frames.
    pub frames: &'a str,
    /// The name of the count of samples.
    pub samples: &'a str,
}

impl<'a> Opening<'a> {
    /// The usual names, `offsets`, [`FRAMES`] and [`SAMPLES`], with `orientation`.
    pub(super) fn new(orientation: &'a str) -> Opening<'a> {
        Opening {
            orientation,
            offsets: "offsets",
            frames: FRAMES,
            samples: SAMPLES,
        }
    }
}

/// [`f32_literal`] with a space where a minus sign would stand, so columns of
/// mixed signs line up.
pub(super) fn f32_padded(value: f64) -> String {
    let text = f32_literal(value);
    if text.starts_with('-') {
        text
    } else {
        format!(" {text}")
    }
}

/// `m`'s three columns (GLSL's constructor order), each as `x, y, z`.
pub(super) fn columns(m: &Mat3, number: fn(f64) -> String) -> [String; 3] {
    [0, 1, 2].map(|c| triple(m.column(c), number))
}

/// `m`'s three rows, each as `x, y, z`.
pub(super) fn rows(m: &Mat3, number: fn(f64) -> String) -> [String; 3] {
    m.0.map(|row| triple(row, number))
}

fn triple(v: [f64; 3], number: fn(f64) -> String) -> String {
    format!("{}, {}, {}", number(v[0]), number(v[1]), number(v[2]))
}

/// The number of entries of the flattened arrays, M·N.
pub(super) fn entry_count(frames: &[Table]) -> usize {
    frames.len() * frames[0].samples.len()
}

/// The reference tool's layout of one table, which GLSL and C++ reproduce:
/// the debug block when asked for, `matrix(i, body)` (K_i's declaration
/// around its numbers listed by columns) under its wavelength, `offsets(n,
/// list)` and the average offset distance.
pub(super) fn write_reference(
    out: &mut dyn Write,
    table: &Table,
    options: EmitOptions,
    matrix: impl Fn(usize, &str) -> String,
    offsets: impl Fn(usize, &str) -> String,
) -> fmt::Result {
    if options.debug {
        out.write_str(&debug_comment(table))?;
    }
    for s in &table.samples {
        let body = column_major_body(&s.matrix);
        writeln!(
            out,
            "{}; // {}",
            matrix(s.index, &body),
            wavelength_label(s.wavelength_nm)
        )?;
    }
    let list = offsets_list(table, ", ");
    writeln!(out, "{};", offsets(table.samples.len(), &list))?;
    writeln!(
        out,
        "// Average offset distance: {}",
        fixed(table.average_offset_distance)
    )
}

/// The comments that close the constants of GLSL and C++: the material and
/// the working space, after everything else.
pub(super) fn write_closing_notes(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    for note in super::common::closing_notes(&frames[0].config) {
        writeln!(out, "// {note}")?;
    }
    Ok(())
}

/// The reference layout's closing comment, once per frame, after the arrays
/// of a sequence in GLSL and C++.
pub(super) fn write_frame_distances(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    for (f, table) in frames.iter().enumerate() {
        writeln!(
            out,
            "// Average offset distance, frame {f}: {}",
            fixed(table.average_offset_distance)
        )?;
    }
    Ok(())
}

/// Every frame's matrices as array elements, each `literal(K)` under a comment
/// naming its entry, frame, sample and wavelength, separated by commas (after
/// the last one too with `trailing_comma`, Rust's style), ending with a newline.
pub(super) fn write_matrices(
    out: &mut dyn Write,
    frames: &[Table],
    trailing_comma: bool,
    literal: impl Fn(&Mat3) -> String,
) -> fmt::Result {
    let total = entry_count(frames);
    for (i, f, s) in entries(frames) {
        let comma = if trailing_comma || i + 1 < total {
            ","
        } else {
            ""
        };
        writeln!(
            out,
            "    // {}\n    {}{comma}",
            entry_label(frames, i, f, s),
            literal(&s.matrix)
        )?;
    }
    Ok(())
}

/// The comment above entry `entry` of K: frame `frame`'s `sample`.
fn entry_label(frames: &[Table], entry: usize, frame: usize, sample: &Sample) -> String {
    if frames.len() == 1 {
        format!("K[{entry}]: {:.1} nm", sample.wavelength_nm)
    } else {
        format!(
            "K[{entry}]: frame {frame}, sample {}: {:.1} nm",
            sample.index, sample.wavelength_nm
        )
    }
}

/// The offsets of every frame in entry order, between an array constructor's
/// `open` and `close`: on one line (with `pad` inside the brackets) for one
/// frame, a line per frame otherwise, so that long sequences stay readable.
pub(super) fn write_offsets(
    out: &mut dyn Write,
    frames: &[Table],
    literal: fn(f64) -> String,
    open: &str,
    close: &str,
    pad: &str,
) -> fmt::Result {
    let line = |table: &Table| -> String {
        let values: Vec<String> = table.samples.iter().map(|s| literal(s.offset)).collect();
        values.join(", ")
    };
    if let [table] = frames {
        return write!(out, "{open}{pad}{}{pad}{close}", line(table));
    }
    writeln!(out, "{open}")?;
    for (f, table) in frames.iter().enumerate() {
        if f > 0 {
            out.write_str(",\n")?;
        }
        write!(out, "    // frame {f}\n    {}", line(table))?;
    }
    write!(out, "\n{close}")
}

/// The debug blocks (when asked for) and the comment that opens every module:
/// where the numbers came from, the sample wavelengths, the layout of K and how
/// a shader uses the constants, `term(entry, n)` being sample n's term of the
/// combination.
pub(super) fn write_preamble(
    out: &mut dyn Write,
    frames: &[Table],
    options: EmitOptions,
    opening: &Opening,
    term: impl Fn(&str, usize) -> String,
) -> fmt::Result {
    if options.debug {
        write_debug_comments(out, frames)?;
    }
    writeln!(out, "// specgen: {}", summary(frames))?;
    let c = &frames[0].config;
    if let Some(note) = super::common::material_note(c) {
        writeln!(out, "// {note}")?;
    }
    if let Some(space) = super::common::space_note(c) {
        writeln!(out, "// {space}")?;
    }
    write_wavelengths(out, frames)?;
    write_usage(out, frames, opening, term)
}

/// [`write_preamble`] and the line that opens the buffer form.
pub(super) fn write_buffer_preamble(
    out: &mut dyn Write,
    frames: &[Table],
    options: EmitOptions,
    opening: &Opening,
    term: impl Fn(&str, usize) -> String,
) -> fmt::Result {
    write_preamble(out, frames, options, opening, term)?;
    writeln!(
        out,
        "// Buffer form: the numbers are in the table's data, not in this code."
    )
}

/// The first line of the opening comment: the size, the method and its
/// placement, the offsets, the observer, the reference line and, for raw
/// weights, that they are raw.
fn summary(frames: &[Table]) -> String {
    let (n, m) = (frames[0].samples.len(), frames.len());
    let c = &frames[0].config;
    let placement = match c.method {
        Method::Diagonal(d) if d.mode.uses_range() => {
            format!(
                "{} over {}-{} nm, diagonal method",
                d.mode.name(),
                d.range.min_nm,
                d.range.max_nm
            )
        }
        Method::Diagonal(d) => format!("{}, diagonal method", d.mode.name()),
        Method::Spectral(_) => "spectral method".to_string(),
    };
    let offsets = match c.material {
        Some(material) => format!("offsets of {}", material.name),
        None => format!("{} offsets", c.dispersion.name()),
    };
    let weights = if c.method.corrected() {
        ""
    } else {
        ", raw weights"
    };
    let size = if m == 1 {
        format!("{n} samples")
    } else {
        format!("{n} samples x {m} frames")
    };
    format!(
        "{size}, {placement}, {offsets}, {} observer, reference line {}{weights}",
        c.cmf().name(),
        c.reference_line.name(),
    )
}

/// Every frame's sample wavelengths, a line per frame.
fn write_wavelengths(out: &mut dyn Write, frames: &[Table]) -> fmt::Result {
    let m = frames.len();
    for (f, table) in frames.iter().enumerate() {
        let wavelengths: Vec<String> = table
            .samples
            .iter()
            .map(|s| format!("{:.1}", s.wavelength_nm))
            .collect();
        let which = if m == 1 {
            String::new()
        } else {
            format!(", frame {f}")
        };
        writeln!(
            out,
            "// Sample wavelengths (nm){which}: {}",
            wavelengths.join(", ")
        )?;
    }
    Ok(())
}

/// How K is laid out and how a shader combines the samples with it, in the
/// language's names.
fn write_usage(
    out: &mut dyn Write,
    frames: &[Table],
    opening: &Opening,
    term: impl Fn(&str, usize) -> String,
) -> fmt::Result {
    let (n, m) = (frames[0].samples.len(), frames.len());
    let term = |i: usize| {
        let entry = if m == 1 {
            i.to_string()
        } else {
            format!("f * {n} + {i}")
        };
        term(&entry, i)
    };
    let index = if m == 1 {
        writeln!(out, "// {}", opening.orientation)?;
        "n"
    } else {
        writeln!(out, "// {}", opening.orientation.replace("K[n]", "K[i]"))?;
        write!(
            out,
            "// Frame f's sample n is entry i = f * {samples} + n of K and {offsets}. Draw the frame\n\
             // numbered `frame` (a counter, one per rendered frame) with f = frame % {frames}: accumulated\n\
             // over time, the {m} sets average to a finer sampling of the spectrum. That whole-screen\n\
             // cycling suits a box average of the frames (refining a still image); under an engine's\n\
             // TAA give each pixel (x, y) its own set, f = (frame + tile[y % H][x % W]) % {frames},\n\
             // with the tile of the JSON output's `interleave`.\n",
            samples = opening.samples,
            offsets = opening.offsets,
            frames = opening.frames,
        )?;
        "i"
    };
    write!(
        out,
        "// Per sample n, with the material's ior and Abbe number V:\n\
         //   ior_n  = ior + ((ior - 1) / V) * {offsets}[{index}]   (glTF: (ior - 1) / V = (ior - 1) * dispersion / 20)\n\
         //   s[n]   = background seen through the ray refracted with ior_n\n\
         //   colour = max({first} + ... + {last}, 0)\n",
        offsets = opening.offsets,
        first = term(0),
        last = term(n - 1),
    )
}

// --- The `--snippet` helpers ---------------------------------------------------
//
// Every language writes the same functions in the same order, with the same
// comments, parameters and formulas: the index of refraction of sample n from
// the Abbe number and from glTF's `dispersion`, the combination Σ K_n s[n]
// clamped at 0 and, with several frames, the per-pixel set. With several
// frames every helper takes the frame counter first and reads frame
// `frame % M`'s entries.

/// The comment above the Abbe-number IOR helper.
pub(super) const IOR_COMMENT: &str =
    "// Index of refraction of sample n, from the base IOR and the Abbe number V.\n";
/// The comment above the glTF IOR helper.
pub(super) const IOR_GLTF_COMMENT: &str = "// The same from glTF KHR_materials_dispersion's `dispersion` (= 20 / V; \
     exact with --reference-line d).\n";
/// The comment above the combination helper.
pub(super) const COMBINE_COMMENT: &str =
    "// The colour: the sum of K_n applied to sample n's fetched background s[n], clamped at 0.\n";
/// The comment above the per-pixel set helper.
pub(super) const SET_COMMENT: &str = "\
// The set pixel (x, y) draws on frame `frame` under an engine's TAA (an exponential history
// clipped to each frame's neighbourhood): (frame + tile[y % H][x % W]) % M, the tile of the
// JSON output's `interleave`. Pass it as the frame to the helpers above. For a box average
// of the frames (refining a still image) pass the frame counter itself instead.
";

/// Whether `frames` is a sequence of several frames, whose helpers take the
/// frame counter.
pub(super) fn framed(frames: &[Table]) -> bool {
    frames.len() > 1
}

/// The first entry of the frame drawn, `(frame % M) * N` in the counts named
/// `frames` and `samples`; `zero` for one frame.
pub(super) fn first_entry(framed: bool, frames: &str, samples: &str, zero: &str) -> String {
    if framed {
        format!("(frame % {frames}) * {samples}")
    } else {
        zero.to_string()
    }
}

/// The frame counter's `parameter` and its separator, leading a helper's
/// parameters with several frames; nothing for one.
pub(super) fn frame_parameter(framed: bool, parameter: &str) -> String {
    if framed {
        format!("{parameter}, ")
    } else {
        String::new()
    }
}

/// The entry the IOR helpers read: sample `n` of the frame drawn.
pub(super) fn ior_entry(framed: bool, frames: &str, samples: &str) -> String {
    if framed {
        first_entry(true, frames, samples, "") + " + n"
    } else {
        "n".to_string()
    }
}

/// The two IOR helpers of the C family (GLSL, HLSL, MSL and C++):
/// `prefix scalar name(...)`, their indices of type `index`, float literals
/// ending with `suffix`, reading offset `entry` through `read(entry)`.
pub(super) fn write_c_ior(
    out: &mut dyn Write,
    framed: bool,
    [prefix, scalar, index, suffix]: [&str; 4],
    read: &str,
) -> fmt::Result {
    let frame = frame_parameter(framed, &format!("{index} frame"));
    write!(
        out,
        "{IOR_COMMENT}\
         {prefix}{scalar} specgenIor({scalar} baseIor, {scalar} abbe, {frame}{index} n) {{\n    \
             return baseIor + (baseIor - 1.0{suffix}) / abbe * {read};\n\
         }}\n\
         {IOR_GLTF_COMMENT}\
         {prefix}{scalar} specgenIorGltf({scalar} baseIor, {scalar} dispersion, {frame}{index} n) {{\n    \
             return baseIor + (baseIor - 1.0{suffix}) * (dispersion / 20.0{suffix}) * {read};\n\
         }}\n"
    )
}

/// A combination with every term written out, as the matrices of one frame
/// may be separate constants and some compilers unroll nothing: with several
/// frames `k`, the frame's first entry, declared by `first` (e.g. `int k = `),
/// then `c` declared by `declare` (e.g. `vec3 c = `) as term 0, `term(i)`
/// added for each further sample, and `clamp` returned.
pub(super) fn write_unrolled(
    out: &mut dyn Write,
    frames: &[Table],
    [first, declare, clamp]: [&str; 3],
    term: impl Fn(usize) -> String,
) -> fmt::Result {
    if framed(frames) {
        writeln!(
            out,
            "    {first}{};",
            first_entry(true, FRAMES, SAMPLES, "")
        )?;
    }
    writeln!(out, "    {declare}{};", term(0))?;
    for i in 1..frames[0].samples.len() {
        writeln!(out, "    c += {};", term(i))?;
    }
    writeln!(out, "    return {clamp};\n}}")
}

/// Entry `i` of K in an unrolled combination: `i` for one frame, `k` and
/// `k + i` (integer literals ending with `suffix`) for several.
pub(super) fn unrolled_entry(framed: bool, i: usize, suffix: &str) -> String {
    match (framed, i) {
        (false, _) => i.to_string(),
        (true, 0) => "k".to_string(),
        (true, _) => format!("k + {i}{suffix}"),
    }
}

/// The tile of the sets of a sequence of `frames`, for the per-pixel set
/// helper; `None` for one frame.
pub(super) fn set_tile(frames: &[Table]) -> Option<Interleave> {
    framed(frames).then(|| Interleave::for_sets(frames.len()))
}

/// The tile's rows as array elements, each between `open` and `close`
/// (nothing for a flat array), separated by commas.
pub(super) fn tile_rows(tile: &Interleave, open: &str, close: &str) -> String {
    let rows: Vec<String> = tile
        .offsets
        .chunks(tile.width)
        .map(|row| {
            let values: Vec<String> = row.iter().map(u32::to_string).collect();
            format!("    {open}{}{close}", values.join(", "))
        })
        .collect();
    rows.join(",\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_round_trip_and_read_as_floats() {
        assert_eq!(f32_literal(1.0), "1.0");
        assert_eq!(f32_literal(-0.0), "0.0");
        assert_eq!(f32_literal(-1e-40), "-1e-40");
        assert_eq!(f32_literal(0.1), "0.1");
        assert_eq!(f32_literal(6.189e-5), "6.189e-5");
        assert_eq!(f32_padded(0.5), " 0.5");
        assert_eq!(f32_padded(-0.5), "-0.5");
        for v in [
            0.005_816_370_2,
            -0.117_822_36,
            0.982_497_98,
            1.0 / 3.0,
            7.3e-9,
        ] {
            let text = f32_literal(v);
            assert_eq!(text.parse::<f32>().unwrap(), v as f32, "{text}");
            assert!(text.contains('.') || text.contains('e'), "{text}");
        }
    }

    #[test]
    fn an_unrolled_combination_names_the_frame_entry_only_with_several_frames() {
        assert_eq!(unrolled_entry(false, 2, "u"), "2");
        assert_eq!(unrolled_entry(true, 0, "u"), "k");
        assert_eq!(unrolled_entry(true, 2, "u"), "k + 2u");
        assert_eq!(
            ior_entry(true, FRAMES, SAMPLES),
            "(frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES + n"
        );
        assert_eq!(ior_entry(false, FRAMES, SAMPLES), "n");
    }
}
