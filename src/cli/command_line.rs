//! The whole command line (feature `command-line`): clap reads the
//! arguments, `--help` and the subcommands that judge a table.

use super::args::Args;
use super::command;
use super::command::bind;
use super::message::{describe, one_line};
use super::request::{TableRequest, applicable, config, resolve, table};
use super::vocabulary::{ReportFormat, Scope};
use crate::Choice;
use crate::config::Config;
use crate::emit::Format;
use crate::judge::TaaOptions;
use crate::judge::eval::{EvalOptions, Taa};
use crate::judge::preview::{self, PreviewOptions, SceneKind};
use clap::ArgMatches;
use std::ffi::OsString;
use std::path::PathBuf;

/// Why a command line stops before any work.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Stop {
    /// `--help` or `--version`: print this on standard output and succeed.
    Help {
        /// Plain text.
        text: String,
        /// The same with ANSI styles, for a terminal.
        styled: String,
    },
    /// A refusal: the one line to print after `specgen: `.
    Refused(String),
}

/// Read a `specgen` command line (the program name first).
pub fn parse<I, T>(args: I) -> Result<Request, Stop>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    use clap::error::ErrorKind;
    let matches = command::specgen()
        .try_get_matches_from(args)
        .map_err(|e| match e.kind() {
            ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => Stop::Help {
                text: e.render().to_string(),
                styled: e.render().ansi().to_string(),
            },
            _ => Stop::Refused(one_line(&e)),
        })?;
    request(&matches).map_err(Stop::Refused)
}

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
fn request(matches: &ArgMatches) -> Result<Request, String> {
    Ok(match matches.subcommand() {
        Some(("eval", m)) => Request::Eval(eval(&bind(m, Scope::Eval))?),
        Some(("plot", m)) => {
            let a = bind(m, Scope::Plot);
            Request::Plot(PlotRequest {
                config: config(&a)?,
                size: a.plot_size,
                output: a.output,
            })
        }
        Some(("preview", m)) => Request::Preview(preview(&bind(m, Scope::Preview))?),
        Some(("compare", m)) => Request::Compare(super::compare::request(m)),
        _ => {
            let a = bind(matches, Scope::Table);
            if !a.list_materials {
                return Ok(Request::Table(table(&a)?));
            }
            if !matches!(a.format, Format::Text | Format::Json) {
                return Err(format!(
                    "invalid --format for --list-materials: '{}' (allowed: text, json)",
                    a.format.name()
                ));
            }
            Request::ListMaterials {
                format: a.format,
                output: a.output,
            }
        }
    })
}

/// `specgen eval`'s request.
fn eval(a: &Args) -> Result<EvalRequest, String> {
    Ok(EvalRequest {
        config: config(a)?,
        options: EvalOptions {
            medium: a.medium,
            scene: a.scene,
            patch_px: a.patch_px,
            phase: a.phase,
            taa: a.taa.then(|| Taa {
                options: TaaOptions {
                    alpha: a.alpha,
                    rectify: a.rectify,
                    gamma: a.gamma,
                    jitter: a.jitter,
                    ior_jitter: a.ior_jitter,
                    ..TaaOptions::default()
                },
                interleave: a.interleave,
            }),
            ..EvalOptions::default()
        },
        format: a.report,
        output: a.output.clone(),
    })
}

/// `specgen preview`'s request.
fn preview(a: &Args) -> Result<PreviewRequest, String> {
    let config = config(a)?;
    let compare = match &a.compare {
        Some(flags) => Some(compare(flags)?),
        None => None,
    };
    let default_size = match a.preview_scene {
        SceneKind::Glass => preview::DEFAULT_SIZE,
        SceneKind::Eval => (preview::DEFAULT_SIZE.0, preview::EVAL_HEIGHT_PX),
    };
    Ok(PreviewRequest {
        config,
        compare,
        options: PreviewOptions {
            scene: a.preview_scene,
            size: a.preview_size.unwrap_or(default_size),
            spread_px: a.spread_px,
            medium: a.medium,
        },
        output: a.output.clone(),
    })
}

/// The configuration `--compare FLAGS` describes.
fn compare(flags: &str) -> Result<Config, String> {
    let words =
        split_words(flags).ok_or_else(|| "invalid --compare: a quote is not closed".to_string())?;
    let matches = command::bare("--compare", Scope::Compare)
        .try_get_matches_from(words)
        .map_err(|e| format!("invalid --compare: {}", one_line(&e)))?;
    let a = bind(&matches, Scope::Compare);
    applicable(&a).map_err(|e| format!("invalid --compare: {e}"))?;
    resolve(&a).map_err(|e| describe(&e))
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
