//! The command line's vocabulary and parsers: every flag is described once,
//! in [`FLAGS`]; [`options`] reads an options object (feature `cli`) and
//! `parse` a whole `specgen` command line into a `Request` (feature
//! `command-line`), each refusing what the command line refuses with the one
//! line it prints after `specgen: `.
//!
//! The feature `cli` alone needs neither clap nor the judge: the options
//! parser reads `--key=value` pairs itself, with clap's wording (`pairs.rs`).
//! It serves every front end that takes options keyed by the long flags:
//! the playground (whose address is an options object, compiled to
//! WebAssembly), the JavaScript package and any other:
//!
//! ```
//! use specgen::cli::options;
//! use specgen::MethodKind;
//!
//! let request = options([("n", "8"), ("method", "spectral"), ("material", "N-BK7"),
//!                        ("frames", "16"), ("snippet", "true")])?;
//! assert_eq!(request.config.samples, 8);
//! assert_eq!(request.config.method.kind(), MethodKind::Spectral);
//! assert!(request.options.snippet);
//! assert_eq!(request.args.join(" "),
//!            "--n 8 --method spectral --material N-BK7 --frames 16 --snippet");
//!
//! // A setting the spectral method does not read is refused, naming it.
//! assert_eq!(
//!     options([("method", "spectral"), ("mode", "gaussian")]).unwrap_err(),
//!     "invalid --mode for --method spectral: the spectral method places its own bins \
//!      over 380-780 nm (--mode applies to --method diagonal only)"
//! );
//! # Ok::<(), String>(())
//! ```
//!
//! Library errors describe what is wrong with a [`Config`](crate::Config);
//! [`describe`] names the flag at fault, so that a refused setting reads the
//! same wherever it is shown.

mod args;
#[cfg(feature = "command-line")]
mod command;
#[cfg(feature = "command-line")]
mod command_line;
#[cfg(feature = "command-line")]
mod compare;
mod message;
mod pairs;
mod request;
mod values;
mod vocabulary;

#[cfg(feature = "command-line")]
pub use command_line::{EvalRequest, PlotRequest, PreviewRequest, Request, Stop, parse};
#[cfg(feature = "command-line")]
pub use compare::CompareRequest;
pub use message::{describe, quoted};
pub use request::TableRequest;
pub use vocabulary::{FLAGS, Flag, Group, Kind, Only, ReportFormat, Scope, flag, flags};

/// Read an options object: `(key, value)` pairs whose keys are the table
/// command's long flags without their dashes ([`Scope::Options`]). A switch
/// is on for `""`, `"true"` or `"1"` and off for `"false"` or `"0"`; a key
/// given twice takes its last value, and the last of `lut`, `analytic` and
/// `cmf` wins, as on the command line. A refusal is the line the command line
/// prints after `specgen: ` for the same flags.
pub fn options<K, V>(pairs: impl IntoIterator<Item = (K, V)>) -> Result<TableRequest, String>
where
    K: AsRef<str>,
    V: AsRef<str>,
{
    let given = pairs::read(flags(Scope::Options).collect(), &arguments(pairs))?;
    request::table(&given.bind())
}

/// [`options`] as clap reads the same arguments, the way the command line's
/// parser reads them: what the options parser must equal, which the tests
/// and the fuzz targets check (`specgen-invariants`).
#[cfg(feature = "command-line")]
#[doc(hidden)]
pub fn options_by_clap<K, V>(
    pairs: impl IntoIterator<Item = (K, V)>,
) -> Result<TableRequest, String>
where
    K: AsRef<str>,
    V: AsRef<str>,
{
    let matches = command::bare("specgen", Scope::Options)
        .try_get_matches_from(arguments(pairs))
        .map_err(|e| message::one_line(&e))?;
    request::table(&command::bind(&matches, Scope::Options))
}

/// An options object as the command line's arguments: `--key` for a switch
/// that is on, nothing for one that is off, `--key=value` for the rest.
fn arguments<K, V>(pairs: impl IntoIterator<Item = (K, V)>) -> Vec<String>
where
    K: AsRef<str>,
    V: AsRef<str>,
{
    let mut args = Vec::new();
    for (key, value) in pairs {
        let (key, value) = (key.as_ref(), value.as_ref());
        let is_switch = flag(Scope::Options, key).is_some_and(|f| f.kind == Kind::Switch);
        match (is_switch, value) {
            (true, "" | "true" | "1") => args.push(format!("--{key}")),
            (true, "false" | "0") => {}
            // The parser refuses a value for a switch, or an unknown key.
            _ => args.push(format!("--{key}={value}")),
        }
    }
    args
}

/// The value of one number flag of `scope` (`eval`'s `alpha`, say) given as
/// `value`, read by the flag's own parser alone (without the flags it needs
/// on a command line), or its default when `value` is `None`. A refusal is the
/// line the command line prints after `specgen: ` for the same value.
///
/// ```
/// use specgen::cli::{Scope, number};
///
/// assert_eq!(number(Scope::Eval, "alpha", None)?, 0.1);
/// assert_eq!(number(Scope::Eval, "gamma", Some("2"))?, 2.0);
/// assert_eq!(
///     number(Scope::Eval, "alpha", Some("0")).unwrap_err(),
///     "invalid value '0' for '--alpha <WEIGHT>': expected a weight above 0, at most 1"
/// );
/// # Ok::<(), String>(())
/// ```
///
/// # Panics
///
/// When `key` is not a number flag of `scope` with a default.
pub fn number(scope: Scope, key: &str, value: Option<&str>) -> Result<f64, String> {
    let flag = flag(scope, key)
        .filter(|f| f.kind == Kind::Number && f.default.is_some())
        .unwrap_or_else(|| panic!("--{key} is not a number flag with a default"));
    let args: Vec<String> = value.map(|v| format!("--{key}={v}")).into_iter().collect();
    let given = pairs::read(vec![flag], &args)?;
    let raw = given.raw(flag).expect("a number flag with a default");
    Ok(raw
        .parse()
        .expect("a number flag's parser admits only numbers"))
}

#[cfg(all(test, feature = "command-line"))]
mod tests;
