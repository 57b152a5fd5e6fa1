//! Options objects (the playground's address, a JavaScript package's
//! options) through `specgen::cli::options`: keys drawn from the flag
//! vocabulary or raw, any values.

#![no_main]

use libfuzzer_sys::fuzz_target;
use specgen_invariants::{check_options, pairs};

fuzz_target!(|data: &[u8]| check_options(pairs(data)));
