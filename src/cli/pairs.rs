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

use super::args::{Args, Occurrence};
use super::message::{controls_escaped, quoted};
use super::values::Value;
use super::vocabulary::Flag;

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
            (None | Some(Value::Switch(_)), None) => None,
            (None | Some(Value::Switch(_)), Some(value)) => {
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
                parser.admits(value).map_err(|reason| {
                    controls_escaped(&format!(
                        "invalid value '{}' for '{}'{reason}",
                        quoted(value),
                        display(flag)
                    ))
                })?;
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
            let needed = r
                .flag
                .requires
                .filter(|&k| known(k) && self.last(k).is_none());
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

impl Given {
    /// The typed fields the flags read write ([`Args::bind`]).
    pub(super) fn bind(self) -> Args {
        let occurrences = self.read.into_iter().map(|r| Occurrence {
            flag: r.flag,
            value: r.value.map(Into::into),
            position: r.position,
        });
        Args::bind(&self.flags, occurrences.collect())
    }

    /// The value `flag` was given, else its default (`None` for a switch).
    pub(super) fn raw(&self, flag: &Flag) -> Option<&str> {
        match self.last(flag.key) {
            Some(r) => r.value.as_deref(),
            None => flag.default.filter(|_| flag.parser.is_some()),
        }
    }
}

/// How clap names a flag in a message: `--key`, and ` <VALUE>` if it takes one.
fn display(flag: &Flag) -> String {
    match flag.parser {
        None | Some(Value::Switch(_)) => flag.long(),
        Some(_) => format!("{} <{}>", flag.long(), flag.value_name),
    }
}
