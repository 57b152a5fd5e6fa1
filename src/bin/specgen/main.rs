//! The `specgen` command: parse flags, build the table, write it out.

mod compare;
mod interrupt;
mod output;
mod pictures;
mod report;

use output::Output;
use specgen::cli::{Request, Stop, describe};
use specgen::emit::buffer;
use specgen::emit::{Format, write_frames};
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
    let request = match specgen::cli::parse(std::env::args_os()) {
        Ok(request) => request,
        // Help and version go to stdout with status 0, unless they cannot.
        Err(Stop::Help { text, styled }) => {
            return print_help(if std::io::stdout().is_terminal() {
                &styled
            } else {
                &text
            });
        }
        Err(Stop::Refused(message)) => return Err(message),
    };
    match request {
        Request::Table(r) => {
            let output = Output::open(r.output.as_deref())?;
            let data = match &r.data {
                Some(path) => Some(Output::open_as("--data", Some(path))?),
                None => None,
            };
            if data.as_ref().is_some_and(|d| d.same_file(&output)) {
                return Err("invalid --data: it names the same file as --output".to_string());
            }
            let frames = specgen::generate_frames(&r.config).map_err(|e| describe(&e))?;
            if let Some(data) = data {
                // Given exactly for the buffer form. Both files are checked
                // before any work; the data first, so that the code never
                // names numbers that are not written.
                data.write_bytes(&buffer::data(&frames))?;
            }
            output.write(|w| write_frames(&frames, r.format, r.options, w))
        }
        Request::ListMaterials { format, output } => {
            let output = Output::open(output.as_deref())?;
            let text = match format {
                Format::Json => report::materials_json(),
                _ => report::materials(),
            };
            output.write_bytes(text.as_bytes())
        }
        Request::Eval(r) => {
            let output = Output::open(r.output.as_deref())?;
            let text = report::eval(&r).map_err(|e| describe(&e))?;
            output.write_bytes(text.as_bytes())
        }
        Request::Plot(r) => pictures::plot(&r),
        Request::Preview(r) => pictures::preview(&r),
        Request::Compare(r) => compare::compare(&r),
    }
}

/// `--help` or `--version` on standard output; a failed write is an error.
fn print_help(text: &str) -> Result<(), String> {
    let mut stdout = std::io::stdout().lock();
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
