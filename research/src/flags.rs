//! Named flags, `--name value` or a bare `--switch`: every subcommand declares
//! the flags it reads, so that a misspelt one is refused instead of ignored.

use std::collections::BTreeMap;
use std::str::FromStr;

/// The flags given to one subcommand.
#[derive(Debug, Default)]
pub(crate) struct Flags {
    values: BTreeMap<String, Vec<String>>,
}

/// How a flag is read: with a value after it, or as a bare switch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    Value,
    Switch,
}

impl Flags {
    /// Read `args` against `known`, the subcommand's flags.
    pub(crate) fn parse(args: &[String], known: &[(&str, Kind)]) -> Result<Flags, String> {
        let mut flags = Flags::default();
        let mut rest = args.iter();
        while let Some(arg) = rest.next() {
            let name = arg
                .strip_prefix("--")
                .ok_or_else(|| format!("`{arg}` is not a flag (flags start with --)"))?;
            let Some(&(_, kind)) = known.iter().find(|(k, _)| *k == name) else {
                let names: Vec<String> = known.iter().map(|(k, _)| format!("--{k}")).collect();
                return Err(format!(
                    "unknown flag `--{name}`; this subcommand takes {}",
                    if names.is_empty() {
                        "no flags".to_string()
                    } else {
                        names.join(", ")
                    }
                ));
            };
            let value = match kind {
                Kind::Switch => String::new(),
                Kind::Value => rest
                    .next()
                    .filter(|v| !v.starts_with("--"))
                    .ok_or_else(|| format!("`--{name}` needs a value"))?
                    .clone(),
            };
            flags
                .values
                .entry(name.to_string())
                .or_default()
                .push(value);
        }
        Ok(flags)
    }

    /// Whether switch `name` was given.
    pub(crate) fn switch(&self, name: &str) -> bool {
        self.values.contains_key(name)
    }

    /// The last value of `name`, parsed, or `unset`.
    pub(crate) fn get<T: FromStr>(&self, name: &str, unset: T) -> Result<T, String> {
        match self.values.get(name).and_then(|v| v.last()) {
            None => Ok(unset),
            Some(v) => v
                .parse()
                .map_err(|_| format!("`--{name} {v}` is not a valid value")),
        }
    }

    /// Every value of `name` in the order given (a flag may repeat).
    pub(crate) fn all(&self, name: &str) -> &[String] {
        self.values.get(name).map_or(&[], Vec::as_slice)
    }

    /// The comma-separated list of `name`, parsed, or `unset`.
    pub(crate) fn list<T: FromStr>(&self, name: &str, unset: Vec<T>) -> Result<Vec<T>, String> {
        match self.values.get(name).and_then(|v| v.last()) {
            None => Ok(unset),
            Some(v) => v
                .split(',')
                .map(|s| {
                    s.trim()
                        .parse()
                        .map_err(|_| format!("`{s}` in `--{name} {v}` is not a valid value"))
                })
                .collect(),
        }
    }

    /// The value of `name` read by `pick` among `choices` (name, value), or `unset`.
    pub(crate) fn choice<T: Copy>(
        &self,
        name: &str,
        choices: &[(&str, T)],
        unset: T,
    ) -> Result<T, String> {
        match self.values.get(name).and_then(|v| v.last()) {
            None => Ok(unset),
            Some(v) => choices
                .iter()
                .find(|(c, _)| c == v)
                .map(|&(_, t)| t)
                .ok_or_else(|| {
                    let names: Vec<&str> = choices.iter().map(|(c, _)| *c).collect();
                    format!("`--{name} {v}`: expected one of {}", names.join(", "))
                }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(str::to_string).collect()
    }

    const KNOWN: &[(&str, Kind)] = &[
        ("n", Kind::Value),
        ("write", Kind::Switch),
        ("tile", Kind::Value),
    ];

    #[test]
    fn values_switches_lists_and_repeats_are_read_by_name() {
        let f = Flags::parse(&args("--n 4,8 --write --tile 1,6 --tile 3,7"), KNOWN).unwrap();
        assert_eq!(f.list::<usize>("n", vec![]).unwrap(), [4, 8]);
        assert!(f.switch("write"));
        assert_eq!(f.all("tile"), ["1,6", "3,7"]);
        assert_eq!(f.get("missing", 3).unwrap(), 3);
        assert_eq!(f.choice("n", &[("4,8", 1), ("2", 2)], 0).unwrap(), 1);
    }

    #[test]
    fn a_misspelt_flag_a_missing_value_and_a_bad_number_are_refused() {
        let e = Flags::parse(&args("--nn 4"), KNOWN).unwrap_err();
        assert_eq!(
            e,
            "unknown flag `--nn`; this subcommand takes --n, --write, --tile"
        );
        assert_eq!(
            Flags::parse(&args("--n"), KNOWN).unwrap_err(),
            "`--n` needs a value"
        );
        assert_eq!(
            Flags::parse(&args("4"), KNOWN).unwrap_err(),
            "`4` is not a flag (flags start with --)"
        );
        let f = Flags::parse(&args("--n x"), KNOWN).unwrap();
        assert_eq!(
            f.get::<usize>("n", 0).unwrap_err(),
            "`--n x` is not a valid value"
        );
        assert_eq!(
            f.choice("n", &[("a", 1)], 0).unwrap_err(),
            "`--n x`: expected one of a"
        );
    }
}
