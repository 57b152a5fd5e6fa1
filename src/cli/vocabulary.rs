//! Every flag of the command line, described once: [`FLAGS`].
//!
//! The parser (`specgen --help` included), an options object's keys (the
//! playground's address, a JavaScript package), the playground's controls,
//! the fuzz targets' words and the flag tables of docs/cli.md are all read
//! from this table.

use super::values::{self, Value, named, names};
use crate::choice::choice;
use crate::colour::basis::Basis;
use crate::colour::observer::Cmf;
use crate::config::ReferenceLine;
use crate::emit::Format;
use crate::emit::buffer::Layout;
use crate::interleave::Pattern;
#[cfg(feature = "judge")]
use crate::judge::{Rectify, SceneSet, compare::Encoding, preview::SceneKind};
use crate::methods::MethodKind;
use crate::optics::dispersion::DispersionModel;
use crate::sampling::Mode;

/// Where a flag is read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Scope {
    /// `specgen` without a subcommand: the table.
    Table,
    /// An options object ([`options`](super::options)): the table's flags
    /// that describe the constants and how they are written, without a file
    /// to write or the catalogue to list.
    Options,
    /// `specgen eval`.
    Eval,
    /// `specgen plot`.
    Plot,
    /// `specgen preview`.
    Preview,
    /// The flags inside `specgen preview --compare '…'`.
    Compare,
    /// `specgen compare TRUTH APPROX`: two renders made anywhere.
    CompareImages,
}

/// What a flag is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Group {
    /// The settings that determine the numbers (every command takes them).
    Constants,
    /// How and where the table command writes them.
    Output,
    /// The scene, picture and report of `eval`, `plot` and `preview`.
    Judge,
}

impl Group {
    /// The name in the playground's description of its controls.
    pub fn name(self) -> &'static str {
        match self {
            Group::Constants => "constants",
            Group::Output => "output",
            Group::Judge => "judge",
        }
    }
}

/// What a flag's value is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// No value: present or not.
    Switch,
    /// An integer.
    Int,
    /// A number.
    Number,
    /// One of a list of names ([`Flag::choices`]).
    Choice,
    /// Free text with its own syntax (a list of numbers, a size, flags).
    Text,
    /// A file to write.
    File,
}

impl Kind {
    /// The name in the playground's description of its controls.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Switch => "switch",
            Kind::Int => "int",
            Kind::Number => "number",
            Kind::Choice => "choice",
            Kind::Text => "text",
            Kind::File => "file",
        }
    }
}

/// How [`TableRequest::args`](super::TableRequest::args) spells a flag given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Spelt {
    /// As it was given.
    AsGiven,
    /// As `--cmf` and the observer that won, where any observer flag was given.
    Observer,
    /// Not at all: an alias of an observer, which [`Spelt::Observer`] spells.
    ByObserver,
    /// By the catalogue's name of the material.
    Catalogued,
}

/// A flag one method reads and the other refuses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Only {
    /// The method that reads it.
    pub method: MethodKind,
    /// Why the other method does not.
    pub otherwise: &'static str,
}

/// One flag: everything the parser, `--help`, an options object, the
/// playground and the docs know of it.
#[derive(Debug, Clone, Copy)]
pub struct Flag {
    /// The long flag without its dashes (`n`, `colour-space`): also the key of
    /// an options object and of the playground's address.
    pub key: &'static str,
    /// The one-letter flag, if any.
    pub short: Option<char>,
    /// Another long name, listed in `--help`.
    pub alias: Option<&'static str>,
    /// What its value is.
    pub kind: Kind,
    /// The value's name in `--help` (`INT`, `NM`); empty for a switch.
    pub value_name: &'static str,
    /// The value it takes when not given; `None` where it has none or where
    /// it depends on other flags (the observer on the method, the basis on
    /// the working space).
    pub default: Option<&'static str>,
    /// A few words naming it on a control.
    pub label: &'static str,
    /// One or two sentences: `--help`'s text, a control's and the docs'.
    pub help: &'static str,
    /// What it is about.
    pub group: Group,
    /// Where it is read.
    pub scopes: &'static [Scope],
    /// The method it belongs to, if only one reads it.
    pub only: Option<Only>,
    /// Where docs/ explains it: a file and an anchor (`cli.md#choosing-a-mode`).
    pub doc: &'static str,
    /// How its value is read and the field of [`Args`](super::args::Args)
    /// it writes (none for the judge's own flags in a build without the
    /// judge, where nothing reads them).
    pub(super) parser: Option<Value>,
    /// How the canonical arguments of a table spell it.
    pub(super) spelt: Spelt,
    /// A flag it cannot be given with.
    pub(super) conflicts_with: Option<&'static str>,
    /// A flag it needs.
    pub(super) requires: Option<&'static str>,
}

impl Flag {
    /// `--key`.
    pub fn long(&self) -> String {
        format!("--{}", self.key)
    }

    /// The names a [`Kind::Choice`] takes, as `--help` and a control list them.
    pub fn choices(&self) -> Option<Vec<String>> {
        let names = self.parser?.names()?;
        Some(names.into_iter().map(String::from).collect())
    }

    /// Whether the method `method` reads it.
    pub fn applies_to(&self, method: MethodKind) -> bool {
        self.only.is_none_or(|only| only.method == method)
    }

    /// Whether it is read in `scope`.
    pub fn in_scope(&self, scope: Scope) -> bool {
        self.scopes.contains(&scope)
    }
}

/// Every scope: the constants' flags are read in each.
pub(super) const EVERY: &[Scope] = &[
    Scope::Table,
    Scope::Options,
    Scope::Eval,
    Scope::Plot,
    Scope::Preview,
    Scope::Compare,
];

/// The table's output flags that an options object takes too.
const TABLE_OUTPUT: &[Scope] = &[Scope::Table, Scope::Options];

/// What the rows below have unless they say otherwise.
const BASE: Flag = Flag {
    key: "",
    short: None,
    alias: None,
    kind: Kind::Switch,
    value_name: "",
    default: None,
    label: "",
    help: "",
    group: Group::Constants,
    scopes: EVERY,
    only: None,
    doc: "cli.md#generation-flags",
    parser: None,
    spelt: Spelt::AsGiven,
    conflicts_with: None,
    requires: None,
};

const DIAGONAL_PLACEMENT: Option<Only> = Some(Only {
    method: MethodKind::Diagonal,
    otherwise: "the spectral method places its own bins over 380-780 nm",
});

/// Every flag, in the order `--help` lists them: the constants' flags, then
/// the table's, then each subcommand's own.
pub static FLAGS: &[Flag] = &[
    Flag {
        key: "n",
        short: Some('n'),
        alias: Some("samples"),
        kind: Kind::Int,
        value_name: "INT",
        default: Some("4"),
        label: "N",
        help: "Number of wavelength samples N (an integer from 3 to 1024; fraunhofer takes 3 or 4).",
        parser: Some(Value::checked(|a, s| {
            values::count(s).map(|v| a.samples = v)
        })),
        ..BASE
    },
    Flag {
        key: "mode",
        short: Some('m'),
        kind: Kind::Choice,
        value_name: "MODE",
        default: Some("fraunhofer"),
        label: "Mode",
        help: "Sample placement: fraunhofer, gaussian or linear (see \"Choosing a mode\" in \
               --help).",
        only: DIAGONAL_PLACEMENT,
        doc: "cli.md#choosing-a-mode",
        parser: Some(Value::Names {
            names: names::<Mode>,
            set: |a, s| a.mode = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "min",
        short: Some('s'),
        kind: Kind::Number,
        value_name: "NM",
        default: Some("420"),
        label: "Shortest (nm)",
        help: "Shortest wavelength in nm (gaussian and linear).",
        only: DIAGONAL_PLACEMENT,
        doc: "cli.md#choosing-a-mode",
        parser: Some(Value::checked(|a, s| {
            values::wavelength(s).map(|v| a.min_nm = v)
        })),
        ..BASE
    },
    Flag {
        key: "max",
        short: Some('e'),
        kind: Kind::Number,
        value_name: "NM",
        default: Some("680"),
        label: "Longest (nm)",
        help: "Longest wavelength in nm (gaussian and linear).",
        only: DIAGONAL_PLACEMENT,
        doc: "cli.md#choosing-a-mode",
        parser: Some(Value::checked(|a, s| {
            values::wavelength(s).map(|v| a.max_nm = v)
        })),
        ..BASE
    },
    Flag {
        key: "dispersion",
        short: Some('p'),
        kind: Kind::Choice,
        value_name: "MODEL",
        default: Some("cauchy"),
        label: "IOR model",
        help: "IOR offset model: cauchy (n = A + B/λ², closest to real glass) or linear \
               (n = A + Bλ).",
        parser: Some(Value::Names {
            names: names::<DispersionModel>,
            set: |a, s| a.dispersion = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "cmf",
        kind: Kind::Choice,
        value_name: "NAME",
        label: "Observer",
        help: "Colour matching functions: wyman (the analytic fit of CIE 1931; the default for \
               --method diagonal, as the reference tool), cie1931-5nm (the CIE 1931 2° table at \
               5 nm, 380-780 nm), or the CIE's 1 nm tables cie1931 (the default for --method \
               spectral: sRGB and the evaluation are defined on it), cie1964 (10°), cie2015-2 \
               and cie2015-10 (CIE 170-2 cone-fundamental observers).",
        parser: Some(Value::Names {
            names: names::<Cmf>,
            set: |a, s| a.cmf = Some(named(s)),
        }),
        spelt: Spelt::Observer,
        ..BASE
    },
    Flag {
        key: "lut",
        short: Some('l'),
        label: "CIE 1931 at 5 nm",
        help: "Same as --cmf cie1931-5nm: the tabulated CIE 1931 observer (range must lie within \
               380-780 nm).",
        parser: Some(Value::Switch(|a| a.cmf = Some(Cmf::Cie1931Table5nm))),
        spelt: Spelt::ByObserver,
        ..BASE
    },
    Flag {
        key: "analytic",
        short: Some('a'),
        label: "Wyman fit",
        help: "Same as --cmf wyman: the analytic fit (default). The last of --lut, --analytic and \
               --cmf wins.",
        parser: Some(Value::Switch(|a| a.cmf = Some(Cmf::Wyman))),
        spelt: Spelt::ByObserver,
        ..BASE
    },
    Flag {
        key: "method",
        kind: Kind::Choice,
        value_name: "METHOD",
        default: Some("diagonal"),
        label: "Method",
        help: "How the matrices are built: diagonal (the specification's, as the reference tool \
               does) or spectral (bins that partition 380-780 nm, each integrating the \
               observer's response to an sRGB-upsampled spectrum: converges to a spectral \
               render as N grows). --mode, --min, --max and --no-correct belong to the diagonal \
               method, --basis and --frames to the spectral method; the other method refuses \
               them.",
        doc: "spectral.md",
        parser: Some(Value::Names {
            names: names::<MethodKind>,
            set: |a, s| a.method = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "material",
        kind: Kind::Choice,
        value_name: "NAME",
        label: "Material",
        help: "Take the offsets from a catalogued material's measured dispersion instead of \
               --dispersion (case-insensitive; see --list-materials).",
        doc: "cli.md#reference-lines-and-materials",
        parser: Some(Value::Checked {
            set: |a, s| values::material(s).map(|m| a.material = Some(m)),
            names: values::CATALOGUE,
        }),
        spelt: Spelt::Catalogued,
        ..BASE
    },
    Flag {
        key: "basis",
        kind: Kind::Choice,
        value_name: "BASIS",
        label: "Basis",
        help: "Spectral-upsampling basis of the spectral method: mallett2019 (Mallett & Yuksel \
               2019, smooth and within [0, 1]; built for sRGB and converted into other spaces), \
               fitted (least squares on the training reflectances; about as accurate, less \
               physical) or gamut (three smooth bands fitted to the working space's primaries). \
               Default: the most accurate in the space (see docs/colour-spaces.md).",
        only: Some(Only {
            method: MethodKind::Spectral,
            otherwise: "the diagonal method reads no colour as a spectrum",
        }),
        doc: "spectral.md#the-spectral-method---method-spectral",
        parser: Some(Value::Names {
            names: names::<Basis>,
            set: |a, s| a.basis = Some(named(s)),
        }),
        ..BASE
    },
    Flag {
        key: "colour-space",
        kind: Kind::Choice,
        value_name: "NAME",
        default: Some("srgb"),
        label: "Colour space",
        help: "The linear working colour space the matrices act on: srgb (alias rec709), \
               display-p3 (alias p3-d65), rec2020, acescg (alias ap1) or aces2065-1. The ACES \
               spaces take D65 content through a Bradford adaptation. See \
               docs/colour-spaces.md for which engine renders in which.",
        doc: "colour-spaces.md#picking-the-flag",
        parser: Some(Value::Checked {
            set: |a, s| values::colour_space(s).map(|v| a.colour_space = v),
            names: Some(values::space_list),
        }),
        conflicts_with: Some("primaries"),
        ..BASE
    },
    Flag {
        key: "primaries",
        kind: Kind::Text,
        value_name: "xr,yr,xg,yg,xb,yb",
        label: "Primaries",
        help: "A custom working space instead of --colour-space: the red, green and blue \
               primaries as CIE 1931 xy chromaticities, xr,yr,xg,yg,xb,yb.",
        doc: "colour-spaces.md#picking-the-flag",
        parser: Some(Value::checked(|a, s| {
            values::primaries(s).map(|v| a.primaries = Some(v))
        })),
        ..BASE
    },
    Flag {
        key: "white",
        kind: Kind::Text,
        value_name: "x,y",
        label: "White point",
        help: "The white point of --primaries, x,y (default D65, 0.3127,0.3290); a white other \
               than D65 takes D65 content through a Bradford adaptation.",
        doc: "colour-spaces.md#picking-the-flag",
        parser: Some(Value::checked(|a, s| {
            values::white(s).map(|v| a.white = Some(v))
        })),
        requires: Some("primaries"),
        ..BASE
    },
    Flag {
        key: "frames",
        kind: Kind::Int,
        value_name: "M",
        default: Some("1"),
        label: "Frames",
        help: "Number of per-frame sample sets M of the spectral method, for temporal \
               accumulation (1 to 1024). Index the arrays with frame % M to box-average the frames, \
               or per pixel under an engine's TAA (the JSON output's interleave tile).",
        only: Some(Only {
            method: MethodKind::Spectral,
            otherwise: "the diagonal method's error is a bias that per-frame jitter does not \
                        average away",
        }),
        doc: "spectral.md#temporal-sample-sets---frames-m",
        parser: Some(Value::checked(|a, s| {
            values::frames(s).map(|v| a.frames = v)
        })),
        ..BASE
    },
    Flag {
        key: "no-correct",
        short: Some('c'),
        label: "Raw weights",
        help: "Keep the diagonal method's raw weights instead of normalising Σ K_n to the \
               identity.",
        only: Some(Only {
            method: MethodKind::Diagonal,
            otherwise: "the spectral method's matrices always sum to the identity",
        }),
        parser: Some(Value::Switch(|a| a.correct = false)),
        ..BASE
    },
    Flag {
        key: "reference-line",
        kind: Kind::Choice,
        value_name: "LINE",
        default: Some("D"),
        label: "Reference line",
        help: "Reference lines for the base IOR and Abbe number: D (sodium 589.3 nm with F \
               486.1, C 656.3; the reference tool's) or d (helium 587.56 nm with F 486.13, C \
               656.27; glTF KHR_materials_dispersion's).",
        doc: "cli.md#reference-lines-and-materials",
        parser: Some(Value::Names {
            names: names::<ReferenceLine>,
            set: |a, s| a.reference_line = named(s),
        }),
        ..BASE
    },
    // The table's own.
    Flag {
        key: "list-materials",
        label: "List the materials",
        help: "List the catalogued materials (for --material) with their n_d, V_d and sources, \
               then exit.",
        group: Group::Output,
        scopes: &[Scope::Table],
        doc: "cli.md#reference-lines-and-materials",
        parser: Some(Value::Switch(|a| a.list_materials = true)),
        ..BASE
    },
    Flag {
        key: "format",
        short: Some('f'),
        kind: Kind::Choice,
        value_name: "FORMAT",
        default: Some("text"),
        label: "Format",
        help: "Output format: text (rows, human-readable), glsl or cpp (constants to paste, \
               matrices listed by columns as GLSL's mat3 constructor takes them), json (every \
               setting and full-precision numbers, for tools), wgsl, hlsl (matrices by rows, \
               apply with mul(K[n], s)), msl (Metal) or rust (K[n][row][column]): f32 constants \
               to paste, with the sample wavelengths and usage in comments.",
        group: Group::Output,
        scopes: TABLE_OUTPUT,
        doc: "shaders.md",
        parser: Some(Value::Names {
            names: names::<Format>,
            set: |a, s| a.format = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "output",
        short: Some('o'),
        kind: Kind::File,
        value_name: "FILE",
        label: "Output file",
        help: "Write the output to FILE instead of standard output (atomically: the file is \
               replaced only once everything succeeded).",
        group: Group::Output,
        scopes: &[Scope::Table],
        doc: "cli.md#output--o",
        parser: Some(Value::File(|a, path| a.output = Some(path))),
        ..BASE
    },
    Flag {
        key: "debug",
        short: Some('d'),
        label: "Sums",
        help: "Also print Σ W_n and Σ K_n before the constants (as comments in glsl/cpp; json \
               always carries both).",
        group: Group::Output,
        scopes: TABLE_OUTPUT,
        doc: "shaders.md",
        parser: Some(Value::Switch(|a| a.debug = true)),
        ..BASE
    },
    Flag {
        key: "snippet",
        label: "Helper functions",
        help: "Also write helper functions beside the constants (glsl, wgsl, hlsl, msl, rust, \
               cpp): the IOR of sample n from a base IOR and an Abbe number or glTF's \
               dispersion, and the combination of the N fetched samples, clamped at 0.",
        group: Group::Output,
        scopes: TABLE_OUTPUT,
        doc: "shaders.md#helper-functions---snippet",
        parser: Some(Value::Switch(|a| a.snippet = true)),
        ..BASE
    },
    Flag {
        key: "layout",
        kind: Kind::Choice,
        value_name: "LAYOUT",
        default: Some("auto"),
        label: "Shader layout",
        help: "How glsl, wgsl and hlsl hold the table: constants (arrays in the code), buffer \
               (the code reads a storage buffer, a texture in glsl, filled from --data) or auto: \
               constants up to the largest table the strictest compiler takes (wgsl 1365 \
               matrices, Tint; glsl 1820, ANGLE; N x frames), the buffer form past it.",
        group: Group::Output,
        scopes: &[Scope::Table],
        doc: "shaders.md#the-buffer-form---layout-buffer",
        parser: Some(Value::Names {
            names: names::<Layout>,
            set: |a, s| a.layout = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "data",
        kind: Kind::File,
        value_name: "FILE",
        label: "Data file",
        help: "Write the numbers of the buffer form to FILE: little-endian f32, each K_n as three \
               columns padded to 16 bytes, then the offsets (see docs/shaders.md; atomically, \
               with --output).",
        group: Group::Output,
        scopes: &[Scope::Table],
        doc: "shaders.md#the-buffer-form---layout-buffer",
        parser: Some(Value::File(|a, path| a.data = Some(path))),
        ..BASE
    },
    // specgen eval.
    Flag {
        key: "format",
        short: Some('f'),
        kind: Kind::Choice,
        value_name: "FORMAT",
        default: Some("text"),
        label: "Report format",
        help: "Report format: text (a table) or json.",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#specgen-eval",
        parser: Some(Value::Names {
            names: names::<ReportFormat>,
            set: |a, s| a.report = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "medium",
        kind: Kind::Choice,
        value_name: "NAME",
        default: Some("N-BK7"),
        label: "Medium",
        help: "The medium the scene is seen through (a catalogued material).",
        group: Group::Judge,
        scopes: &[Scope::Eval, Scope::Preview],
        doc: "eval.md#the-judging-scene",
        parser: Some(Value::Checked {
            set: |a, s| values::material(s).map(|m| a.medium = m),
            names: values::CATALOGUE,
        }),
        ..BASE
    },
    Flag {
        key: "scene",
        kind: Kind::Choice,
        value_name: "SET",
        default: Some("judging"),
        label: "Spectra",
        help: "Which spectra the scene shows: judging (Ohta's ColorChecker and Luo's memory \
               colours, held out from fitting), training (CIE 224 CES and CIE 13.3 TCS, what \
               the spectral method's placement was fitted on) or wide-gamut (Gaussian LEDs and \
               laser lines clipped into Rec.2020, mostly outside sRGB; held out from fitting).",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#the-judging-scene",
        #[cfg(feature = "judge")]
        parser: Some(Value::Names {
            names: names::<SceneSet>,
            set: |a, s| a.scene = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "patch",
        kind: Kind::Int,
        value_name: "PX",
        default: Some("32"),
        label: "Patch width (px)",
        help: "Width of each patch of the scene in pixels (4 to 4096).",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#the-judging-scene",
        parser: Some(Value::checked(|a, s| {
            values::patch(s).map(|v| a.patch_px = v)
        })),
        ..BASE
    },
    Flag {
        key: "phase",
        kind: Kind::Number,
        value_name: "FRACTION",
        default: Some("0.5"),
        label: "Phase",
        help: "Where in each pixel the scene is sampled, a fraction from 0 up to (not \
               including) 1 (0.5: the pixel centre, as the benchmark defines it); other values \
               show how much a score owes to where edges fall between pixel centres.",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#the-judging-scene",
        parser: Some(Value::checked(|a, s| values::phase(s).map(|v| a.phase = v))),
        ..BASE
    },
    Flag {
        key: "taa",
        label: "Engine TAA",
        help: "Also judge the table through an engine's temporal anti-aliasing: an exponential \
               history rectified against each frame's 3x3 neighbourhood on the scene made 2-D, \
               run 256 frames to settle and scored over one period of the sets, beside the box \
               average and the single table of the same N through the same model.",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#an-engines-taa---taa",
        parser: Some(Value::Switch(|a| a.taa = true)),
        ..BASE
    },
    Flag {
        key: "alpha",
        kind: Kind::Number,
        value_name: "WEIGHT",
        default: Some("0.1"),
        label: "TAA weight α",
        help: "Weight of the current frame in the history of --taa, above 0 and at most 1 \
               (Filament's default is about 0.1).",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#an-engines-taa---taa",
        parser: Some(Value::checked(|a, s| values::alpha(s).map(|v| a.alpha = v))),
        requires: Some("taa"),
        ..BASE
    },
    Flag {
        key: "rectify",
        kind: Kind::Choice,
        value_name: "HOW",
        default: Some("variance"),
        label: "TAA rectification",
        help: "How --taa rectifies the history against the current frame's 3x3 \
               neighbourhood: none (a plain moving average), clamp (to the neighbourhood's \
               minimum and maximum in YCoCg) or variance (clipped toward the mean into mean ± \
               gamma standard deviations in YCoCg).",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#an-engines-taa---taa",
        #[cfg(feature = "judge")]
        parser: Some(Value::Names {
            names: names::<Rectify>,
            set: |a, s| a.rectify = named(s),
        }),
        requires: Some("taa"),
        ..BASE
    },
    Flag {
        key: "gamma",
        kind: Kind::Number,
        value_name: "SIGMAS",
        default: Some("1"),
        label: "TAA variance box γ",
        help: "Half-width of the variance box of --rectify variance in standard deviations, \
               0.25 to 8.",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#an-engines-taa---taa",
        parser: Some(Value::checked(|a, s| values::gamma(s).map(|v| a.gamma = v))),
        requires: Some("taa"),
        ..BASE
    },
    Flag {
        key: "jitter",
        label: "TAA jitter",
        help: "Sample the scene of --taa at the 16 sub-pixel positions of the Halton(2, 3) \
               sequence, one a frame, and score against the truth averaged over them.",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#an-engines-taa---taa",
        requires: Some("taa"),
        parser: Some(Value::Switch(|a| a.jitter = true)),
        ..BASE
    },
    Flag {
        key: "ior-jitter",
        kind: Kind::Number,
        value_name: "SPREAD",
        default: Some("0"),
        label: "TAA IOR jitter",
        help: "Move every sample's IOR offset of --taa, per pixel and frame, by (IGN - 1/2) \
               times this many n_F - n_C (0 to 2; 0: none). The baseline column is always \
               the single table with Filament's 0.35.",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#an-engines-taa---taa",
        parser: Some(Value::checked(|a, s| {
            values::ior_jitter(s).map(|v| a.ior_jitter = v)
        })),
        requires: Some("taa"),
        ..BASE
    },
    Flag {
        key: "interleave",
        kind: Kind::Choice,
        value_name: "TILE",
        default: Some("lattice"),
        label: "Set per pixel",
        help: "Which set each pixel of --taa shows, (frame + tile[y][x]) mod M: screen (the \
               whole screen switches together), lattice ((x + 6y) mod M, the tile the output \
               carries), bayer (the 8x8 ordered dither), ign (interleaved gradient noise) or \
               r2 (Roberts's R2 lattice).",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "eval.md#an-engines-taa---taa",
        parser: Some(Value::Names {
            names: names::<Pattern>,
            set: |a, s| a.interleave = named(s),
        }),
        requires: Some("taa"),
        ..BASE
    },
    Flag {
        key: "output",
        short: Some('o'),
        kind: Kind::File,
        value_name: "FILE",
        label: "Report file",
        help: "Write the report to FILE instead of standard output.",
        group: Group::Judge,
        scopes: &[Scope::Eval],
        doc: "cli.md#output--o",
        parser: Some(Value::File(|a, path| a.output = Some(path))),
        ..BASE
    },
    // specgen plot.
    Flag {
        key: "output",
        short: Some('o'),
        kind: Kind::File,
        value_name: "FILE",
        label: "Figure file",
        help: "Write the figure to FILE, a .png or .svg (atomically; required).",
        group: Group::Judge,
        scopes: &[Scope::Plot],
        doc: "eval.md#pictures-specgen-plot-and-specgen-preview",
        parser: Some(Value::File(|a, path| a.output = Some(path))),
        ..BASE
    },
    Flag {
        key: "size",
        kind: Kind::Text,
        value_name: "WxH",
        default: Some("1600x1200"),
        label: "Figure size",
        help: "Figure size in pixels, WIDTHxHEIGHT (each 64 to 8192).",
        group: Group::Judge,
        scopes: &[Scope::Plot],
        doc: "eval.md#pictures-specgen-plot-and-specgen-preview",
        #[cfg(feature = "judge")]
        parser: Some(Value::checked(|a, s| {
            values::plot_size(s).map(|v| a.plot_size = v)
        })),
        ..BASE
    },
    // specgen preview.
    Flag {
        key: "output",
        short: Some('o'),
        kind: Kind::File,
        value_name: "FILE",
        label: "Picture file",
        help: "Write the picture to FILE, a .png (atomically; required).",
        group: Group::Judge,
        scopes: &[Scope::Preview],
        doc: "eval.md#pictures-specgen-plot-and-specgen-preview",
        parser: Some(Value::File(|a, path| a.output = Some(path))),
        ..BASE
    },
    Flag {
        key: "spread",
        kind: Kind::Number,
        value_name: "PX",
        default: Some("32"),
        label: "F-C spread (px)",
        help: "F-C spread in pixels, 0 to 4096: how far apart the F and C lines land. The glass \
               scene grows it from 0 at the left edge to this at the right; the eval scene uses \
               it throughout.",
        group: Group::Judge,
        scopes: &[Scope::Preview],
        doc: "eval.md#pictures-specgen-plot-and-specgen-preview",
        #[cfg(feature = "judge")]
        parser: Some(Value::checked(|a, s| {
            values::spread(s).map(|v| a.spread_px = v)
        })),
        ..BASE
    },
    Flag {
        key: "size",
        kind: Kind::Text,
        value_name: "WxH",
        label: "Panel size",
        help: "Size of each panel in pixels, WIDTHxHEIGHT (each 16 to 8192; default 1920x1080). \
               The eval scene is one pixel per column of its strip, so it takes only the height \
               (default 64).",
        group: Group::Judge,
        scopes: &[Scope::Preview],
        doc: "eval.md#pictures-specgen-plot-and-specgen-preview",
        #[cfg(feature = "judge")]
        parser: Some(Value::checked(|a, s| {
            values::preview_size(s).map(|v| a.preview_size = Some(v))
        })),
        ..BASE
    },
    Flag {
        key: "scene",
        kind: Kind::Choice,
        value_name: "NAME",
        default: Some("glass"),
        label: "Scene",
        help: "What the scene shows: glass (measured reflectances, white bars on black and a \
               checkerboard) or eval (exactly the strip specgen eval scores).",
        group: Group::Judge,
        scopes: &[Scope::Preview],
        doc: "eval.md#pictures-specgen-plot-and-specgen-preview",
        #[cfg(feature = "judge")]
        parser: Some(Value::Names {
            names: names::<SceneKind>,
            set: |a, s| a.preview_scene = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "compare",
        kind: Kind::Text,
        value_name: "FLAGS",
        label: "Compare with",
        help: "Also render a second configuration, given as generation flags in one \
               argument (e.g. --compare '-n 8 --method spectral'), with its own ΔE panel.",
        group: Group::Judge,
        scopes: &[Scope::Preview],
        doc: "eval.md#pictures-specgen-plot-and-specgen-preview",
        parser: Some(Value::Text(|a, s| a.compare = Some(s.to_string()))),
        ..BASE
    },
    // specgen compare.
    Flag {
        key: "mask",
        kind: Kind::Text,
        value_name: "FILE",
        label: "Mask",
        help: "Count only the pixels where FILE (OpenEXR, PFM or PNG, the images' size) is \
               non-zero in R, G or B. Without it, the pixels whose alpha is above 0 in every \
               image that has alpha count (every pixel where neither has).",
        group: Group::Judge,
        scopes: &[Scope::CompareImages],
        doc: COMPARING,
        parser: Some(Value::File(|a, path| a.mask = Some(path))),
        ..BASE
    },
    Flag {
        key: "encoding",
        kind: Kind::Choice,
        value_name: "ENCODING",
        default: Some("srgb"),
        label: "PNG encoding",
        help: "How a PNG's codes become linear values: srgb (the sRGB curve undone, as an \
               engine's 8-bit screenshot is stored) or linear (code / 255 or / 65535). OpenEXR \
               and PFM are linear already; alpha is always linear.",
        group: Group::Judge,
        scopes: &[Scope::CompareImages],
        doc: COMPARING,
        #[cfg(feature = "judge")]
        parser: Some(Value::Names {
            names: names::<Encoding>,
            set: |a, s| a.encoding = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "colour-space",
        kind: Kind::Choice,
        value_name: "NAME",
        default: Some("srgb"),
        label: "Images' colour space",
        help: "The linear working space both images' RGB is in, named as for the tables: srgb \
               (alias rec709), display-p3, rec2020, acescg or aces2065-1. Each pixel goes to \
               XYZ by its matrix, then to CIELAB against D65, as eval reads a table's colours.",
        group: Group::Judge,
        scopes: &[Scope::CompareImages],
        doc: COMPARING,
        parser: Some(Value::Checked {
            set: |a, s| values::named_colour_space(s).map(|v| a.images_space = v),
            names: Some(values::space_list),
        }),
        ..BASE
    },
    Flag {
        key: "format",
        short: Some('f'),
        kind: Kind::Choice,
        value_name: "FORMAT",
        default: Some("text"),
        label: "Report format",
        help: "Report format: text (two lines) or json (every figure at full precision).",
        group: Group::Judge,
        scopes: &[Scope::CompareImages],
        doc: COMPARING,
        parser: Some(Value::Names {
            names: names::<ReportFormat>,
            set: |a, s| a.report = named(s),
        }),
        ..BASE
    },
    Flag {
        key: "output",
        short: Some('o'),
        kind: Kind::File,
        value_name: "FILE",
        label: "Heat-map file",
        help: "Also write the ΔE heat map to FILE, a .png: preview's colours under a caption \
               with the scores and the scale, grey where a pixel is not counted (atomically; \
               the scores still go to standard output).",
        group: Group::Judge,
        scopes: &[Scope::CompareImages],
        doc: COMPARING,
        parser: Some(Value::File(|a, path| a.output = Some(path))),
        ..BASE
    },
];

/// Where docs/cli.md explains `specgen compare`.
const COMPARING: &str = "cli.md#comparing-two-renders-specgen-compare";

choice! {
    /// How `eval` writes its report.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum ReportFormat {
        /// A table for people.
        Text = "text",
        /// One JSON object with the configuration and every figure.
        Json = "json",
    }
}

/// The flags read in `scope`, in `--help` order.
pub fn flags(scope: Scope) -> impl Iterator<Item = &'static Flag> {
    FLAGS.iter().filter(move |f| f.in_scope(scope))
}

/// The flag of `scope` named `key` (its long name or alias, without dashes).
pub fn flag(scope: Scope, key: &str) -> Option<&'static Flag> {
    flags(scope).find(|f| f.key == key || f.alias == Some(key))
}
