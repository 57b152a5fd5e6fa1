//! What the WGSL, HLSL, MSL and Rust emitters share, and with several frames
//! the GLSL and C++ ones too: f32 literals, the comment block that opens each
//! module, the layout of a sequence's arrays, and the wording of the helper
//! functions' comments.

use super::common::write_debug_comments;
use super::helpers::{self, Helpers};
use super::options::EmitOptions;
use super::reference::{self, Spelling};
use crate::Choice;
use crate::methods::Method;
use crate::table::{Sample, Table};
use std::io::{self, Write};

pub(super) use super::number::f32_literal;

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

/// The reference layouts' closing comment, once per frame, for the array
/// layouts of GLSL and C++.
pub(super) fn write_frame_distances(out: &mut dyn Write, frames: &[Table]) -> io::Result<()> {
    for (f, table) in frames.iter().enumerate() {
        writeln!(
            out,
            "// Average offset distance, frame {f}: {}",
            super::number::fixed(table.average_offset_distance)
        )?;
    }
    Ok(())
}

/// How one language spells a 3×3 matrix literal.
pub(super) struct MatrixSpelling {
    /// Constructor before the three vectors, e.g. `mat3(`.
    pub open: &'static str,
    /// After them, e.g. `)`.
    pub close: &'static str,
    /// Around each vector's three numbers, e.g. `vec3<f32>(` and `)`.
    pub vector: (&'static str, &'static str),
    /// Whether the vectors are rows (HLSL, Rust) rather than columns.
    pub by_rows: bool,
    /// Whether every vector and matrix is followed by a comma, the last too
    /// (Rust's style), rather than only those before another.
    pub trailing_commas: bool,
    /// How a number is written.
    pub number: fn(f64) -> String,
}

/// Every frame's matrices as array elements, each under a comment naming its
/// entry, frame, sample and wavelength, one element after another, ending
/// with a newline.
pub(super) fn write_matrix_entries(
    out: &mut dyn Write,
    frames: &[Table],
    spelling: &MatrixSpelling,
) -> io::Result<()> {
    let (before, after) = spelling.vector;
    let number = spelling.number;
    let separator = |out: &mut dyn Write, last: bool| {
        out.write_all(match (spelling.trailing_commas, last) {
            (true, _) | (false, false) => b",\n",
            (false, true) => b"\n",
        })
    };
    let total = frames.len() * frames[0].samples.len();
    for (i, f, s) in super::common::entries(frames) {
        write!(
            out,
            "    // {}\n    {}\n",
            entry_label(frames, i, f, s),
            spelling.open
        )?;
        for k in 0..3 {
            let v = if spelling.by_rows {
                s.matrix.0[k]
            } else {
                s.matrix.column(k)
            };
            write!(
                out,
                "        {before}{}, {}, {}{after}",
                number(v[0]),
                number(v[1]),
                number(v[2])
            )?;
            separator(out, k == 2)?;
        }
        write!(out, "    {}", spelling.close)?;
        separator(out, i + 1 == total)?;
    }
    Ok(())
}

/// One language's spelling of the arrays every code format shares with
/// several frames (and the non-reference formats with one): the declarations
/// of K and of the offsets, each given the number of entries, M·N.
pub(super) struct Arrays {
    /// What the opening comment calls things.
    pub dialect: Dialect,
    /// How each K_n is written.
    pub matrix: MatrixSpelling,
    /// K's declaration up to its opening bracket.
    pub k_open: fn(usize) -> String,
    /// The line that closes K.
    pub k_close: &'static str,
    /// The offsets' declaration up to its initialiser.
    pub offsets_decl: fn(usize) -> String,
    /// The initialiser's opening and closing, and the padding inside them on
    /// one line.
    pub offsets_brackets: (fn(usize) -> String, &'static str, &'static str),
    /// How an offset is written.
    pub literal: fn(f64) -> String,
}

/// Everything one shading language's code format is written with.
pub(super) struct Code {
    /// The reference tool's layout of a single table (GLSL and C++ reproduce it).
    pub reference: Option<Spelling>,
    /// The arrays of a sequence, and of a single table without a reference layout.
    pub arrays: Arrays,
    /// The `--snippet` helpers.
    pub helpers: Helpers,
}

/// `frames` as `code`'s language writes them: the reference layout of one
/// table where the language has one (its closing comment then once per frame
/// for a sequence), the arrays otherwise, then with `--snippet` the helpers,
/// after the constants so that the reference layout stays intact.
pub(super) fn write_code(
    out: &mut dyn Write,
    frames: &[Table],
    options: EmitOptions,
    code: &Code,
) -> io::Result<()> {
    match (frames, &code.reference) {
        ([table], Some(spelling)) => reference::write(out, table, options, spelling)?,
        (_, Some(_)) => {
            write_arrays(out, frames, options, &code.arrays)?;
            write_frame_distances(out, frames)?;
        }
        (_, None) => write_arrays(out, frames, options, &code.arrays)?,
    }
    if options.snippet {
        helpers::write(out, frames[0].samples.len(), frames.len(), &code.helpers)?;
    }
    Ok(())
}

/// The opening comment, the counts and both arrays of `frames` in `spelling`.
pub(super) fn write_arrays(
    out: &mut dyn Write,
    frames: &[Table],
    options: EmitOptions,
    spelling: &Arrays,
) -> io::Result<()> {
    let len = frames.len() * frames[0].samples.len();
    write_preamble(out, frames, options, &spelling.dialect)?;
    out.write_all(counts(frames, &spelling.dialect).as_bytes())?;
    writeln!(out, "{}", (spelling.k_open)(len))?;
    write_matrix_entries(out, frames, &spelling.matrix)?;
    writeln!(out, "{}", spelling.k_close)?;
    let (open, close, pad) = spelling.offsets_brackets;
    out.write_all((spelling.offsets_decl)(len).as_bytes())?;
    write_offsets_array(out, frames, spelling.literal, &open(len), close, pad)?;
    out.write_all(b";\n")
}

/// How one language spells what the opening comment refers to.
pub(super) struct Dialect {
    /// The name of the offsets array.
    pub offsets: &'static str,
    /// Sample n's term of the combination, given its entry of K and n.
    pub term: fn(&str, usize) -> String,
    /// How K[n] is laid out, one comment line.
    pub orientation: &'static str,
    /// The name of the constant holding M, declared when there are several frames.
    pub frames: &'static str,
    /// The name of the constant holding N, likewise.
    pub samples: &'static str,
    /// A module-scope integer constant, given its name and value.
    pub count: fn(&str, usize) -> String,
}

/// The declarations of M and N for a sequence of several frames; nothing for
/// one, whose arrays are indexed by the sample alone.
pub(super) fn counts(frames: &[Table], dialect: &Dialect) -> String {
    if frames.len() == 1 {
        return String::new();
    }
    let declare = |name: &str, value: usize| (dialect.count)(name, value) + "\n";
    declare(dialect.frames, frames.len()) + &declare(dialect.samples, frames[0].samples.len())
}

/// The comment above entry `entry` of K: frame `frame`'s `sample`.
pub(super) fn entry_label(frames: &[Table], entry: usize, frame: usize, sample: &Sample) -> String {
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
pub(super) fn write_offsets_array(
    out: &mut dyn Write,
    frames: &[Table],
    literal: fn(f64) -> String,
    open: &str,
    close: &str,
    pad: &str,
) -> io::Result<()> {
    let line = |out: &mut dyn Write, table: &Table| -> io::Result<()> {
        for (i, s) in table.samples.iter().enumerate() {
            if i > 0 {
                out.write_all(b", ")?;
            }
            out.write_all(literal(s.offset).as_bytes())?;
        }
        Ok(())
    };
    if let [table] = frames {
        write!(out, "{open}{pad}")?;
        line(out, table)?;
        return write!(out, "{pad}{close}");
    }
    writeln!(out, "{open}")?;
    for (f, table) in frames.iter().enumerate() {
        if f > 0 {
            out.write_all(b",\n")?;
        }
        write!(out, "    // frame {f}\n    ")?;
        line(out, table)?;
    }
    write!(out, "\n{close}")
}

/// The debug blocks (when asked for) and the comment that opens every module:
/// where the numbers came from, the sample wavelengths, the layout of K and how
/// a shader uses the constants.
pub(super) fn write_preamble(
    out: &mut dyn Write,
    frames: &[Table],
    options: EmitOptions,
    dialect: &Dialect,
) -> io::Result<()> {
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
    write_usage(out, frames, dialect)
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
fn write_wavelengths(out: &mut dyn Write, frames: &[Table]) -> io::Result<()> {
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
/// dialect's names.
fn write_usage(out: &mut dyn Write, frames: &[Table], dialect: &Dialect) -> io::Result<()> {
    let table = &frames[0];
    let (n, m) = (table.samples.len(), frames.len());
    let term = |n: usize| {
        let entry = if m == 1 {
            n.to_string()
        } else {
            format!("f * {} + {n}", table.samples.len())
        };
        (dialect.term)(&entry, n)
    };
    let index = if m == 1 {
        writeln!(out, "// {}", dialect.orientation)?;
        "n"
    } else {
        writeln!(out, "// {}", dialect.orientation.replace("K[n]", "K[i]"))?;
        write!(
            out,
            "// Frame f's sample n is entry i = f * {samples} + n of K and {offsets}. Draw the frame\n\
             // numbered `frame` (a counter, one per rendered frame) with f = frame % {frames}: accumulated\n\
             // over time, the {m} sets average to a finer sampling of the spectrum. That whole-screen\n\
             // cycling suits a box average of the frames (refining a still image); under an engine's\n\
             // TAA give each pixel (x, y) its own set, f = (frame + tile[y % H][x % W]) % {frames},\n\
             // with the tile of the JSON output's `interleave`.\n",
            samples = dialect.samples,
            offsets = dialect.offsets,
            frames = dialect.frames,
        )?;
        "i"
    };
    write!(
        out,
        "// Per sample n, with the material's ior and Abbe number V:\n\
         //   ior_n  = ior + ((ior - 1) / V) * {offsets}[{index}]   (glTF: (ior - 1) / V = (ior - 1) * dispersion / 20)\n\
         //   s[n]   = background seen through the ray refracted with ior_n\n\
         //   colour = max({first} + ... + {last}, 0)\n",
        offsets = dialect.offsets,
        first = term(0),
        last = term(n - 1),
    )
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
}
