//! The clap commands, built from [`FLAGS`](super::FLAGS) (feature
//! `command-line`), and what the requests read of their matches.

use super::args::{Args, Occurrence};
use super::values::Value;
use super::vocabulary::{Flag, Kind, Scope, flags};
use clap::builder::{
    PossibleValue, PossibleValuesParser, StringValueParser, TypedValueParser, ValueParser,
};
use clap::parser::ValueSource;
use clap::{Arg, ArgAction, ArgMatches, Command};
use std::ffi::OsStr;
use std::path::PathBuf;

/// The section `--mode`'s help points at, in every command's `--help`.
macro_rules! choosing_a_mode {
    () => {
        "\
Choosing a mode:
  fraunhofer  (default) F, e, D, C lines (n = 4) or F, D, C (n = 3), unit weights.
              A wide, reliable colour spread: the strongest visible 'rainbow' for
              artistic control. --min/--max do not apply.
  gaussian    Gauss-Legendre quadrature over --min..--max: the most accurate
              integration of smooth spectra, so colours stay right when the
              dispersion is subtle. Any n from 3.
  linear      Evenly spaced samples from --min to --max, both ends included.

The modes and --min/--max are the diagonal method's: --method spectral places its
own bins and refuses them. Wavelengths (--min, --max) are accepted from 1 to
100000 nm; a material's formula only over its published range joined with
380-780 nm (see --list-materials -f json).
"
    };
}

/// After the flags of `specgen eval`, `plot` and `preview`.
const SUBCOMMAND_LONG_HELP: &str = concat!(
    choosing_a_mode!(),
    "
Errors exit with status 2 and one line on stderr; nothing is written to stdout
or to --output."
);

const AFTER_LONG_HELP: &str = concat!(
    choosing_a_mode!(),
    "
The shader consumes the output as:
  ior_n  = ior + ((ior - 1) / V) * offsets[n]      (glTF: (ior - 1) * dispersion / 20)
  colour = max(K0 * s0 + K1 * s1 + ... , 0)         s_n: background through ior_n

Errors exit with status 2 and one line on stderr; nothing is written to stdout
or to --output."
);

/// The `specgen` command: the table's flags and the subcommands.
pub(super) fn specgen() -> Command {
    with_flags(Command::new("specgen"), Scope::Table)
        .version(env!("CARGO_PKG_VERSION"))
        .about(
            "Generates the per-wavelength matrices K_n and IOR offsets a real-time shader \
             needs to render dispersion in an RGB pipeline",
        )
        .after_long_help(AFTER_LONG_HELP)
        .args_conflicts_with_subcommands(true)
        .propagate_version(true)
        .subcommand(subcommand(
            "eval",
            Scope::Eval,
            "Score a configuration against a dense spectral render of measured reflectance \
             spectra seen through glass (mean, p99 and max CIEDE2000 at F-C spreads of 2, 8 \
             and 32 px), beside the diagonal method's best mode at the same N",
        ))
        .subcommand(subcommand(
            "plot",
            Scope::Plot,
            "Draw one figure of a configuration: the matching functions (and the spectral \
             method's upsampling basis), the sample wavelengths with their bins or weights, \
             the IOR offsets against wavelength and every K_n as a 3x3 heat-map",
        ))
        .subcommand(subcommand(
            "preview",
            Scope::Preview,
            "Render a dispersive scene through glass three ways: the dense spectral truth (1 \
             nm), this configuration's N-sample approximation and their per-pixel CIEDE2000, \
             with its mean in the caption and on standard output",
        ))
        .subcommand(compare())
}

/// `specgen compare TRUTH APPROX`: its images, then its flags.
fn compare() -> Command {
    let cmd = Command::new("compare")
        .about(
            "Score a render made anywhere against a truth rendered the same way (two \
             OpenEXR, PFM or PNG images): mean, p99 and max CIEDE2000 over the counted \
             pixels, as eval and preview score, and optionally preview's ΔE heat map",
        )
        .after_long_help(
            "Errors exit with status 2 and one line on stderr; nothing is written to stdout \
             or to --output.",
        );
    with_flags(super::compare::images(cmd), Scope::CompareImages)
}

fn subcommand(name: &'static str, scope: Scope, about: &'static str) -> Command {
    with_flags(Command::new(name), scope)
        .about(about)
        .after_long_help(SUBCOMMAND_LONG_HELP)
}

/// The flags of `scope` without a program name, help or version: an options
/// object's, or `--compare`'s.
pub(super) fn bare(name: &'static str, scope: Scope) -> Command {
    with_flags(Command::new(name), scope)
        .no_binary_name(true)
        .disable_help_flag(true)
        .disable_version_flag(true)
}

/// `cmd` with the flags of `scope`; a flag given twice takes its last value,
/// as getopt does.
fn with_flags(cmd: Command, scope: Scope) -> Command {
    cmd.args_override_self(true).args(flags(scope).map(arg))
}

fn arg(flag: &'static Flag) -> Arg {
    let mut arg = alone(flag);
    if let Some(other) = flag.conflicts_with {
        arg = arg.conflicts_with(other);
    }
    if let Some(other) = flag.requires {
        arg = arg.requires(other);
    }
    arg
}

/// `flag` alone, in a command of its own: as [`bare`], without its
/// companions (`--alpha` without `--taa`). What `number` read before it read
/// without clap, kept for the tests that hold the two to the same lines.
#[cfg(test)]
pub(super) fn single(flag: &'static Flag) -> Command {
    Command::new(flag.key)
        .no_binary_name(true)
        .disable_help_flag(true)
        .disable_version_flag(true)
        .arg(alone(flag))
}

/// `flag`'s argument without the flags it conflicts with or requires.
fn alone(flag: &'static Flag) -> Arg {
    // As clap's derive writes a one-sentence doc comment: no final full stop.
    let help = flag.help.strip_suffix('.').unwrap_or(flag.help);
    let mut arg = Arg::new(flag.key).long(flag.key).help(help);
    if let Some(short) = flag.short {
        arg = arg.short(short);
    }
    if let Some(alias) = flag.alias {
        arg = arg.visible_alias(alias);
    }
    if let Some(default) = flag.default {
        arg = arg.default_value(default);
    }
    match (flag.kind, flag.parser) {
        (Kind::Switch, _) | (_, None | Some(Value::Switch(_))) => arg.action(ArgAction::SetTrue),
        (kind, Some(value)) => arg
            .action(ArgAction::Set)
            .value_name(flag.value_name)
            // A lookup's names are for controls; its text says what it takes.
            .hide_possible_values(matches!(value, Value::Checked { names: Some(_), .. }))
            .value_parser(parser(value))
            // A number or a list may start with a minus sign; a value that
            // looks like a flag is then refused by its parser, naming it.
            .allow_hyphen_values(matches!(kind, Kind::Int | Kind::Number | Kind::Text)),
    }
}

/// The clap parser of `value`. Every value is kept as given (a path as a
/// path): [`bind`] writes them into their fields.
fn parser(value: Value) -> ValueParser {
    match value {
        Value::Names { names, .. } => ValueParser::new(PossibleValuesParser::new(names())),
        Value::Checked { set, names } => ValueParser::new(Checked { set, names }),
        Value::File(_) => clap::value_parser!(PathBuf),
        Value::Switch(_) => unreachable!("a switch takes no value"),
        Value::Text(_) => ValueParser::new(StringValueParser::new()),
    }
}

/// [`Value::Checked`] for clap: the `Err` of its writer (into a scratch
/// [`Args`]) is the reason of clap's "invalid value" error, and the names are hidden possible values (what a
/// control offers; `--help` leaves them to the flag's text).
#[derive(Clone)]
struct Checked {
    set: fn(&mut Args, &str) -> Result<(), String>,
    names: Option<fn() -> Vec<&'static str>>,
}

impl TypedValueParser for Checked {
    type Value = String;

    fn parse_ref(
        &self,
        cmd: &Command,
        arg: Option<&Arg>,
        value: &OsStr,
    ) -> Result<String, clap::Error> {
        let set = self.set;
        (move |s: &str| set(&mut Args::default(), s)).parse_ref(cmd, arg, value)?;
        // The check read it as UTF-8.
        Ok(value.to_string_lossy().into_owned())
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        let names = (self.names?)().into_iter();
        Some(Box::new(
            names.map(|name| PossibleValue::new(name).hide(true)),
        ))
    }
}

/// The typed fields the flags of `scope` in `matches` write ([`Args::bind`]).
pub(super) fn bind(matches: &ArgMatches, scope: Scope) -> Args {
    let flags: Vec<&'static Flag> = flags(scope).collect();
    let given = flags.iter().filter_map(|&flag| {
        if matches.value_source(flag.key) != Some(ValueSource::CommandLine) {
            return None;
        }
        let value = match flag.parser {
            None | Some(Value::Switch(_)) => None,
            Some(_) => matches
                .get_raw(flag.key)?
                .next_back()
                .map(OsStr::to_os_string),
        };
        let position = matches.indices_of(flag.key)?.max()?;
        Some(Occurrence {
            flag,
            value,
            position,
        })
    });
    let given = given.collect();
    Args::bind(&flags, given)
}
