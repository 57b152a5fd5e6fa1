//! What the WGSL, HLSL, MSL and Rust emitters share, and with several frames
//! the GLSL and C++ ones too: f32 literals, the comment block that opens each
//! module, the layout of a sequence's arrays, and the wording of the helper
//! functions' comments.

use super::{EmitOptions, debug_comments};
use crate::methods::Method;
use crate::table::{Sample, Table};

/// The shortest decimal that reads back as the same f32 (at most 9 significant
/// digits), always with a `.` or an exponent so every target parses it as a
/// float, and never `-0` (a zero's sign carries no meaning here and `-0.0` reads
/// as a negated literal in some languages).
pub(super) fn f32_literal(value: f64) -> String {
    let v = value as f32;
    assert!(v.is_finite(), "table entries are finite");
    if v == 0.0 {
        return "0.0".to_string();
    }
    // Debug, unlike Display, keeps the `.0` on integral values and switches to
    // exponent form for very small or large magnitudes.
    format!("{v:?}")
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

/// The reference layouts' closing comment, once per frame, for the array
/// layouts of GLSL and C++.
pub(super) fn frame_distances(frames: &[Table]) -> String {
    frames
        .iter()
        .enumerate()
        .map(|(f, table)| {
            format!(
                "// Average offset distance, frame {f}: {}\n",
                super::number::fixed(table.average_offset_distance)
            )
        })
        .collect()
}

/// How one language spells a 3×3 matrix literal.
pub(super) struct MatrixSpelling {
    /// Constructor before the three vectors, e.g. `mat3(`.
    pub open: &'static str,
    /// After them, e.g. `)`.
    pub close: &'static str,
    /// Around each vector's three numbers, e.g. `vec3<f32>(` and `)`.
    pub vector: (&'static str, &'static str),
    /// Whether the vectors are rows (HLSL) rather than columns.
    pub by_rows: bool,
    /// How a number is written.
    pub number: fn(f64) -> String,
}

/// Every frame's matrices as array elements, each under a comment naming its
/// entry, frame, sample and wavelength, separated by `,\n`.
pub(super) fn matrix_entries(frames: &[Table], spelling: &MatrixSpelling) -> String {
    let (before, after) = spelling.vector;
    let number = spelling.number;
    let matrices: Vec<String> = super::entries(frames)
        .map(|(i, f, s)| {
            let vectors: Vec<String> = (0..3)
                .map(|k| {
                    let v = if spelling.by_rows {
                        s.matrix.0[k]
                    } else {
                        s.matrix.column(k)
                    };
                    format!(
                        "        {before}{}, {}, {}{after}",
                        number(v[0]),
                        number(v[1]),
                        number(v[2])
                    )
                })
                .collect();
            format!(
                "    // {}\n    {}\n{}\n    {}",
                entry_label(frames, i, f, s),
                spelling.open,
                vectors.join(",\n"),
                spelling.close
            )
        })
        .collect();
    matrices.join(",\n")
}

/// How one language spells what the opening comment refers to.
pub(super) struct Dialect {
    /// The name of the offsets array.
    pub offsets: &'static str,
    /// Sample n's term of the combination, with `{k}` for its entry of K and
    /// `{n}` for n.
    pub term: &'static str,
    /// How K[n] is laid out, one comment line.
    pub orientation: &'static str,
    /// The name of the constant holding M, declared when there are several frames.
    pub frames: &'static str,
    /// The name of the constant holding N, likewise.
    pub samples: &'static str,
    /// A module-scope integer constant, with `{name}` and `{value}`.
    pub count: &'static str,
}

/// The declarations of M and N for a sequence of several frames; nothing for
/// one, whose arrays are indexed by the sample alone.
pub(super) fn counts(frames: &[Table], dialect: &Dialect) -> String {
    if frames.len() == 1 {
        return String::new();
    }
    let declare = |name: &str, value: usize| {
        dialect
            .count
            .replace("{name}", name)
            .replace("{value}", &value.to_string())
            + "\n"
    };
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
pub(super) fn offsets_array(
    frames: &[Table],
    literal: impl Fn(f64) -> String,
    open: &str,
    close: &str,
    pad: &str,
) -> String {
    let line = |table: &Table| {
        table
            .samples
            .iter()
            .map(|s| literal(s.offset))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if frames.len() == 1 {
        return format!("{open}{pad}{}{pad}{close}", line(&frames[0]));
    }
    let lines: Vec<String> = frames
        .iter()
        .enumerate()
        .map(|(f, table)| format!("    // frame {f}\n    {}", line(table)))
        .collect();
    format!("{open}\n{}\n{close}", lines.join(",\n"))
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
pub(super) fn preamble(frames: &[Table], options: EmitOptions, dialect: &Dialect) -> String {
    let mut out = String::new();
    if options.debug {
        out.push_str(&debug_comments(frames));
    }
    let table = &frames[0];
    let n = table.samples.len();
    let m = frames.len();
    let c = &table.config;
    let placement = match c.method {
        Method::Diagonal if c.mode.uses_range() => {
            format!(
                "{} over {}-{} nm, diagonal method",
                c.mode.name(),
                c.min_nm,
                c.max_nm
            )
        }
        Method::Diagonal => format!("{}, diagonal method", c.mode.name()),
        Method::Spectral => "spectral method".to_string(),
    };
    let offsets = match c.material {
        Some(material) => format!("offsets of {}", material.name),
        None => format!("{} offsets", c.dispersion.name()),
    };
    let weights = if c.correct { "" } else { ", raw weights" };
    let note = super::material_note(c).map_or(String::new(), |n| format!("// {n}\n"));
    let size = if m == 1 {
        format!("{n} samples")
    } else {
        format!("{n} samples x {m} frames")
    };
    out.push_str(&format!(
        "// specgen: {size}, {placement}, {offsets}, {} observer, reference line {}{weights}\n",
        c.cmf.name(),
        c.reference_line.name(),
    ));
    out.push_str(&note);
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
        out.push_str(&format!(
            "// Sample wavelengths (nm){which}: {}\n",
            wavelengths.join(", ")
        ));
    }
    let term = |n: usize| {
        let entry = if m == 1 {
            n.to_string()
        } else {
            format!("f * {} + {n}", table.samples.len())
        };
        dialect
            .term
            .replace("{k}", &entry)
            .replace("{n}", &n.to_string())
    };
    let index = if m == 1 {
        out.push_str(&format!("// {}\n", dialect.orientation));
        "n"
    } else {
        out.push_str(&format!(
            "// {}\n",
            dialect.orientation.replace("K[n]", "K[i]")
        ));
        out.push_str(&format!(
            "// Frame f's sample n is entry i = f * {samples} + n of K and {offsets}. Draw the frame\n\
             // numbered `frame` (a counter, one per rendered frame) with f = frame % {frames}: accumulated\n\
             // over time, the {m} sets average to a finer sampling of the spectrum.\n",
            samples = dialect.samples,
            offsets = dialect.offsets,
            frames = dialect.frames,
        ));
        "i"
    };
    out.push_str(&format!(
        "// Per sample n, with the material's ior and Abbe number V:\n\
         //   ior_n  = ior + ((ior - 1) / V) * {offsets}[{index}]   (glTF: (ior - 1) / V = (ior - 1) * dispersion / 20)\n\
         //   s[n]   = background seen through the ray refracted with ior_n\n\
         //   colour = max({first} + ... + {last}, 0)\n",
        offsets = dialect.offsets,
        first = term(0),
        last = term(n - 1),
    ));
    out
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
