//! What the WGSL, HLSL, MSL and Rust emitters share, and with several frames
//! the GLSL and C++ ones too: f32 literals, the comment block that opens each
//! module, the layout of a sequence's arrays, and the wording of the helper
//! functions' comments.

use super::common::write_debug_comments;
use super::options::EmitOptions;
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

/// The entry of K that sample `i`'s term of the combination reads: `i` itself,
/// or with several frames `i` past `k`, the first entry of the frame (integer
/// literals carrying `suffix`).
pub(super) fn combine_entry(framed: bool, i: usize, suffix: &str) -> String {
    match (framed, i) {
        (false, _) => i.to_string(),
        (true, 0) => "k".to_string(),
        (true, _) => format!("k + {i}{suffix}"),
    }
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
    let table = &frames[0];
    let n = table.samples.len();
    let m = frames.len();
    let c = &table.config;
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
    let note = super::common::material_note(c).map_or(String::new(), |n| format!("// {n}\n"));
    let size = if m == 1 {
        format!("{n} samples")
    } else {
        format!("{n} samples x {m} frames")
    };
    writeln!(
        out,
        "// specgen: {size}, {placement}, {offsets}, {} observer, reference line {}{weights}",
        c.cmf.name(),
        c.reference_line.name(),
    )?;
    out.write_all(note.as_bytes())?;
    if let Some(space) = super::common::space_note(c) {
        writeln!(out, "// {space}")?;
    }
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

/// How one language spells the per-pixel set helper of a sequence.
pub(super) struct SetSpelling {
    /// A module-scope integer constant, given its name and value (the
    /// dialect's [`Dialect::count`]).
    pub count: fn(&str, usize) -> String,
    /// The tile array's declaration up to its first element, given the
    /// tile's length, width and height.
    pub open: fn(usize, usize, usize) -> String,
    /// Around each row of the tile, the opening given the width: nothing for
    /// a flat array.
    pub row: (fn(usize) -> String, &'static str),
    /// After its last element.
    pub close: &'static str,
    /// The function, reading `SPECGEN_TILE`, `SPECGEN_TILE_WIDTH`,
    /// `SPECGEN_TILE_HEIGHT` and the dialect's M.
    pub function: &'static str,
}

/// The comment above the per-pixel set helper.
const SET_COMMENT: &str = "\
// The set pixel (x, y) draws on frame `frame` under an engine's TAA (an exponential history
// clipped to each frame's neighbourhood): (frame + tile[y % H][x % W]) % M, the tile of the
// JSON output's `interleave`. Pass it as the frame to the helpers above. For a box average
// of the frames (refining a still image) pass the frame counter itself instead.
";

/// The tile of `frames` sets and the helper that picks a pixel's set from it
/// (nothing for a single set).
pub(super) fn set_helper(frames: usize, spelling: &SetSpelling) -> String {
    if frames == 1 {
        return String::new();
    }
    let tile = crate::interleave::Interleave::for_sets(frames);
    let declare = |name: &str, value: usize| (spelling.count)(name, value) + "\n";
    let rows: Vec<String> = tile
        .offsets
        .chunks(tile.width)
        .map(|row| {
            let values: Vec<String> = row.iter().map(u32::to_string).collect();
            format!(
                "    {}{}{}",
                (spelling.row.0)(tile.width),
                values.join(", "),
                spelling.row.1
            )
        })
        .collect();
    format!(
        "{SET_COMMENT}{}{}{}\n{}\n{}\n{}",
        declare("SPECGEN_TILE_WIDTH", tile.width),
        declare("SPECGEN_TILE_HEIGHT", tile.height),
        (spelling.open)(tile.offsets.len(), tile.width, tile.height),
        rows.join(",\n"),
        spelling.close,
        spelling.function,
    )
}

/// The two IOR helpers in the C-like shading languages (GLSL, HLSL, MSL), whose
/// spelling differs only in the float literal suffix (`f` in Metal), and the
/// comment of the combination helper that follows them. With several frames the
/// helpers take the frame counter first and read frame `frame % M`'s entries.
pub(super) fn c_like_ior_helpers(framed: bool, suffix: &str) -> String {
    let (frame, index) = if framed {
        (
            "int frame, ",
            "(frame % SPECGEN_FRAMES) * SPECGEN_SAMPLES + n",
        )
    } else {
        ("", "n")
    };
    format!(
        "{IOR_COMMENT}\
         float specgenIor(float baseIor, float abbe, {frame}int n) {{\n    \
             return baseIor + (baseIor - 1.0{suffix}) / abbe * offsets[{index}];\n}}\n\
         {IOR_GLTF_COMMENT}\
         float specgenIorGltf(float baseIor, float dispersion, {frame}int n) {{\n    \
             return baseIor + (baseIor - 1.0{suffix}) * (dispersion / 20.0{suffix}) * offsets[{index}];\n}}\n\
         {COMBINE_COMMENT}"
    )
}

/// The comment above the Abbe-number IOR helper.
pub(super) const IOR_COMMENT: &str =
    "// Index of refraction of sample n, from the base IOR and the Abbe number V.\n";
/// The comment above the glTF IOR helper.
pub(super) const IOR_GLTF_COMMENT: &str = "// The same from glTF KHR_materials_dispersion's `dispersion` (= 20 / V; \
     exact with --reference-line d).\n";
/// The comment above the combination helper.
pub(super) const COMBINE_COMMENT: &str =
    "// The colour: the sum of K_n applied to sample n's fetched background s[n], clamped at 0.\n";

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
