//! What the fuzz targets share: the binary's own flag definitions, included
//! from its source, and the invariants every accepted configuration keeps.

#[path = "../../src/bin/specgen/cli.rs"]
#[allow(dead_code)]
pub mod cli;
#[path = "../../src/bin/specgen/message.rs"]
#[allow(dead_code)]
pub mod message;

use clap::{CommandFactory, FromArgMatches};
use cli::{Cli, Command};
use specgen::emit::{EmitOptions, Format, write_frames};
use specgen::{Config, Frames, Mat3};
use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;

/// Most samples (N · M) a fuzzed configuration is generated and emitted with:
/// larger ones are valid but slow, and their paths are the same.
pub const MAX_ENTRIES: usize = 8192;

/// The argument vector in `data`: arguments separated by NUL bytes, any other
/// bytes (invalid UTF-8 included) kept, after the program name.
pub fn argv(data: &[u8]) -> Vec<OsString> {
    std::iter::once(OsString::from("specgen"))
        .chain(
            data.split(|&b| b == 0)
                .map(|a| OsString::from_vec(a.to_vec())),
        )
        .collect()
}

/// An argument vector (program name first) through the binary's parser, its
/// configuration, generation and every emitter: refusals are one line, and
/// what is accepted keeps [`check_config`]'s invariants.
pub fn check_args<T: Into<OsString> + Clone>(argv: impl IntoIterator<Item = T>) {
    let matches = match Cli::command().try_get_matches_from(argv) {
        Ok(m) => m,
        Err(e) => return assert_one_line(&message::one_line(&e)),
    };
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(cli) => cli,
        Err(e) => return assert_one_line(&message::one_line(&e)),
    };
    let (generation, sub) = match &cli.command {
        None => (&cli.generation, &matches),
        Some(Command::Eval(a)) => (&a.generation, matches.subcommand_matches("eval").unwrap()),
        Some(Command::Plot(a)) => (&a.generation, matches.subcommand_matches("plot").unwrap()),
        Some(Command::Preview(a)) => {
            if let Some(flags) = &a.compare {
                if let Err(m) = cli::compare_config(flags) {
                    assert_one_line(&m);
                }
            }
            (
                &a.generation,
                matches.subcommand_matches("preview").unwrap(),
            )
        }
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
}

/// A message the command line prints must be one line.
pub fn assert_one_line(message: &str) {
    assert!(!message.is_empty(), "empty message");
    assert!(
        !message.contains('\n') && !message.contains('\r'),
        "not one line: {message:?}"
    );
}

/// A library refusal as the binary words it.
pub fn refused(e: &specgen::Error) {
    assert_one_line(&message::describe(e));
}

/// Generate `config` if small enough, and check what comes out: finite
/// numbers, Σ K_n = I unless uncorrected, every emitter writing it.
pub fn check_config(config: &Config, options: EmitOptions) {
    if config.samples * config.frames > MAX_ENTRIES {
        if let Err(e) = config.validate() {
            refused(&e);
        }
        return;
    }
    let frames = match specgen::generate_frames(config) {
        Ok(frames) => frames,
        Err(e) => return refused(&e),
    };
    check_frames(&frames, options);
}

/// The invariants of a generated sequence.
pub fn check_frames(frames: &Frames, options: EmitOptions) {
    for table in frames {
        table.check_finite().expect("generated tables are finite");
        if table.config.correct {
            let diff = table.sum.max_abs_diff(&Mat3::IDENTITY);
            assert!(diff < 1e-5, "Σ K_n is {:?}, {diff} from I", table.sum);
        }
    }
    for format in Format::ALL {
        let mut out = Vec::new();
        write_frames(frames, format, options, &mut out).expect("a generated table is written");
        let text = String::from_utf8(out).expect("UTF-8");
        if format == Format::Json {
            let v: serde_json::Value = serde_json::from_str(&text).expect("JSON parses");
            assert!(v.get("config").is_some());
        }
        for word in text.split(|c: char| !c.is_ascii_alphanumeric()) {
            assert!(
                !matches!(word, "inf" | "NaN" | "nan"),
                "{}: {word}",
                format.name()
            );
        }
    }
}
