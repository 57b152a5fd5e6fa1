//! The `specgen` command: parse flags, build the table, write it out.

mod cli;
mod message;
mod output;
mod pictures;
mod report;

use clap::error::ErrorKind;
use clap::{CommandFactory, FromArgMatches};
use cli::Cli;
use message::{describe, one_line};
use specgen::emit::{EmitOptions, emit_frames};
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

/// Exit status for every refused input.
const USAGE_ERROR: u8 = 2;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("specgen: {message}");
            ExitCode::from(USAGE_ERROR)
        }
    }
}

fn run() -> Result<(), String> {
    let matches = match Cli::command().try_get_matches() {
        Ok(m) => m,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            // Help and version go to stdout with status 0.
            e.exit()
        }
        Err(e) => return Err(one_line(&e)),
    };
    let cli = Cli::from_arg_matches(&matches).map_err(|e| one_line(&e))?;
    if let Some(cli::Command::Eval(args)) = &cli.command {
        let sub = matches
            .subcommand_matches("eval")
            .expect("the eval subcommand matched");
        let config = args.generation.config(sub).map_err(|e| describe(&e))?;
        let text = report::eval(&config, args).map_err(|e| describe(&e))?;
        return write_output(args.output.as_deref(), &text);
    }
    match &cli.command {
        Some(cli::Command::Plot(args)) => return pictures::plot(args, &matches),
        Some(cli::Command::Preview(args)) => return pictures::preview(args, &matches),
        _ => {}
    }
    if cli.list_materials {
        return write_output(None, &report::materials());
    }
    let config = cli.generation.config(&matches).map_err(|e| describe(&e))?;
    let frames = specgen::generate_frames(&config).map_err(|e| describe(&e))?;
    let options = EmitOptions {
        debug: cli.debug,
        snippet: cli.snippet,
    };
    let text = emit_frames(&frames, cli.format, options);
    write_output(cli.output.as_deref(), &text)
}

/// Write `text` to `path` atomically, or to standard output.
fn write_output(path: Option<&Path>, text: &str) -> Result<(), String> {
    match path {
        Some(path) => output::write_atomically(path, text.as_bytes()),
        None => {
            let mut stdout = std::io::stdout().lock();
            match stdout
                .write_all(text.as_bytes())
                .and_then(|()| stdout.flush())
            {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    Err(format!("cannot write to standard output: {e}"))
                }
                _ => Ok(()),
            }
        }
    }
}
