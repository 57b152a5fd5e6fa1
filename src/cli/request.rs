//! What a command line or an options object asks for of the table: the
//! configuration, resolved once, the format and the layout. It reads what
//! was given through [`Matches`], which the options parser's result and (with
//! the feature `command-line`) clap's matches both provide.

use super::describe;
use super::values::{self, named};
use super::vocabulary::{Kind, Scope, flags};
use crate::Choice;
use crate::colour::basis::Basis;
use crate::colour::observer::Cmf;
use crate::colour::working_space::{ColourSpace, D65_XY, Primaries};
use crate::config::Config;
use crate::emit::EmitOptions;
use crate::emit::Format;
use crate::emit::buffer::{Layout, constant_limit, has_buffer_form};
use crate::methods::{Diagonal, Method, MethodKind, Spectral};
use crate::sampling::WavelengthRange;
use std::path::PathBuf;

/// The flags a parser read, as the requests read them. Every value was
/// admitted by its flag's [`Value`](super::values::Value).
pub(super) trait Matches {
    /// The last value given for `key`, else its default; `None` for a
    /// switch, and for a flag that has neither or is not of the scope.
    fn raw(&self, key: &str) -> Option<String>;
    /// Whether `key` was given (not left to its default).
    fn given(&self, key: &str) -> bool;
    /// Where `key` was last given among the arguments (`None`: not given).
    fn position(&self, key: &str) -> Option<usize>;
    /// The path a file flag was given, where the scope has the flag.
    fn file(&self, key: &str) -> Option<PathBuf>;
}

/// The value of a flag that has a default, read by `read` (its parser's own).
pub(super) fn value<T>(m: &impl Matches, key: &str, read: fn(&str) -> Result<T, String>) -> T {
    optional(m, key, read).unwrap_or_else(|| panic!("--{key} has a default value"))
}

/// The value of a flag, if given or defaulted.
pub(super) fn optional<T>(
    m: &impl Matches,
    key: &str,
    read: fn(&str) -> Result<T, String>,
) -> Option<T> {
    let raw = m.raw(key)?;
    Some(read(&raw).unwrap_or_else(|e| panic!("--{key} admitted '{raw}': {e}")))
}

/// The value of a flag that names one of `T` and has a default.
pub(super) fn choice<T: Choice>(m: &impl Matches, key: &str) -> T {
    optional_choice(m, key).unwrap_or_else(|| panic!("--{key} has a default value"))
}

/// The value of a flag that names one of `T`, if given or defaulted.
pub(super) fn optional_choice<T: Choice>(m: &impl Matches, key: &str) -> Option<T> {
    m.raw(key).map(|raw| named(&raw))
}

/// Whether a switch is on.
pub(super) fn switch(m: &impl Matches, key: &str) -> bool {
    m.given(key)
}

/// The table of one configuration, written in one format.
#[derive(Debug, Clone, PartialEq)]
pub struct TableRequest {
    /// The configuration (not yet validated: [`crate::generate_frames`] does).
    pub config: Config,
    /// The output format.
    pub format: Format,
    /// `--debug`, `--snippet` and the layout, resolved for the table's size
    /// and format: [`Layout::Constants`] or [`Layout::Buffer`], never
    /// [`Layout::Auto`].
    pub options: EmitOptions,
    /// Where to write it (`None`: standard output).
    pub output: Option<PathBuf>,
    /// Where the buffer form's numbers go ([`crate::emit::buffer::data`]);
    /// given exactly when the layout is [`Layout::Buffer`] (the binary's; an
    /// options object has none, and its layout is always the constants).
    pub data: Option<PathBuf>,
    /// The flags that ask for the same table, in `--help` order, each once:
    /// the observer flags as the one `--cmf` that won, a material by its
    /// catalogue name (no `--output`, `--layout` or `--data`).
    pub args: Vec<String>,
}

/// The table request of the table command's (or an options object's) matches.
pub(super) fn table(m: &impl Matches) -> Result<TableRequest, String> {
    let config = config(m)?;
    let args = canonical_args(m, &config);
    let format = choice(m, "format");
    let output = m.file("output");
    let data = m.file("data");
    // An options object has no --layout: its tables are constants.
    let asked = optional_choice(m, "layout").unwrap_or(Layout::Constants);
    let matrices = config.samples * config.method.frames();
    let layout = layout(format, asked, matrices, data.as_deref(), output.as_deref())?;
    Ok(TableRequest {
        format,
        options: EmitOptions {
            debug: switch(m, "debug"),
            snippet: switch(m, "snippet"),
            layout,
        },
        output,
        data,
        config,
        args,
    })
}

/// The layout `asked` resolved for a table of `matrices` in `format`, and
/// the refusals of `--layout` and `--data` that do not fit it.
fn layout(
    format: Format,
    asked: Layout,
    matrices: usize,
    data: Option<&std::path::Path>,
    output: Option<&std::path::Path>,
) -> Result<Layout, String> {
    let buffer = asked.uses_buffer(format, matrices).map_err(|e| {
        format!(
            "invalid --layout {} for --format {}: {e}",
            asked.name(),
            format.name()
        )
    })?;
    match (buffer, data) {
        (true, Some(path)) if path.as_os_str() == "-" => Err(
            "invalid --data '-': the data is binary and goes to a file, not to standard output"
                .to_string(),
        ),
        (true, Some(path)) if output == Some(path) => {
            Err("invalid --data: it names the same file as --output".to_string())
        }
        (true, Some(_)) => Ok(Layout::Buffer),
        (true, None) if asked == Layout::Buffer => Err(
            "--layout buffer needs --data FILE, the file the shader's numbers are written to"
                .to_string(),
        ),
        (true, None) => {
            let limit = constant_limit(format).expect("auto chose the buffer past a limit");
            Err(format!(
                "the table's {matrices} matrices (N x frames) pass the {} that {} constants \
                 compile in ({}): give --data FILE for the buffer form, or --layout constants \
                 for a compiler that takes more",
                limit.matrices,
                format.name(),
                limit.compiler
            ))
        }
        (false, None) => Ok(Layout::Constants),
        (false, Some(_)) if !has_buffer_form(format) => Err(format!(
            "invalid --data for --format {}: only the buffer form of glsl, wgsl and hlsl has data",
            format.name()
        )),
        (false, Some(_)) if asked == Layout::Constants => Err(
            "invalid --data with --layout constants: the constants hold the numbers in the code"
                .to_string(),
        ),
        (false, Some(_)) => Err(format!(
            "invalid --data: the table's {matrices} matrices fit {} constants{}; add --layout \
             buffer to write the buffer form",
            format.name(),
            constant_limit(format).map_or(String::new(), |l| format!(
                " (up to {}, {})",
                l.matrices, l.compiler
            ))
        )),
    }
}

/// The configuration the constants' flags in `m` describe.
pub(super) fn config(m: &impl Matches) -> Result<Config, String> {
    applicable(m)?;
    resolve(m).map_err(|e| describe(&e))
}

/// Refuse a flag given for the method that does not read it, naming it.
pub(super) fn applicable(m: &impl Matches) -> Result<(), String> {
    let kind: MethodKind = choice(m, "method");
    match flags(Scope::Compare).find(|f| !f.applies_to(kind) && m.given(f.key)) {
        None => Ok(()),
        Some(flag) => {
            let only = flag
                .only
                .expect("a flag that does not apply belongs to a method");
            Err(format!(
                "invalid {} for --method {}: {} ({} applies to --method {} only)",
                flag.long(),
                kind.name(),
                only.otherwise,
                flag.long(),
                only.method.name()
            ))
        }
    }
}

/// The configuration of `m`, whose flags all apply to its method.
pub(super) fn resolve(m: &impl Matches) -> Result<Config, crate::Error> {
    let kind: MethodKind = choice(m, "method");
    let colour_space = colour_space(m)?;
    let method = match kind {
        MethodKind::Diagonal => Method::Diagonal(Diagonal {
            mode: choice(m, "mode"),
            range: WavelengthRange {
                min_nm: value(m, "min", values::wavelength),
                max_nm: value(m, "max", values::wavelength),
            },
            correct: !switch(m, "no-correct"),
        }),
        MethodKind::Spectral => Method::Spectral(Spectral {
            basis: optional_choice(m, "basis").unwrap_or(Basis::default_for(&colour_space)),
            frames: value(m, "frames", values::frames),
        }),
    };
    Ok(Config {
        samples: value(m, "n", values::count),
        method,
        dispersion: choice(m, "dispersion"),
        cmf: observer(m).map_or(kind.default_cmf(), |(_, cmf)| cmf),
        reference_line: choice(m, "reference-line"),
        material: optional(m, "material", values::material),
        colour_space,
    })
}

/// The working space of --colour-space or --primaries/--white (validated).
fn colour_space(m: &impl Matches) -> Result<ColourSpace, crate::Error> {
    let space = match optional(m, "primaries", values::primaries) {
        Some(rgb) => ColourSpace::Custom(Primaries {
            rgb,
            white: optional(m, "white", values::white).unwrap_or(D65_XY),
        }),
        None => value(m, "colour-space", values::colour_space),
    };
    space.validate()?;
    Ok(space)
}

/// The observer chosen by the last of --lut, --analytic and --cmf given, with
/// that flag's key; `None` when none was.
fn observer(m: &impl Matches) -> Option<(&'static str, Cmf)> {
    let last = |key: &str| m.position(key);
    [
        ("lut", Cmf::Cie1931Table5nm),
        ("analytic", Cmf::Wyman),
        ("cmf", optional_choice(m, "cmf").unwrap_or(Cmf::Wyman)),
    ]
    .into_iter()
    .filter_map(|(key, cmf)| last(key).map(|i| (i, key, cmf)))
    .max_by_key(|&(i, _, _)| i)
    .map(|(_, key, cmf)| (key, cmf))
}

/// [`TableRequest::args`].
fn canonical_args(m: &impl Matches, config: &Config) -> Vec<String> {
    let mut args = Vec::new();
    let observer = observer(m);
    for flag in flags(Scope::Options) {
        match flag.key {
            // One flag says which observer won, where --cmf stands.
            "lut" | "analytic" => continue,
            "cmf" if observer.is_some() => args.extend([flag.long(), config.cmf.name().into()]),
            _ if !m.given(flag.key) => {}
            "material" => {
                let name = config.material.map_or("", |material| material.name);
                args.extend([flag.long(), name.into()]);
            }
            _ if flag.kind == Kind::Switch => args.push(flag.long()),
            _ => args.extend([flag.long(), m.raw(flag.key).unwrap_or_default()]),
        }
    }
    args
}
