//! Argument vectors through the library's parser, the configuration,
//! generation and every emitter: no panic, one-line refusals, finite numbers,
//! Σ K_n = I (see specgen-invariants).

#![no_main]

use libfuzzer_sys::fuzz_target;
use specgen_invariants::{argv, check_args};

fuzz_target!(|data: &[u8]| check_args(argv(data)));
