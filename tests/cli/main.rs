//! The command line and the judge behind its subcommands: flags and
//! refusals (`cli`), `--output` semantics (`output`), `--layout` and
//! `--data` (`layout`), `specgen eval`'s pinned figures (`eval`), pictures
//! (`preview`), the spectral method against its promises (`spectral`), and
//! random argument vectors through the library's parser (`args_proptest`).

#[path = "../common/mod.rs"]
mod common;

mod args_proptest;
mod cli;
mod eval;
mod layout;
mod output;
mod preview;
// The spectral method's tuning knobs are `specgen::experimental`, which the research
// feature gives; a root `cargo test` unifies it in through the research crate.
#[cfg(feature = "research")]
mod spectral;
