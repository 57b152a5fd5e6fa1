//! Random argument vectors through the binary's own parser (its source,
//! included), the configuration, generation and every emitter, on the stable
//! toolchain: the invariants the fuzz targets check (see docs/testing.md).

#[path = "../fuzz/common/mod.rs"]
#[allow(dead_code)]
mod common;

use common::check_args;
use proptest::prelude::*;

/// Flags and values, valid and not, that the vectors are drawn from.
const WORDS: &[&str] = &[
    "-n",
    "3",
    "4",
    "8",
    "1024",
    "1025",
    "-1",
    "0",
    "4\n5",
    "-m",
    "fraunhofer",
    "gaussian",
    "linear",
    "-s",
    "-e",
    "--min",
    "--max",
    "1",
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
    "-p",
    "cauchy",
    "--cmf",
    "wyman",
    "cie1931",
    "cie1931-5nm",
    "cie2015-2",
    "cie2015-10",
    "cie1964",
    "-l",
    "-a",
    "--method",
    "spectral",
    "diagonal",
    "--material",
    "N-BK7",
    "diamond",
    "water",
    "PMMA",
    "fused quartz",
    "--frames",
    "2",
    "16",
    "--basis",
    "fitted",
    "mallett2019",
    "-c",
    "--reference-line",
    "d",
    "D",
    "-f",
    "text",
    "glsl",
    "cpp",
    "json",
    "wgsl",
    "hlsl",
    "msl",
    "rust",
    "-d",
    "--snippet",
    "--list-materials",
    "eval",
    "plot",
    "preview",
    "--patch",
    "--phase",
    "0.5",
    "--size",
    "64x64",
    "16x16",
    "--spread",
    "--compare",
    "-n 8 --method spectral",
    "--",
    "-",
    "é",
    "",
];

fn run(args: Vec<String>) {
    check_args(std::iter::once("specgen".to_string()).chain(args));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn vocabulary_vectors_keep_the_invariants(
        words in proptest::collection::vec(proptest::sample::select(WORDS), 0..10)
    ) {
        run(words.into_iter().map(String::from).collect());
    }

    #[test]
    fn arbitrary_strings_keep_the_invariants(
        words in proptest::collection::vec("(-{1,2}[a-z-]{0,12}|[0-9.e+-]{0,8}|\\PC{0,6})", 0..8)
    ) {
        run(words);
    }
}
