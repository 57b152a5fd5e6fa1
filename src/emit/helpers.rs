//! The `--snippet` helpers, written once for every language and both forms
//! (constants in the code, or the buffer form): the index of refraction of
//! sample n from the Abbe number and from glTF's `dispersion`, the combination
//! Σ K_n s[n] clamped at 0 and, with several frames, the per-pixel set. Each
//! language's [`Helpers`] spells the types, names and statements; the order of
//! the functions, their comments, parameters and formulas are stated here.

use std::io::{self, Write};

/// The comment above the Abbe-number IOR helper.
const IOR_COMMENT: &str =
    "// Index of refraction of sample n, from the base IOR and the Abbe number V.\n";
/// The comment above the glTF IOR helper.
const IOR_GLTF_COMMENT: &str = "// The same from glTF KHR_materials_dispersion's `dispersion` (= 20 / V; \
     exact with --reference-line d).\n";
/// The comment above the combination helper.
const COMBINE_COMMENT: &str =
    "// The colour: the sum of K_n applied to sample n's fetched background s[n], clamped at 0.\n";

/// How one language spells the helpers in one form.
pub(super) struct Helpers {
    /// Lines before the helpers (C++ names the headers they need).
    pub preface: &'static str,
    /// A function's opening line up to and including `{`, given its return
    /// type, name and parameter list.
    pub function: fn(&str, &str, &str) -> String,
    /// One parameter, given its type and name.
    pub parameter: fn(&str, &str) -> String,
    /// The names of the Abbe-number IOR helper, the glTF one and the combination.
    pub names: [&'static str; 3],
    /// The IOR helpers' parameter names: the base IOR, the Abbe number and
    /// glTF's `dispersion`.
    pub ior_parameters: [&'static str; 3],
    /// The type of an IOR.
    pub scalar: &'static str,
    /// The type of the frame counter and of a sample's index.
    pub index: &'static str,
    /// What follows a floating-point literal (`f` in Metal).
    pub float_suffix: &'static str,
    /// A function's last statement, returning the expression.
    pub result: fn(&str) -> String,
    /// Entry `i` of the offsets, given `i`.
    pub offset: fn(&str) -> String,
    /// The names of the counts of frames and of samples.
    pub counts: (&'static str, &'static str),
    /// The combination's return type.
    pub colour: &'static str,
    /// The combination's parameter holding the N fetched colours, given N.
    pub seen: fn(usize) -> String,
    /// A comment line between the combination's comment and its opening line.
    pub combine_note: &'static str,
    /// The combination's body.
    pub combine: Combine,
    /// The per-pixel set tile and its helper.
    pub set: &'static SetSpelling,
}

/// How the combination's body is written.
pub(super) enum Combine {
    /// Every term written out, as the matrices of one frame may be separate
    /// constants and some compilers unroll nothing: with several frames `k`,
    /// the frame's first entry, is declared first.
    Unrolled {
        /// The declaration of `k` up to its value, e.g. `int k = `.
        first: &'static str,
        /// The declaration of `c` up to its value, e.g. `vec3 c = `.
        declare: &'static str,
        /// Sample i's matrix, given whether there are several frames and i.
        matrix: fn(bool, usize) -> String,
        /// A term, given the matrix and the sample's index.
        term: fn(&str, usize) -> String,
        /// The clamped result, e.g. `max(c, vec3(0.0))`.
        clamp: &'static str,
    },
    /// A loop in the language's own idiom: the lines after the opening line,
    /// the closing brace included, given N and whether there are several frames.
    Loop(fn(usize, bool) -> String),
}

/// The first entry of the frame drawn: `(frame % M) * N`, or `zero` for one frame.
pub(super) fn first_entry(helpers: &Helpers, framed: bool, zero: &str) -> String {
    let (frames, samples) = helpers.counts;
    if framed {
        format!("(frame % {frames}) * {samples}")
    } else {
        zero.to_string()
    }
}

/// Entry `i` of K when the frame's first entry is `k` (with several frames),
/// integer literals carrying `suffix`; `i` itself for one frame.
pub(super) fn combine_entry(framed: bool, i: usize, suffix: &str) -> String {
    match (framed, i) {
        (false, _) => i.to_string(),
        (true, 0) => "k".to_string(),
        (true, _) => format!("k + {i}{suffix}"),
    }
}

/// The helpers for `frames` frames of `samples` samples each. With several
/// frames every helper takes the frame counter first and reads frame
/// `frame % M`'s entries, and the per-pixel set helper follows.
pub(super) fn write(
    out: &mut dyn Write,
    samples: usize,
    frames: usize,
    helpers: &Helpers,
) -> io::Result<()> {
    let framed = frames > 1;
    let frame = if framed {
        (helpers.parameter)(helpers.index, "frame") + ", "
    } else {
        String::new()
    };
    out.write_all(helpers.preface.as_bytes())?;
    write_ior(out, framed, &frame, helpers)?;
    writeln!(
        out,
        "{COMBINE_COMMENT}{}{}",
        helpers.combine_note,
        (helpers.function)(
            helpers.colour,
            helpers.names[2],
            &format!("{frame}{}", (helpers.seen)(samples))
        ),
    )?;
    write_combine_body(out, samples, framed, helpers)?;
    out.write_all(set_helper(frames, helpers.set).as_bytes())
}

/// The two IOR helpers: ior + (ior − 1)/V · offset, and the same with
/// (ior − 1)/V = (ior − 1) · dispersion / 20. `frame` is the frame parameter
/// with its separator, or nothing.
fn write_ior(out: &mut dyn Write, framed: bool, frame: &str, helpers: &Helpers) -> io::Result<()> {
    let n = (helpers.parameter)(helpers.index, "n");
    let index = if framed {
        first_entry(helpers, true, "") + " + n"
    } else {
        "n".to_string()
    };
    let read = (helpers.offset)(&index);
    let [base, abbe, dispersion] = helpers.ior_parameters;
    let scalar = |name| (helpers.parameter)(helpers.scalar, name);
    let one = format!("1.0{}", helpers.float_suffix);
    let twenty = format!("20.0{}", helpers.float_suffix);
    let function = |name, second| {
        (helpers.function)(
            helpers.scalar,
            name,
            &format!("{}, {}, {frame}{n}", scalar(base), scalar(second)),
        )
    };
    write!(
        out,
        "{IOR_COMMENT}{}\n    {}\n}}\n",
        function(helpers.names[0], abbe),
        (helpers.result)(&format!("{base} + ({base} - {one}) / {abbe} * {read}")),
    )?;
    write!(
        out,
        "{IOR_GLTF_COMMENT}{}\n    {}\n}}\n",
        function(helpers.names[1], dispersion),
        (helpers.result)(&format!(
            "{base} + ({base} - {one}) * ({dispersion} / {twenty}) * {read}"
        )),
    )
}

/// The combination's body after its opening line, through its closing brace.
fn write_combine_body(
    out: &mut dyn Write,
    samples: usize,
    framed: bool,
    helpers: &Helpers,
) -> io::Result<()> {
    match helpers.combine {
        Combine::Unrolled {
            first,
            declare,
            matrix,
            term,
            clamp,
        } => {
            if framed {
                writeln!(out, "    {first}{};", first_entry(helpers, true, ""))?;
            }
            writeln!(out, "    {declare}{};", term(&matrix(framed, 0), 0))?;
            for i in 1..samples {
                writeln!(out, "    c += {};", term(&matrix(framed, i), i))?;
            }
            writeln!(out, "    return {clamp};\n}}")
        }
        Combine::Loop(body) => out.write_all(body(samples, framed).as_bytes()),
    }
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
