//! Every refusal as one line: clap's errors and the library's.

use clap::error::{ContextKind, ContextValue};
pub use specgen::flags::describe;

/// A clap error as one line: its headline, plus the allowed values or a suggestion.
pub fn one_line(e: &clap::Error) -> String {
    let rendered = e.render().to_string();
    let headline = rendered.lines().next().unwrap_or("invalid arguments");
    let mut line = headline
        .strip_prefix("error: ")
        .unwrap_or(headline)
        .trim()
        .to_string();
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
    line
}
