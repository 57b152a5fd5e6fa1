//! Random argument vectors and options objects through the library's parser
//! (`specgen::cli`), the configuration, generation and every emitter, on the
//! stable toolchain: the invariants the fuzz targets check (see
//! docs/testing.md and specgen-invariants).

use proptest::prelude::*;
use specgen_invariants::{check_args, check_options, words};

fn run(args: Vec<String>) {
    check_args(std::iter::once("specgen".to_string()).chain(args));
}

/// The options object's keys, and a few that are not.
fn keys() -> Vec<String> {
    let flags = specgen::cli::flags(specgen::cli::Scope::Options).map(|f| f.key.to_string());
    flags
        .chain(["samples", "output", "bogus", ""].map(String::from))
        .collect()
}

/// Values: the vocabulary's words (its names and specgen_invariants::VALUES)
/// and the switches' spellings.
fn values() -> Vec<String> {
    let mut values = words();
    values.extend(["true", "false"].map(String::from));
    values
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn vocabulary_vectors_keep_the_invariants(
        args in proptest::collection::vec(proptest::sample::select(words()), 0..10)
    ) {
        run(args);
    }

    #[test]
    fn arbitrary_strings_keep_the_invariants(
        words in proptest::collection::vec("(-{1,2}[a-z-]{0,12}|[0-9.e+-]{0,8}|\\PC{0,6})", 0..8)
    ) {
        run(words);
    }

    #[test]
    fn options_objects_keep_the_invariants(
        pairs in proptest::collection::vec(
            (proptest::sample::select(keys()), proptest::sample::select(values())),
            0..8,
        )
    ) {
        check_options(pairs);
    }
}

#[test]
fn the_layout_flags_keep_the_invariants() {
    // Past a limit the table's args alone would ask for the buffer form
    // without its file; read back with the layout they resolved to, they
    // give the same request.
    let large = ["--n", "16", "--method", "spectral", "--frames", "128"];
    for extra in [
        &["-f", "wgsl", "--layout", "constants"][..],
        &["-f", "glsl", "--data", "table.bin"],
        &["-f", "hlsl", "--layout", "buffer", "--data", "table.bin"],
        &["-f", "wgsl"],
    ] {
        run(large.iter().chain(extra).map(|s| s.to_string()).collect());
    }
}
