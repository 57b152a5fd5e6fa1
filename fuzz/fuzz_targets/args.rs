//! Argument vectors through the binary's parser, the configuration, generation
//! and every emitter: no panic, one-line refusals, finite numbers, Σ K_n = I.

#![no_main]

#[path = "../common/mod.rs"]
mod common;

use clap::{CommandFactory, FromArgMatches};
use common::cli::{Cli, Command};
use common::{argv, assert_one_line, check_config, refused};
use libfuzzer_sys::fuzz_target;
use specgen::emit::EmitOptions;

fuzz_target!(|data: &[u8]| {
    let matches = match Cli::command().try_get_matches_from(argv(data)) {
        Ok(m) => m,
        Err(e) => return assert_one_line(&common::message::one_line(&e)),
    };
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(cli) => cli,
        Err(e) => return assert_one_line(&common::message::one_line(&e)),
    };
    let (generation, sub) = match &cli.command {
        None => (&cli.generation, &matches),
        Some(Command::Eval(a)) => (&a.generation, matches.subcommand_matches("eval").unwrap()),
        Some(Command::Plot(a)) => (&a.generation, matches.subcommand_matches("plot").unwrap()),
        Some(Command::Preview(a)) => (
            &a.generation,
            matches.subcommand_matches("preview").unwrap(),
        ),
    };
    match generation.config(sub) {
        Ok(config) => check_config(
            &config,
            EmitOptions {
                debug: cli.debug,
                snippet: cli.snippet,
            },
        ),
        Err(e) => refused(&e),
    }
});
