//! Argument vectors through the binary's parser, the configuration, generation
//! and every emitter: no panic, one-line refusals, finite numbers, Σ K_n = I.

#![no_main]

#[path = "../common/mod.rs"]
mod common;

use common::{argv, check_args};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| check_args(argv(data)));
