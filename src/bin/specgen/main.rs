//! The `specgen` command: parse flags, build the table, write it out.

mod cli;
mod interrupt;
mod message;
mod output;
mod pictures;
mod report;

use clap::error::ErrorKind;
use clap::{CommandFactory, FromArgMatches};
use cli::Cli;
use message::{describe, one_line};
use output::Output;
use specgen::emit::{EmitOptions, Format, write_frames};
use std::io::{IsTerminal, Write};
use std::process::ExitCode;

/// Exit status for every refused input and failed write.
const USAGE_ERROR: u8 = 2;

fn main() -> ExitCode {
    interrupt::install();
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
            // Help and version go to stdout with status 0, unless they cannot.
            return print_help(&e);
        }
        Err(e) => return Err(one_line(&e)),
    };
    let cli = Cli::from_arg_matches(&matches).map_err(|e| one_line(&e))?;
    if let Some(cli::Command::Eval(args)) = &cli.command {
        let sub = matches
            .subcommand_matches("eval")
            .expect("the eval subcommand matched");
        let output = Output::open(args.output.as_deref())?;
        let config = args.generation.config(sub).map_err(|e| describe(&e))?;
        let text = report::eval(&config, args).map_err(|e| describe(&e))?;
        return output.write_bytes(text.as_bytes());
    }
    match &cli.command {
        Some(cli::Command::Plot(args)) => return pictures::plot(args, &matches),
        Some(cli::Command::Preview(args)) => return pictures::preview(args, &matches),
        _ => {}
    }
    let output = Output::open(cli.output.as_deref())?;
    if cli.list_materials {
        let text = match cli.format {
            Format::Text => report::materials(),
            Format::Json => report::materials_json(),
            other => {
                return Err(format!(
                    "invalid --format for --list-materials: '{}' (allowed: text, json)",
                    other.name()
                ));
            }
        };
        return output.write_bytes(text.as_bytes());
    }
    let config = cli.generation.config(&matches).map_err(|e| describe(&e))?;
    let frames = specgen::generate_frames(&config).map_err(|e| describe(&e))?;
    let options = EmitOptions {
        debug: cli.debug,
        snippet: cli.snippet,
    };
    output.write(|w| write_frames(&frames, cli.format, options, w))
}

/// `--help` or `--version` on standard output; a failed write is an error.
fn print_help(e: &clap::Error) -> Result<(), String> {
    let stdout = std::io::stdout();
    let text = if stdout.is_terminal() {
        e.render().ansi().to_string()
    } else {
        e.render().to_string()
    };
    let mut stdout = stdout.lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(format!(
            "cannot write to standard output: {}",
            output::plain(&e)
        )),
        _ => Ok(()),
    }
}
