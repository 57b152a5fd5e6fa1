//! The shader formats, checked by real compilers: naga parses and validates the
//! WGSL and GLSL, glslangValidator compiles the HLSL and GLSL to SPIR-V, rustc
//! and a C++ compiler build the Rust and C++, and the MSL is checked against
//! naga's own translation. Each language's combination is evaluated on known
//! inputs and compared with `Table::combine`, which pins down the orientation
//! of the matrices.
//!
//! One module per language holds its single-table and temporal-sequence
//! checks; `formats` holds what every format shares, `readme` compiles the
//! documented examples, and `tools` runs the external tools (a missing one
//! fails on CI and is reported as skipped elsewhere).

mod naga_eval;
mod tables;
mod tools;

mod buffer;
mod cpp;
mod formats;
mod glsl;
mod hlsl;
mod msl;
mod readme;
mod rust;
mod wgsl;
