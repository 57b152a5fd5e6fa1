//! The options parser: `--key` and `--key=value` arguments read against a
//! list of flags, without clap, refusing what the command line's parser
//! refuses with the line it prints. An options object and a number flag alone
//! are read here, so that a front end needs neither clap nor the judge.
//!
//! clap 4 reads such arguments in order, stopping at the first that names no
//! flag, gives a switch a value or gives a value its flag refuses; then it
//! checks the flags given together (a conflict, then a flag that needs
//! another). Each step below says which of clap's it is; the feature
//! `command-line`'s tests hold the two parsers to the same lines.

use super::message::{controls_escaped, quoted};
use super::request::Matches;
use super::values::Value;
use super::vocabulary::Flag;
use std::path::PathBuf;

/// What was read: each flag given, at its last occurrence, in the order of
/// those occurrences (as clap's matches keep them), and the flags read.
pub(super) struct Given {
    read: Vec<Read>,
    flags: Vec<&'static Flag>,
}

/// One flag's last occurrence.
struct Read {
    flag: &'static Flag,
    /// `None` for a switch.
    value: Option<String>,
    /// Its index among the arguments.
    position: usize,
}

/// Read `args` (each `--key` or `--key=value`; a key ends at the first `=`)
/// against `flags`. A flag given twice takes its last value.
pub(super) fn read(flags: Vec<&'static Flag>, args: &[String]) -> Result<Given, String> {
    let mut given = Given {
        read: Vec::new(),
        flags,
    };
    for (position, arg) in args.iter().enumerate() {
        let rest = arg.strip_prefix("--").unwrap_or(arg);
        let (name, value) = match rest.split_once('=') {
            Some((name, value)) => (name, Some(value)),
            None => (rest, None),
        };
        let Some(flag) = given.find(name) else {
            return Err(given.unknown(name));
        };
        let value = match (flag.parser, value) {
            (None, None) => None,
            (None, Some(value)) => {
                return Err(controls_escaped(&format!(
                    "unexpected value '{}' for '{}' found; no more were expected",
                    quoted(value),
                    display(flag)
                )));
            }
            (Some(_), None) => {
                return Err(format!(
                    "a value is required for '{}' but none was supplied",
                    display(flag)
                ));
            }
            (Some(parser), Some(value)) => {
                check(flag, parser, value)?;
                Some(value.to_string())
            }
        };
        given.read.retain(|r| r.flag.key != flag.key);
        given.read.push(Read {
            flag,
            value,
            position,
        });
    }
    given.together()?;
    Ok(given)
}

impl Given {
    /// The flag named `name`, by its long name or alias.
    fn find(&self, name: &str) -> Option<&'static Flag> {
        let named = |f: &&&'static Flag| f.key == name || f.alias == Some(name);
        self.flags.iter().find(named).copied()
    }

    fn last(&self, key: &str) -> Option<&Read> {
        self.read.iter().find(|r| r.flag.key == key)
    }

    /// clap's "unexpected argument" for a name no flag has, with the long
    /// name most like it (Jaro similarity above 0.7, the later of a tie).
    fn unknown(&self, name: &str) -> String {
        let mut line = format!(
            "unexpected argument '{}' found",
            quoted(&format!("--{name}"))
        );
        let longs = self
            .flags
            .iter()
            .flat_map(|f| std::iter::once(f.key).chain(f.alias));
        let mut best: Option<(f64, &str)> = None;
        for long in longs {
            let similarity = strsim::jaro(name, long);
            if similarity > 0.7 && best.is_none_or(|(b, _)| similarity >= b) {
                best = Some((similarity, long));
            }
        }
        if let Some((_, long)) = best {
            line.push_str(&format!(" (did you mean '--{long}'?)"));
        }
        controls_escaped(&line)
    }

    /// clap's checks of the flags given together, in its order: the first
    /// given (by last occurrence) that conflicts with another given, then a
    /// flag given without the one it needs.
    fn together(&self) -> Result<(), String> {
        let known = |key: &str| self.flags.iter().any(|f| f.key == key);
        let conflict =
            |a: &Flag, b: &Flag| a.conflicts_with == Some(b.key) || b.conflicts_with == Some(a.key);
        for r in &self.read {
            if let Some(other) = self.read.iter().find(|o| conflict(r.flag, o.flag)) {
                return Err(format!(
                    "the argument '{}' cannot be used with '{}'",
                    display(r.flag),
                    display(other.flag)
                ));
            }
        }
        // A needed flag may be missing where a flag given conflicts with it
        // (--white with --colour-space, which leaves it unread).
        let waived = |needed: &Flag| self.read.iter().any(|o| conflict(needed, o.flag));
        for r in &self.read {
            let needed = r.flag.requires.filter(|&k| known(k) && !self.given(k));
            let needed = needed.and_then(|k| self.find(k)).filter(|&f| !waived(f));
            if let Some(needed) = needed {
                return Err(format!(
                    "the following required arguments were not provided: {}",
                    display(needed)
                ));
            }
        }
        Ok(())
    }
}

impl Matches for Given {
    fn raw(&self, key: &str) -> Option<String> {
        match self.last(key) {
            Some(r) => r.value.clone(),
            None => {
                let flag = self.flags.iter().find(|f| f.key == key)?;
                flag.default
                    .filter(|_| flag.parser.is_some())
                    .map(String::from)
            }
        }
    }

    fn given(&self, key: &str) -> bool {
        self.last(key).is_some()
    }

    fn position(&self, key: &str) -> Option<usize> {
        self.last(key).map(|r| r.position)
    }

    fn file(&self, key: &str) -> Option<PathBuf> {
        let r = self.last(key)?;
        matches!(r.flag.parser, Some(Value::File))
            .then(|| r.value.as_deref().map(PathBuf::from))
            .flatten()
    }
}

/// `value` through `flag`'s parser: clap's "invalid value" error, naming the
/// names a [`Value::Names`] takes or giving a check's reason.
fn check(flag: &'static Flag, parser: Value, value: &str) -> Result<(), String> {
    let refused = |reason: String| {
        controls_escaped(&format!(
            "invalid value '{}' for '{}'{reason}",
            quoted(value),
            display(flag)
        ))
    };
    match parser {
        Value::Names(names) => {
            let names = names();
            if names.contains(&value) {
                return Ok(());
            }
            // As clap lists them: a name that is empty or has white space in quotes.
            let listed: Vec<String> = names
                .iter()
                .map(|n| {
                    if n.is_empty() || n.contains(char::is_whitespace) {
                        format!("{n:?}")
                    } else {
                        n.to_string()
                    }
                })
                .collect();
            Err(refused(format!(" (allowed: {})", listed.join(", "))))
        }
        Value::Checked { check, .. } => check(value).map_err(|e| refused(format!(": {e}"))),
        // clap's path parser refuses only an empty path, without a reason.
        Value::File if value.is_empty() => Err(refused(String::new())),
        Value::File | Value::Text => Ok(()),
    }
}

/// How clap names a flag in a message: `--key`, and ` <VALUE>` if it takes one.
fn display(flag: &Flag) -> String {
    match flag.parser {
        None => flag.long(),
        Some(_) => format!("{} <{}>", flag.long(), flag.value_name),
    }
}
