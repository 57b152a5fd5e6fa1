//! `eval`, `plot` and `preview` flags: parsing, `--compare`'s own flags, the
//! configurations and the picture options they describe.

#![no_main]

#[path = "../common/mod.rs"]
#[allow(dead_code)]
mod common;

use clap::{CommandFactory, FromArgMatches};
use common::cli::{Cli, Command, compare_config};
use common::{argv, assert_one_line, check_config, refused};
use libfuzzer_sys::fuzz_target;
use specgen::emit::EmitOptions;
use specgen::judge::preview::{check_size, check_spread};

const SUBCOMMANDS: [&str; 3] = ["eval", "plot", "preview"];

fuzz_target!(|data: &[u8]| {
    let Some((&which, rest)) = data.split_first() else {
        return;
    };
    let mut args = argv(rest);
    args.insert(1, SUBCOMMANDS[which as usize % 3].into());
    let matches = match Cli::command().try_get_matches_from(args) {
        Ok(m) => m,
        Err(e) => return assert_one_line(&common::message::one_line(&e)),
    };
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(cli) => cli,
        Err(e) => return assert_one_line(&common::message::one_line(&e)),
    };
    let (name, generation) = match &cli.command {
        Some(Command::Eval(a)) => ("eval", &a.generation),
        Some(Command::Plot(a)) => {
            assert!((64..=8192).contains(&a.size.0) && (64..=8192).contains(&a.size.1));
            ("plot", &a.generation)
        }
        Some(Command::Preview(a)) => {
            if let Some((w, h)) = a.size {
                check_size((w, h)).expect("parsed sizes are drawable");
            }
            check_spread(a.spread).expect("parsed spreads are valid");
            if let Some(flags) = &a.compare {
                match compare_config(flags) {
                    Ok(config) => check_config(&config, EmitOptions::default()),
                    Err(message) => assert_one_line(&message),
                }
            }
            ("preview", &a.generation)
        }
        None => return,
    };
    match generation.config(matches.subcommand_matches(name).unwrap()) {
        Ok(config) => check_config(&config, EmitOptions::default()),
        Err(e) => refused(&e),
    }
});
