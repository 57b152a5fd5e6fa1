//! The whole command line (feature `command-line`): clap reads the
//! arguments, `--help` and the subcommands that judge a table.

use super::command;
use super::message::{describe, one_line};
use super::request::{
    Matches, TableRequest, applicable, choice, config, optional, resolve, switch, table, value,
};
use super::values;
use super::vocabulary::{ReportFormat, Scope};
use crate::Choice;
use crate::config::Config;
use crate::emit::Format;
use crate::judge::eval::{EvalOptions, Taa};
use crate::judge::preview::{self, PreviewOptions, SceneKind};
use crate::judge::scene::SceneSet;
use crate::judge::taa::TaaOptions;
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
        Some(("eval", m)) => Request::Eval(EvalRequest {
            config: config(m)?,
            options: EvalOptions {
                medium: value(m, "medium", values::material),
                scene: choice::<SceneSet>(m, "scene"),
                patch_px: value(m, "patch", values::patch),
                phase: value(m, "phase", values::phase),
                taa: switch(m, "taa").then(|| Taa {
                    options: TaaOptions {
                        alpha: value(m, "alpha", values::alpha),
                        rectify: choice(m, "rectify"),
                        gamma: value(m, "gamma", values::gamma),
                        jitter: switch(m, "jitter"),
                        ior_jitter: value(m, "ior-jitter", values::ior_jitter),
                        ..TaaOptions::default()
                    },
                    interleave: choice(m, "interleave"),
                }),
                ..EvalOptions::default()
            },
            format: choice(m, "format"),
            output: m.file("output"),
        }),
        Some(("plot", m)) => Request::Plot(PlotRequest {
            config: config(m)?,
            size: value(m, "size", values::plot_size),
            output: m.file("output"),
        }),
        Some(("preview", m)) => {
            let config = config(m)?;
            let compare = match m.get_one::<String>("compare") {
                Some(flags) => Some(compare(flags)?),
                None => None,
            };
            let scene: SceneKind = choice(m, "scene");
            let default_size = match scene {
                SceneKind::Glass => preview::DEFAULT_SIZE,
                SceneKind::Eval => (preview::DEFAULT_SIZE.0, preview::EVAL_HEIGHT_PX),
            };
            Request::Preview(PreviewRequest {
                config,
                compare,
                options: PreviewOptions {
                    scene,
                    size: optional(m, "size", values::preview_size).unwrap_or(default_size),
                    spread_px: value(m, "spread", values::spread),
                    medium: value(m, "medium", values::material),
                },
                output: m.file("output"),
            })
        }
        Some(("compare", m)) => Request::Compare(super::compare::request(m)),
        _ if switch(matches, "list-materials") => {
            let format: Format = choice(matches, "format");
            if !matches!(format, Format::Text | Format::Json) {
                return Err(format!(
                    "invalid --format for --list-materials: '{}' (allowed: text, json)",
                    format.name()
                ));
            }
            Request::ListMaterials {
                format,
                output: matches.file("output"),
            }
        }
        _ => Request::Table(table(matches)?),
    })
}

/// The configuration `--compare FLAGS` describes.
fn compare(flags: &str) -> Result<Config, String> {
    let words =
        split_words(flags).ok_or_else(|| "invalid --compare: a quote is not closed".to_string())?;
    let matches = command::bare("--compare", Scope::Compare)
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
