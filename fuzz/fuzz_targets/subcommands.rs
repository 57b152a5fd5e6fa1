//! `eval`, `plot`, `preview` and `compare` flags: parsing, `--compare`'s own flags, the
//! configurations and the picture options they describe.

#![no_main]

use libfuzzer_sys::fuzz_target;
use specgen_invariants::{argv, check_args};

const SUBCOMMANDS: [&str; 4] = ["eval", "plot", "preview", "compare"];

fuzz_target!(|data: &[u8]| {
    let Some((&which, rest)) = data.split_first() else {
        return;
    };
    let mut args = argv(rest);
    args.insert(1, SUBCOMMANDS[which as usize % SUBCOMMANDS.len()].into());
    check_args(args);
});
