//! What every command line and options object specgen accepts keeps, and
//! what every refusal looks like: the fuzz targets (`fuzz/`) and, on the
//! stable toolchain, `tests/cli/args_proptest.rs` run the library's own parser
//! (`specgen::cli`) through these checks.
//!
//! - a refusal is one non-empty line;
//! - an accepted configuration generates finite tables whose matrices sum to
//!   the identity unless the diagonal method keeps its raw weights, and every
//!   emitter writes them (JSON that parses, no `inf` or `NaN`);
//! - the table's [`TableRequest::args`] ask for the same table again;
//! - a picture's size and spread are drawable, and `compare`'s working space valid.

use specgen::Choice;
use specgen::cli::{self, Request, Stop, TableRequest};
use specgen::emit::buffer::Layout;
use specgen::emit::{EmitOptions, Format, write_frames};
use specgen::judge::preview::{check_size, check_spread};
use specgen::{Config, Frames, Mat3};
use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;

/// Most samples (N · M) a configuration is generated and emitted with: larger
/// ones are valid but slow, and their paths are the same.
pub const MAX_ENTRIES: usize = 8192;

/// Values worth trying beside the vocabulary's own names: bounds, just beyond
/// them, non-numbers, quoting, a value that is a line break.
pub const VALUES: &[&str] = &[
    "3",
    "4",
    "8",
    "1024",
    "1025",
    "-1",
    "0",
    "4\n5",
    "1",
    "2",
    "16",
    "1e-20",
    "5e-324",
    "174.9",
    "226",
    "380",
    "420",
    "680",
    "700",
    "780",
    "1e5",
    "1e308",
    "nan",
    "inf",
    "0.5",
    "64x64",
    "16x16",
    "0.68,0.32,0.265,0.69,0.15,0.06",
    "0.3127,0.329",
    "0,0,0,0,0,0",
    "fused quartz",
    "-n 8 --method spectral",
    "--",
    "-",
    "é",
    "",
];

/// The words a command line is made of: every flag as `--help` spells it
/// (long, short, alias), every name a flag takes, the subcommands, then
/// [`VALUES`].
pub fn words() -> Vec<String> {
    let mut words: Vec<String> = ["eval", "plot", "preview", "compare"]
        .map(String::from)
        .into();
    for flag in cli::FLAGS {
        words.push(flag.long());
        words.extend(flag.short.map(|c| format!("-{c}")));
        words.extend(flag.alias.map(|a| format!("--{a}")));
        words.extend(flag.choices().unwrap_or_default());
        words.extend(flag.default.map(String::from));
    }
    words.extend(VALUES.iter().map(|v| v.to_string()));
    words.sort();
    words.dedup();
    words
}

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

/// The options object in `data`: pairs separated by NUL bytes, each
/// `key=value`; a pair whose first byte is below 0x20 names the options'
/// flag of that index, its value the rest.
pub fn pairs(data: &[u8]) -> Vec<(String, String)> {
    let keys: Vec<&str> = cli::flags(cli::Scope::Options).map(|f| f.key).collect();
    data.split(|&b| b == 0)
        .map(|item| match item.split_first() {
            Some((&i, rest)) if i < 0x20 => (
                keys[i as usize % keys.len()].to_string(),
                String::from_utf8_lossy(rest).into_owned(),
            ),
            _ => {
                let text = String::from_utf8_lossy(item);
                let (k, v) = text.split_once('=').unwrap_or((&text, ""));
                (k.to_string(), v.to_string())
            }
        })
        .collect()
}

/// An argument vector (program name first) through the parser, the
/// configuration, generation and every emitter.
pub fn check_args<T: Into<OsString> + Clone>(argv: impl IntoIterator<Item = T>) {
    match cli::parse(argv) {
        Err(Stop::Help { text, styled }) => assert!(!text.is_empty() && !styled.is_empty()),
        Err(Stop::Refused(line)) => assert_one_line(&line),
        Ok(Request::Table(table)) => check_table(&table),
        Ok(Request::ListMaterials { format, .. }) => {
            assert!(matches!(format, Format::Text | Format::Json))
        }
        Ok(Request::Eval(eval)) => check_config(&eval.config, EmitOptions::default()),
        Ok(Request::Plot(plot)) => {
            let side = |v: u32| (64..=8192).contains(&v);
            assert!(side(plot.size.0) && side(plot.size.1), "{:?}", plot.size);
            check_config(&plot.config, EmitOptions::default());
        }
        Ok(Request::Preview(preview)) => {
            check_size(preview.options.size).expect("parsed sizes are drawable");
            check_spread(preview.options.spread_px).expect("parsed spreads are valid");
            for config in std::iter::once(&preview.config).chain(&preview.compare) {
                check_config(config, EmitOptions::default());
            }
        }
        // The images are read only when the command runs; the space is resolved here.
        Ok(Request::Compare(compare)) => compare
            .colour_space
            .validate()
            .expect("a named working space is valid"),
    }
}

/// An options object through [`cli::options`] and what follows; clap reads
/// the same arguments the same way (`cli::options_by_clap`).
pub fn check_options<K: AsRef<str>, V: AsRef<str>>(pairs: impl IntoIterator<Item = (K, V)>) {
    let pairs: Vec<(K, V)> = pairs.into_iter().collect();
    let read = || pairs.iter().map(|(k, v)| (k.as_ref(), v.as_ref()));
    let got = cli::options(read());
    assert_eq!(
        got,
        cli::options_by_clap(read()),
        "{:?}",
        read().collect::<Vec<_>>()
    );
    match got {
        Ok(table) => check_table(&table),
        Err(line) => assert_one_line(&line),
    }
}

/// A table request, and its [`TableRequest::args`] read back with the
/// layout it resolved to (the args name no file, and the buffer form needs
/// `--data`).
fn check_table(table: &TableRequest) {
    let layout = match &table.data {
        Some(data) => vec![
            "--layout".to_string(),
            "buffer".to_string(),
            "--data".to_string(),
            data.to_string_lossy().into_owned(),
        ],
        None => vec!["--layout".to_string(), "constants".to_string()],
    };
    let again = std::iter::once("specgen")
        .chain(table.args.iter().map(String::as_str))
        .chain(layout.iter().map(String::as_str));
    match cli::parse(again) {
        Ok(Request::Table(same)) => {
            assert_eq!(same.config, table.config, "{:?}", table.args);
            // The options hold the resolved layout.
            assert_eq!((same.format, same.options), (table.format, table.options));
            assert_eq!(same.data, table.data);
        }
        other => panic!("{:?} read back as {other:?}", table.args),
    }
    // Every format writes the constants; the buffer form is one format's.
    let constants = EmitOptions {
        layout: Layout::Constants,
        ..table.options
    };
    check_config(&table.config, constants);
}

/// A message the command line prints must be one line.
pub fn assert_one_line(message: &str) {
    assert!(!message.is_empty(), "empty message");
    assert!(
        !message.contains('\n') && !message.contains('\r'),
        "not one line: {message:?}"
    );
}

/// Generate `config` if small enough, and check what comes out: finite
/// numbers, Σ K_n = I unless uncorrected, every emitter writing it.
pub fn check_config(config: &Config, options: EmitOptions) {
    if config.samples * config.method.frames() > MAX_ENTRIES {
        if let Err(e) = config.validate() {
            assert_one_line(&cli::describe(&e));
        }
        return;
    }
    match specgen::generate_frames(config) {
        Ok(frames) => check_frames(&frames, options),
        Err(e) => assert_one_line(&cli::describe(&e)),
    }
}

/// The invariants of a generated sequence.
pub fn check_frames(frames: &Frames, options: EmitOptions) {
    for table in frames {
        table.check_finite().expect("generated tables are finite");
        if table.config.method.corrected() {
            let diff = table.sum.max_abs_diff(&Mat3::IDENTITY);
            assert!(diff < 1e-5, "Σ K_n is {:?}, {diff} from I", table.sum);
        }
    }
    for &format in Format::ALL {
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
