//! What a command line or an options object asks for of the table: the
//! configuration, resolved once, the format and the layout. It reads the
//! typed fields the flags wrote ([`Args`]), which the options parser and
//! (with the feature `command-line`) clap's matches both bind.

use super::args::Args;
use super::describe;
use super::vocabulary::{Kind, Scope, Spelt, flags};
use crate::Choice;
use crate::colour::working_space::{ColourSpace, D65_XY, Primaries};
use crate::config::Config;
use crate::emit::EmitOptions;
use crate::emit::Format;
use crate::emit::buffer::{Layout, constant_limit, has_buffer_form};
use crate::methods::{Diagonal, Method, MethodKind, Spectral};
use crate::sampling::WavelengthRange;
use std::path::PathBuf;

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

/// The table request of the table command's (or an options object's) flags.
pub(super) fn table(a: &Args) -> Result<TableRequest, String> {
    let config = config(a)?;
    let args = canonical_args(a, &config);
    let matrices = config.samples * config.method.frames();
    let layout = layout(
        a.format,
        a.layout,
        matrices,
        a.data.as_deref(),
        a.output.as_deref(),
    )?;
    Ok(TableRequest {
        format: a.format,
        options: EmitOptions {
            debug: a.debug,
            snippet: a.snippet,
            layout,
        },
        output: a.output.clone(),
        data: a.data.clone(),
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

/// The configuration the constants' flags in `a` describe.
pub(super) fn config(a: &Args) -> Result<Config, String> {
    applicable(a)?;
    resolve(a).map_err(|e| describe(&e))
}

/// Refuse a flag given for the method that does not read it, naming it.
pub(super) fn applicable(a: &Args) -> Result<(), String> {
    let kind = a.method;
    match flags(Scope::Compare).find(|f| !f.applies_to(kind) && a.given(f).is_some()) {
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

/// The configuration of `a`, whose flags all apply to its method; the
/// defaults that follow another setting are left to the library to resolve
/// (the observer, the basis).
pub(super) fn resolve(a: &Args) -> Result<Config, crate::Error> {
    let colour_space = colour_space(a)?;
    let method = match a.method {
        MethodKind::Diagonal => Method::Diagonal(Diagonal {
            mode: a.mode,
            range: WavelengthRange {
                min_nm: a.min_nm,
                max_nm: a.max_nm,
            },
            correct: a.correct,
        }),
        MethodKind::Spectral => Method::Spectral(Spectral {
            basis: a.basis,
            frames: a.frames,
        }),
    };
    Ok(Config {
        samples: a.samples,
        method,
        dispersion: a.dispersion,
        cmf: a.cmf,
        reference_line: a.reference_line,
        material: a.material,
        colour_space,
    })
}

/// The working space of --colour-space or --primaries/--white (validated).
fn colour_space(a: &Args) -> Result<ColourSpace, crate::Error> {
    let space = match a.primaries {
        Some(rgb) => ColourSpace::Custom(Primaries {
            rgb,
            white: a.white.unwrap_or(D65_XY),
        }),
        None => a.colour_space,
    };
    space.validate()?;
    Ok(space)
}

/// [`TableRequest::args`].
fn canonical_args(a: &Args, config: &Config) -> Vec<String> {
    let mut args = Vec::new();
    let observer = a.cmf.is_some();
    for flag in flags(Scope::Options) {
        let given = a.given(flag);
        match flag.spelt {
            // One flag says which observer won, where --cmf stands.
            Spelt::ByObserver => continue,
            Spelt::Observer if observer => args.extend([flag.long(), config.cmf().name().into()]),
            _ if given.is_none() => {}
            Spelt::Catalogued => {
                let name = config.material.map_or("", |material| material.name);
                args.extend([flag.long(), name.into()]);
            }
            _ if flag.kind == Kind::Switch => args.push(flag.long()),
            _ => {
                let value = given.and_then(|o| o.value.as_deref()).unwrap_or_default();
                args.extend([flag.long(), value.to_string_lossy().into_owned()]);
            }
        }
    }
    args
}
