//! The searches and measurements that chose specgen's defaults: the spectral
//! method's placements (`spectral`), its temporal schemes (`frames`, `taa`),
//! the fitted frame orders (`strata`), the order sets are shown in (`order`),
//! the shrinking of sets (`blend`), the screen tiles (`lattice`), and the
//! playground's time to ready (`time-to-ready`). docs/spectral.md and
//! docs/playground.md quote their figures with the commands that print them.
//!
//! ```sh
//! cargo run -p specgen-research --release -- SUBCOMMAND [--flag value …]
//! cargo run -p specgen-research --release -- help
//! ```

mod blend;
mod common;
mod flags;
mod frames;
mod lattice;
mod order;
mod spectral;
mod strata;
mod taa;
mod time_to_ready;

use flags::{Flags, Kind};
use std::process::ExitCode;

/// A subcommand: its name, what it does, its flags and how it runs.
struct Subcommand {
    name: &'static str,
    about: &'static str,
    flags: &'static [(&'static str, Kind)],
    run: fn(&[String], &Flags) -> Result<(), String>,
}

const SUBCOMMANDS: &[Subcommand] = &[
    Subcommand {
        name: "spectral",
        about: "fit the spectral method's default placements",
        flags: spectral::FLAGS,
        run: spectral::run,
    },
    Subcommand {
        name: "frames",
        about: "measure the temporal schemes' frame averages",
        flags: frames::FLAGS,
        run: frames::run,
    },
    Subcommand {
        name: "taa",
        about: "measure the temporal schemes and tiles through the TAA model",
        flags: taa::FLAGS,
        run: taa::run,
    },
    Subcommand {
        name: "strata",
        about: "search the fitted frame orders (MODE: shifts, starts, sobol, classes, swaps, box, polish, mix)",
        flags: strata::FLAGS,
        run: strata::run,
    },
    Subcommand {
        name: "order",
        about: "search the order the sets are shown in",
        flags: order::FLAGS,
        run: order::run,
    },
    Subcommand {
        name: "blend",
        about: "shrink each set toward the sets' mean",
        flags: blend::FLAGS,
        run: blend::run,
    },
    Subcommand {
        name: "lattice",
        about: "measure rank-1 lattice tiles",
        flags: lattice::FLAGS,
        run: lattice::run,
    },
    Subcommand {
        name: "time-to-ready",
        about: "the playground's cold time to ready in headless Chromium",
        flags: time_to_ready::FLAGS,
        run: time_to_ready::run,
    },
];

fn usage() -> String {
    let mut out = String::from("usage: specgen-research SUBCOMMAND [MODE] [--flag value …]\n");
    for s in SUBCOMMANDS {
        let flags: Vec<String> = s.flags.iter().map(|(f, _)| format!("--{f}")).collect();
        out.push_str(&format!(
            "  {:<14} {}\n  {:<14} {}\n",
            s.name,
            s.about,
            "",
            flags.join(" ")
        ));
    }
    out
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(name) = args.first() else {
        eprint!("{}", usage());
        return ExitCode::from(2);
    };
    if name == "help" || name == "--help" {
        print!("{}", usage());
        return ExitCode::SUCCESS;
    }
    let Some(sub) = SUBCOMMANDS.iter().find(|s| s.name == name) else {
        let names: Vec<&str> = SUBCOMMANDS.iter().map(|s| s.name).collect();
        eprintln!(
            "unknown subcommand `{name}`; expected one of {}",
            names.join(", ")
        );
        return ExitCode::from(2);
    };
    // Words before the first flag are the subcommand's modes (strata's MODE).
    let rest = &args[1..];
    let at = rest
        .iter()
        .position(|a| a.starts_with("--"))
        .unwrap_or(rest.len());
    // Only strata takes a MODE: a word anywhere else is an old positional
    // argument, refused rather than ignored.
    let modes = &rest[..at];
    let result = if sub.name != "strata" && !modes.is_empty() {
        Err(format!(
            "`{}` is not a flag; this subcommand takes only named flags",
            modes[0]
        ))
    } else {
        Flags::parse(&rest[at..], sub.flags).and_then(|flags| (sub.run)(modes, &flags))
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("specgen-research {}: {message}", sub.name);
            ExitCode::from(2)
        }
    }
}
