//! Every refusal as one line: the library's errors, named by the flag at
//! fault, and (feature `command-line`) clap's.

use super::values::space_names;
use crate::error::{Error, Setting};
#[cfg(feature = "command-line")]
use clap::error::{ContextKind, ContextValue, ErrorKind};

/// Longest part of a value a message quotes, in characters.
const QUOTED_CHARS: usize = 40;

/// `value` as a message quotes it: control characters escaped, so that the
/// message stays on one line, and cut short when long.
pub fn quoted(value: &str) -> String {
    let escaped: String = value.escape_debug().collect();
    if escaped.chars().count() <= QUOTED_CHARS {
        return escaped;
    }
    let head: String = escaped.chars().take(QUOTED_CHARS).collect();
    format!("{head}…")
}

/// The long flag that sets `setting`.
fn flag(setting: Setting) -> &'static str {
    match setting {
        Setting::Samples => "--n",
        Setting::Mode => "--mode",
        Setting::Min => "--min",
        Setting::Max => "--max",
        Setting::Cmf => "--cmf",
        Setting::Material => "--material",
        Setting::Frames => "--frames",
        Setting::ColourSpace => "--colour-space",
        Setting::Primaries => "--primaries",
        Setting::White => "--white",
    }
}

/// `e` as one line naming the flags at fault and, where a flag is the way out,
/// which one.
pub fn describe(e: &Error) -> String {
    let flags = match e {
        Error::EmptyRange { .. } | Error::NoResponse { .. } | Error::NotFinite { .. } => {
            "--min/--max".to_string()
        }
        Error::MaterialRange { material, .. } => format!("--min/--max for --material {material}"),
        Error::RangeOutsideTable { table, .. } => format!("--min/--max for --cmf {table}"),
        Error::FraunhoferCount { .. } => "--n for --mode fraunhofer".to_string(),
        _ => flag(e.setting()).to_string(),
    };
    let hint: &str = match e {
        Error::UnknownMaterial { .. } => " (see --list-materials)",
        Error::NoResponse { .. } => " (--no-correct)",
        Error::UnknownColourSpace { .. } => &space_names(),
        Error::InvalidPrimaries {
            setting: Setting::White,
            ..
        } => " (x,y inside the primaries' triangle, e.g. 0.3127,0.3290 for D65)",
        Error::InvalidPrimaries { .. } => {
            " (xr,yr,xg,yg,xb,yb: six finite numbers, three non-collinear points)"
        }
        _ => "",
    };
    format!("invalid {flags}: {e}{hint}")
}

/// `line` with every control character escaped, so that it stays one line.
pub(super) fn controls_escaped(line: &str) -> String {
    line.chars()
        .flat_map(|c| {
            let escaped: Vec<char> = if c.is_control() {
                c.escape_debug().collect()
            } else {
                vec![c]
            };
            escaped
        })
        .collect()
}

/// A clap error as one line: its headline, plus the allowed values or a suggestion.
#[cfg(feature = "command-line")]
pub(super) fn one_line(e: &clap::Error) -> String {
    let context = |kind| match e.get(kind) {
        Some(ContextValue::String(s)) => Some(s.as_str()),
        _ => None,
    };
    let arg = context(ContextKind::InvalidArg);
    let value = context(ContextKind::InvalidValue);
    let mut line = match (e.kind(), arg, value) {
        (ErrorKind::InvalidValue | ErrorKind::ValueValidation, Some(arg), Some(value)) => {
            let reason = std::error::Error::source(e)
                .map(|r| format!(": {r}"))
                .unwrap_or_default();
            format!("invalid value '{}' for '{arg}'{reason}", quoted(value))
        }
        // Quoted as any other value, rather than clap's rendering, which
        // would end the line at a line break in the value.
        (ErrorKind::TooManyValues, Some(arg), Some(value)) => format!(
            "unexpected value '{}' for '{arg}' found; no more were expected",
            quoted(value)
        ),
        (ErrorKind::UnknownArgument, Some(arg), _) => {
            format!("unexpected argument '{}' found", quoted(arg))
        }
        (ErrorKind::InvalidSubcommand, _, _)
            if context(ContextKind::InvalidSubcommand).is_some() =>
        {
            let name = context(ContextKind::InvalidSubcommand).unwrap_or_default();
            format!("unrecognized subcommand '{}'", quoted(name))
        }
        _ => {
            let rendered = e.render().to_string();
            let headline = rendered.lines().next().unwrap_or("invalid arguments");
            headline
                .strip_prefix("error: ")
                .unwrap_or(headline)
                .trim()
                .to_string()
        }
    };
    // A missing argument is named on the lines below the headline.
    if e.kind() == ErrorKind::MissingRequiredArgument {
        if let Some(ContextValue::Strings(missing)) = e.get(ContextKind::InvalidArg) {
            line.push_str(&format!(" {}", missing.join(", ")));
        }
    }
    match e.get(ContextKind::ValidValue) {
        Some(ContextValue::Strings(values)) if !values.is_empty() => {
            line.push_str(&format!(" (allowed: {})", values.join(", ")));
        }
        _ => {}
    }
    match e.get(ContextKind::SuggestedArg) {
        Some(ContextValue::String(s)) => line.push_str(&format!(" (did you mean '{s}'?)")),
        Some(ContextValue::Strings(v)) if !v.is_empty() => {
            line.push_str(&format!(" (did you mean '{}'?)", v[0]))
        }
        _ => {}
    }
    // Whatever clap quoted, no control character may break the line.
    controls_escaped(&line)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_flag_and_the_way_out() {
        let e = Error::UnknownMaterial {
            name: "glas".into(),
        };
        assert_eq!(
            describe(&e),
            "invalid --material: unknown material 'glas' (see --list-materials)"
        );
        let e = Error::FraunhoferCount { got: 5 };
        assert_eq!(
            describe(&e),
            "invalid --n for --mode fraunhofer: the Fraunhofer lines come in sets of 3 (F, D, C) or 4 (F, e, D, C), got 5"
        );
    }

    #[test]
    fn quoted_values_stay_on_one_short_line() {
        assert_eq!(quoted("a\nb"), "a\\nb");
        let long = "x".repeat(100);
        assert_eq!(quoted(&long), format!("{}…", "x".repeat(40)));
    }
}
