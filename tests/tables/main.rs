//! What the library computes and writes, judged by its outputs: the
//! reference tool's outputs byte for byte (`golden`), every code format's
//! text (`snapshots`, insta), properties over random configurations
//! (`properties`), inputs that once crashed or printed non-finite numbers
//! (`robust`) and the working colour spaces against published matrices
//! (`colour_spaces`). Mutation testing (.cargo/mutants.toml) runs this
//! binary with the unit tests.

#[path = "../common/mod.rs"]
mod common;

mod colour_spaces;
mod golden;
mod properties;
mod robust;
mod snapshots;
