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
//! The pipeline is `Config → samples → matrices → Table`:
//!
//! ```
//! use specgen::{Config, Mode, emit::{emit, EmitOptions, Format}};
//!
//! let config = Config { samples: 8, mode: Mode::Gaussian, ..Config::default() };
//! let table = specgen::generate(&config)?;
//! assert_eq!(table.samples.len(), 8);
//! // Σ K_n is the identity to the precision of the sRGB matrices.
//! assert!(table.sum.max_abs_diff(&specgen::Mat3::IDENTITY) < 1e-6);
//! let glsl = emit(&table, Format::Glsl, EmitOptions::default());
//! assert!(glsl.starts_with("const mat3 K0 = mat3("));
//! # Ok::<(), specgen::Error>(())
//! ```
//!
//! Where each formula lives:
//! - [`observer`]: colour matching functions (Wyman fit, CIE tables),
//! - [`sampling`] and [`quadrature`]: sample wavelengths and weights,
//! - [`dispersion`]: IOR offset models and reference lines,
//! - [`materials`]: catalogued glasses, crystals, water and polymers with their
//!   measured dispersion,
//! - [`illuminant`], [`basis`] and [`spectra`]: D65, the Mallett–Yuksel
//!   spectral-upsampling basis and measured reflectance sets,
//! - [`colour_space`]: sRGB ⇄ XYZ and the matrix type,
//! - [`methods`]: the ways of building K_n (diagonal, spectral),
//! - [`eval`] and [`colour_difference`]: scoring a table against a spectral render,
//! - [`emit`]: output formats.

pub mod basis;
pub mod colour_difference;
pub mod colour_space;
pub mod config;
mod data;
pub mod dispersion;
pub mod emit;
pub mod error;
pub mod eval;
pub mod illuminant;
pub mod materials;
pub mod methods;
pub mod observer;
pub mod plot;
pub mod preview;
pub mod quadrature;
pub mod sampling;
pub mod spectra;
pub mod table;

pub use colour_space::Mat3;
pub use config::{Config, MAX_FRAMES, MAX_SAMPLES, MIN_SAMPLES, ReferenceLine};
pub use dispersion::DispersionModel;
pub use error::{Error, Setting};
pub use methods::Method;
pub use observer::Cmf;
pub use sampling::Mode;
pub use table::{Sample, Table};

/// Build the table for `config` (its first frame when it has several),
/// validating it first.
pub fn generate(config: &Config) -> Result<Table, Error> {
    generate_frame(config, 0)
}

/// Build frame `frame` (from 0) of `config`'s temporal sequence.
pub fn generate_frame(config: &Config, frame: usize) -> Result<Table, Error> {
    match config.method {
        // Validation admits a single frame only for the diagonal method.
        Method::Diagonal => methods::diagonal::generate(config),
        Method::Spectral => methods::spectral::generate_frame(config, frame),
    }
}

/// Build every frame of `config`'s temporal sequence ([`Config::frames`] tables).
pub fn generate_frames(config: &Config) -> Result<Vec<Table>, Error> {
    match config.method {
        Method::Diagonal => {
            config.validate()?;
            Ok(vec![methods::diagonal::generate(config)?])
        }
        Method::Spectral => methods::spectral::generate_frames(config),
    }
}
