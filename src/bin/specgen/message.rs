//! Every refusal as one line: clap's errors and the library's.

use clap::error::{ContextKind, ContextValue};
pub use specgen::flags::describe;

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

/// A clap error as one line: its headline, plus the allowed values or a suggestion.
pub fn one_line(e: &clap::Error) -> String {
    use clap::error::ErrorKind;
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
    if e.kind() == clap::error::ErrorKind::MissingRequiredArgument {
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
