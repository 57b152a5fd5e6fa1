//! # specgen
//!
//! Precomputes the constants a real-time shader needs to render dispersion
//! (light split by wavelength as it refracts) inside an RGB pipeline.
//!
//! A shader takes N wavelength samples. For each it refracts with its own index
//! of refraction, fetches the background, and weights what it sees with a 3×3
//! matrix K_n:
//!
//! ```text
//! ior_n  = ior + ((ior − 1) / V) · offset_n
//! colour = max(Σ_n K_n · background(refract(ior_n)), 0)
//! ```
//!
//! Σ K_n = I, so an undispersed white stays white. This crate computes the
//! sample wavelengths, the K_n and the offsets; [`emit`] writes them in the
//! language the user pastes them into.
//!
//! The pipeline is `Config → samples → matrices → Table → emit`. A build
//! script can write the constants for a shader at build time, with
//! `specgen = { version = "0.1", default-features = false }` under
//! `[build-dependencies]` (generation and emitting only):
//!
//! ```
//! // build.rs
//! use specgen::emit::{EmitOptions, Format, emit_frames};
//! use specgen::{Config, Material, MethodKind};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! // Eight spectral bins, offsets of N-BK7, glTF's helium d line.
//! let config = Config {
//!     material: Some(Material::find("N-BK7")?),
//!     reference_line: specgen::ReferenceLine::HeliumD,
//!     ..Config::spectral(8)
//! };
//! assert_eq!(config.method.kind(), MethodKind::Spectral);
//! let frames = specgen::generate_frames(&config)?;
//! let table = &frames[0];
//! assert_eq!(table.samples.len(), 8);
//! // Σ K_n = I: an undispersed white stays white.
//! assert!(table.sum.max_abs_diff(&specgen::Mat3::IDENTITY) < 1e-12);
//!
//! let wgsl = emit_frames(&frames, Format::Wgsl, EmitOptions { snippet: true, ..EmitOptions::default() });
//! assert!(wgsl.contains("fn specgen_ior("));
//! # let out_dir = std::env::temp_dir();
//! // In a real build script: let out_dir = std::env::var("OUT_DIR")?;
//! std::fs::write(std::path::Path::new(&out_dir).join("dispersion.wgsl"), wgsl)?;
//! # Ok(())
//! # }
//! ```
//!
//! The reference tool's defaults (four Fraunhofer lines, the diagonal method)
//! are [`Config::default`]:
//!
//! ```
//! use specgen::emit::{EmitOptions, Format, emit};
//!
//! let table = specgen::generate(&specgen::Config::default())?;
//! let glsl = emit(&table, Format::Glsl, EmitOptions::default());
//! assert!(glsl.starts_with("const mat3 K0 = mat3("));
//! # Ok::<(), specgen::Error>(())
//! ```
//!
//! The public API is what a configuration holds and what generation returns,
//! re-exported here, plus [`emit`] and, behind features, `judge` and `cli`.
//! Where each formula lives in the source, stage by stage:
//! - `src/colour/`: the visible grid, colour matching functions, D65, colorimetry,
//!   working colour spaces and chromatic adaptation, the Mallett–Yuksel
//!   spectral-upsampling basis and measured reflectance sets (published tables in
//!   `src/colour/data/`),
//! - `src/optics/`: IOR offset models, reference lines, catalogued materials,
//! - `src/sampling/`: sample wavelengths and quadrature weights (Gauss–Legendre),
//! - `src/methods/`: the ways of building K_n (diagonal, spectral),
//! - `src/table.rs`: the result, one set of samples per frame,
//! - [`interleave`]: which frame's set each pixel shows under an engine's TAA,
//! - `src/emit/`: output formats and shader languages,
//! - `src/judge/` (feature `judge`): colour difference, `eval`, `preview`, `plot`,
//! - `src/cli/` (features `cli`, `command-line`): every flag of the command line, its
//!   parsers and messages.
//!
//! The tuning knobs behind the spectral method's defaults (strata, frame order,
//! fitted placements), for the research crate that fits them (`research/`), are
//! in `specgen::experimental` behind the `research` feature, which makes no
//! promise of stability; the judge's building blocks that those searches score
//! with are in `specgen::judge::experimental`, under the same feature.
//!
//! # Features
//! - `judge`: scoring and pictures (the `judge` module); pulls in palette, plotters, png
//!   and the DejaVu font.
//! - `parallel`: renders previews on every core with rayon.
//! - `cli`: the command line's flag vocabulary and options parser (`specgen::cli`), for
//!   any front end that takes the same flags (it builds for wasm32); pulls in strsim
//!   only, neither clap nor the judge.
//! - `command-line`: the whole command line's parser (`specgen::cli::parse`); implies
//!   `cli` and `judge` and pulls in clap.
//! - `research`: `specgen::experimental`, the spectral method's tuning knobs, and
//!   with `judge` `specgen::judge::experimental`, for the research crate's searches
//!   and the tests that check them; no stability promise.
//! - `binary` (default): the `specgen` binary; implies `command-line` and `parallel` and
//!   pulls in indicatif, tempfile, rustix and signal-hook.
//!
//! `default-features = false` leaves generation and emitting, which need only
//! serde, serde_json and thiserror.

// Every `pub` item is reachable from the crate root: the rest say `pub(crate)`.
#![warn(unreachable_pub)]

mod choice;
#[cfg(feature = "cli")]
pub mod cli;
mod colour;
mod config;
pub mod emit;
mod error;
#[cfg(feature = "research")]
pub mod experimental;
pub mod interleave;
#[cfg(feature = "judge")]
pub mod judge;
mod methods;
mod optics;
mod sampling;
mod table;

pub use choice::{Choice, UnknownName};
pub use colour::basis::Basis;
pub use colour::matrix::Mat3;
pub use colour::observer::Cmf;
pub use colour::value::{Lab, Rgb, Xyz};
pub use colour::working_space::{ColourSpace, Primaries, SpaceMatrices};
pub use config::{Config, ReferenceLine};
pub use error::{Error, PictureError, PrimariesProblem, Setting};
pub use methods::{Diagonal, Method, MethodKind, Spectral};
pub use optics::dispersion::{DispersionModel, ReferenceLines};
pub use optics::materials::Material;
pub use sampling::{Mode, WavelengthRange};
pub use table::{Frames, Sample, Table};

/// Build the table for `config` (its first frame when it has several),
/// validating it first.
pub fn generate(config: &Config) -> Result<Table, Error> {
    generate_frame(config, 0)
}

/// Build frame `frame` (from 0) of `config`'s temporal sequence.
pub fn generate_frame(config: &Config, frame: usize) -> Result<Table, Error> {
    let table = match config.method {
        // The diagonal method has a single frame.
        Method::Diagonal(_) => methods::diagonal::generate(config),
        Method::Spectral(_) => methods::spectral::generate_frame(config, frame),
    }?;
    table.check_finite()?;
    Ok(table)
}

/// Build every frame of `config`'s temporal sequence ([`Method::frames`] tables).
pub fn generate_frames(config: &Config) -> Result<Frames, Error> {
    let tables = match config.method {
        Method::Diagonal(_) => vec![methods::diagonal::generate(config)?],
        Method::Spectral(_) => methods::spectral::generate_frames(config)?,
    };
    for table in &tables {
        table.check_finite()?;
    }
    Ok(Frames::new(tables).expect("a validated configuration has at least one frame of N samples"))
}
