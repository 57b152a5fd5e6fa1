//! What a matched command line asks for: the configuration, resolved once,
//! and each command's own options.

use super::message::{describe, one_line};
use super::vocabulary::{Kind, ReportFormat, Scope, flags};
use crate::Choice;
use crate::colour::basis::Basis;
use crate::colour::observer::Cmf;
use crate::colour::working_space::{ColourSpace, D65_XY, Primaries};
use crate::config::{Config, ReferenceLine};
use crate::emit::buffer::{Layout, constant_limit, has_buffer_form};
use crate::emit::{EmitOptions, Format};
use crate::judge::eval::{EvalOptions, Taa};
use crate::judge::preview::{self, PreviewOptions, SceneKind};
use crate::judge::scene::SceneSet;
use crate::judge::taa::TaaOptions;
use crate::methods::{Diagonal, Method, MethodKind, Spectral};
use crate::optics::dispersion::DispersionModel;
use crate::optics::materials::Material;
use crate::sampling::{Mode, WavelengthRange};
use clap::ArgMatches;
use clap::parser::ValueSource;
use std::path::PathBuf;

/// What one command line asks for.
#[derive(Debug, Clone, PartialEq)]
pub enum Request {
    /// `specgen`: the table.
    Table(TableRequest),
    /// `specgen --list-materials`: the catalogue, as text or JSON.
    ListMaterials {
        /// [`Format::Text`] or [`Format::Json`].
        format: Format,
        /// Where to write it (`None`: standard output).
        output: Option<PathBuf>,
    },
    /// `specgen eval`.
    Eval(EvalRequest),
    /// `specgen plot`.
    Plot(PlotRequest),
    /// `specgen preview`.
    Preview(PreviewRequest),
    /// `specgen compare`.
    Compare(super::compare::CompareRequest),
}

/// The table of one configuration, written in one format.
#[derive(Debug, Clone, PartialEq)]
pub struct TableRequest {
    /// The configuration (not yet validated: [`crate::generate_frames`] does).
    pub config: Config,
    /// The output format.
    pub format: Format,
    /// `--debug` and `--snippet`.
    pub options: EmitOptions,
    /// Where to write it (`None`: standard output).
    pub output: Option<PathBuf>,
    /// How the code holds the table, resolved for its size and format:
    /// [`Layout::Constants`] or [`Layout::Buffer`], never [`Layout::Auto`].
    pub layout: Layout,
    /// Where the buffer form's numbers go ([`crate::emit::buffer::data`]);
    /// given exactly when `layout` is [`Layout::Buffer`] (the binary's; an
    /// options object has none, and its layout is always the constants).
    pub data: Option<PathBuf>,
    /// The flags that ask for the same table, in `--help` order, each once:
    /// the observer flags as the one `--cmf` that won, a material by its
    /// catalogue name (no `--output`, `--layout` or `--data`).
    pub args: Vec<String>,
}

/// `specgen eval`'s configuration and scene.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalRequest {
    /// The configuration scored.
    pub config: Config,
    /// The scene and medium.
    pub options: EvalOptions,
    /// How the report is written.
    pub format: ReportFormat,
    /// Where to write it (`None`: standard output).
    pub output: Option<PathBuf>,
}

/// `specgen plot`'s configuration and figure.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotRequest {
    /// The configuration drawn.
    pub config: Config,
    /// Width and height in pixels.
    pub size: (u32, u32),
    /// The figure's file (required; its extension says PNG or SVG).
    pub output: Option<PathBuf>,
}

/// `specgen preview`'s configurations and picture.
#[derive(Debug, Clone, PartialEq)]
pub struct PreviewRequest {
    /// The configuration rendered.
    pub config: Config,
    /// A second one, from `--compare`.
    pub compare: Option<Config>,
    /// The scene, panel size, spread and medium.
    pub options: PreviewOptions,
    /// The picture's file (required, a .png).
    pub output: Option<PathBuf>,
}

/// The request of a matched `specgen` command line.
pub(super) fn request(matches: &ArgMatches) -> Result<Request, String> {
    Ok(match matches.subcommand() {
        Some(("eval", m)) => Request::Eval(EvalRequest {
            config: config(m)?,
            options: EvalOptions {
                medium: value(m, "medium"),
                scene: value::<SceneSet>(m, "scene"),
                patch_px: value(m, "patch"),
                phase: value(m, "phase"),
                taa: switch(m, "taa").then(|| Taa {
                    options: TaaOptions {
                        alpha: value(m, "alpha"),
                        rectify: value(m, "rectify"),
                        gamma: value(m, "gamma"),
                        jitter: switch(m, "jitter"),
                        ior_jitter: value(m, "ior-jitter"),
                        ..TaaOptions::default()
                    },
                    interleave: value(m, "interleave"),
                }),
                ..EvalOptions::default()
            },
            format: value(m, "format"),
            output: m.get_one::<PathBuf>("output").cloned(),
        }),
        Some(("plot", m)) => Request::Plot(PlotRequest {
            config: config(m)?,
            size: value(m, "size"),
            output: m.get_one::<PathBuf>("output").cloned(),
        }),
        Some(("preview", m)) => {
            let config = config(m)?;
            let compare = match m.get_one::<String>("compare") {
                Some(flags) => Some(compare(flags)?),
                None => None,
            };
            let scene: SceneKind = value(m, "scene");
            let default_size = match scene {
                SceneKind::Glass => preview::DEFAULT_SIZE,
                SceneKind::Eval => (preview::DEFAULT_SIZE.0, preview::EVAL_HEIGHT_PX),
            };
            Request::Preview(PreviewRequest {
                config,
                compare,
                options: PreviewOptions {
                    scene,
                    size: m.get_one("size").copied().unwrap_or(default_size),
                    spread_px: value(m, "spread"),
                    medium: value(m, "medium"),
                },
                output: m.get_one::<PathBuf>("output").cloned(),
            })
        }
        Some(("compare", m)) => Request::Compare(super::compare::request(m)),
        _ if switch(matches, "list-materials") => {
            let format: Format = value(matches, "format");
            if !matches!(format, Format::Text | Format::Json) {
                return Err(format!(
                    "invalid --format for --list-materials: '{}' (allowed: text, json)",
                    format.name()
                ));
            }
            Request::ListMaterials {
                format,
                output: matches.get_one::<PathBuf>("output").cloned(),
            }
        }
        _ => Request::Table(table(matches)?),
    })
}

/// The table request of the table command's (or an options object's) matches.
pub(super) fn table(m: &ArgMatches) -> Result<TableRequest, String> {
    let config = config(m)?;
    let args = canonical_args(m, &config);
    let format = value(m, "format");
    let output = file(m, "output");
    let data = file(m, "data");
    let asked = m
        .try_get_one::<Layout>("layout")
        .ok()
        .flatten()
        .copied()
        .unwrap_or(Layout::Constants);
    let matrices = config.samples * config.method.frames();
    let layout = layout(format, asked, matrices, data.as_deref(), output.as_deref())?;
    Ok(TableRequest {
        format,
        options: EmitOptions {
            debug: switch(m, "debug"),
            snippet: switch(m, "snippet"),
        },
        output,
        layout,
        data,
        config,
        args,
    })
}

/// A file flag's path, where the scope has the flag.
fn file(m: &ArgMatches, key: &str) -> Option<PathBuf> {
    m.try_get_one::<PathBuf>(key).ok().flatten().cloned()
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
pub(super) fn config(m: &ArgMatches) -> Result<Config, String> {
    applicable(m)?;
    resolve(m).map_err(|e| describe(&e))
}

/// Refuse a flag given for the method that does not read it, naming it.
pub(super) fn applicable(m: &ArgMatches) -> Result<(), String> {
    let kind: MethodKind = value(m, "method");
    match flags(Scope::Compare).find(|f| !f.applies_to(kind) && given(m, f.key)) {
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
pub(super) fn resolve(m: &ArgMatches) -> Result<Config, crate::Error> {
    let kind: MethodKind = value(m, "method");
    let colour_space = colour_space(m)?;
    let method = match kind {
        MethodKind::Diagonal => Method::Diagonal(Diagonal {
            mode: value::<Mode>(m, "mode"),
            range: WavelengthRange {
                min_nm: value(m, "min"),
                max_nm: value(m, "max"),
            },
            correct: !switch(m, "no-correct"),
        }),
        MethodKind::Spectral => Method::Spectral(Spectral {
            basis: m
                .get_one::<Basis>("basis")
                .copied()
                .unwrap_or(Basis::default_for(&colour_space)),
            frames: value(m, "frames"),
        }),
    };
    Ok(Config {
        samples: value(m, "n"),
        method,
        dispersion: value::<DispersionModel>(m, "dispersion"),
        cmf: observer(m).map_or(kind.default_cmf(), |(_, cmf)| cmf),
        reference_line: value::<ReferenceLine>(m, "reference-line"),
        material: m.get_one::<&'static Material>("material").copied(),
        colour_space,
    })
}

/// The working space of --colour-space or --primaries/--white (validated).
fn colour_space(m: &ArgMatches) -> Result<ColourSpace, crate::Error> {
    let space = match m.get_one::<[[f64; 2]; 3]>("primaries") {
        Some(&rgb) => ColourSpace::Custom(Primaries {
            rgb,
            white: m.get_one::<[f64; 2]>("white").copied().unwrap_or(D65_XY),
        }),
        None => value(m, "colour-space"),
    };
    space.validate()?;
    Ok(space)
}

/// The observer chosen by the last of --lut, --analytic and --cmf given, with
/// that flag's key; `None` when none was.
fn observer(m: &ArgMatches) -> Option<(&'static str, Cmf)> {
    let last = |key: &str| given(m, key).then(|| m.indices_of(key)?.max()).flatten();
    [
        ("lut", Cmf::Cie1931Table5nm),
        ("analytic", Cmf::Wyman),
        (
            "cmf",
            m.get_one::<Cmf>("cmf").copied().unwrap_or(Cmf::Wyman),
        ),
    ]
    .into_iter()
    .filter_map(|(key, cmf)| last(key).map(|i| (i, key, cmf)))
    .max_by_key(|&(i, _, _)| i)
    .map(|(_, key, cmf)| (key, cmf))
}

/// [`TableRequest::args`].
fn canonical_args(m: &ArgMatches, config: &Config) -> Vec<String> {
    let mut args = Vec::new();
    let observer = observer(m);
    for flag in flags(Scope::Options) {
        match flag.key {
            // One flag says which observer won, where --cmf stands.
            "lut" | "analytic" => continue,
            "cmf" if observer.is_some() => args.extend([flag.long(), config.cmf.name().into()]),
            _ if !given(m, flag.key) => {}
            "material" => {
                let name = config.material.map_or("", |material| material.name);
                args.extend([flag.long(), name.into()]);
            }
            _ if flag.kind == Kind::Switch => args.push(flag.long()),
            _ => {
                let raw = m.get_raw(flag.key).and_then(|mut v| v.next_back());
                let raw = raw.map_or(String::new(), |v| v.to_string_lossy().into_owned());
                args.extend([flag.long(), raw]);
            }
        }
    }
    args
}

/// Whether `key` was given on the command line (not left to its default).
fn given(m: &ArgMatches, key: &str) -> bool {
    m.value_source(key) == Some(ValueSource::CommandLine)
}

fn switch(m: &ArgMatches, key: &str) -> bool {
    m.get_flag(key)
}

/// The value of a flag that has a default.
fn value<T: Clone + Send + Sync + 'static>(m: &ArgMatches, key: &str) -> T {
    m.get_one::<T>(key)
        .cloned()
        .unwrap_or_else(|| panic!("--{key} has a default value"))
}

/// The configuration `--compare FLAGS` describes.
fn compare(flags: &str) -> Result<Config, String> {
    let words =
        split_words(flags).ok_or_else(|| "invalid --compare: a quote is not closed".to_string())?;
    let matches = super::command::bare("--compare", Scope::Compare)
        .try_get_matches_from(words)
        .map_err(|e| format!("invalid --compare: {}", one_line(&e)))?;
    applicable(&matches).map_err(|e| format!("invalid --compare: {e}"))?;
    resolve(&matches).map_err(|e| describe(&e))
}

/// Words separated by white space, with '…' and "…" quoting (for material
/// names such as 'fused quartz'); `None` when a quote is left open.
pub(super) fn split_words(s: &str) -> Option<Vec<String>> {
    let mut words = Vec::new();
    let mut word: Option<String> = None;
    let mut quote: Option<char> = None;
    for c in s.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.get_or_insert_with(String::new).push(c),
            (None, '\'' | '"') => {
                quote = Some(c);
                word.get_or_insert_with(String::new);
            }
            (None, c) if c.is_whitespace() => words.extend(word.take()),
            (None, c) => word.get_or_insert_with(String::new).push(c),
        }
    }
    if quote.is_some() {
        return None;
    }
    words.extend(word);
    Some(words)
}
