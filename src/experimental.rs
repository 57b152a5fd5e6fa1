//! The building blocks and tuning knobs behind the defaults, for the research
//! crate's searches that fit them (`research/`), the benches and the tests that
//! check them against published values. Built with the `research` feature;
//! nothing here is covered by semantic versioning: names and signatures change
//! when the methods do.
//!
//! - [`spectral`]: the spectral method's placements, strata, frame orders and
//!   per-frame corrections, the response it integrates, and the writer of the
//!   fitted frame orders' generated file.
//!
//! The judge's own building blocks (the truth, the scenes and the TAA model that
//! `eval`'s scores are built from) are in `specgen::judge::experimental`, under the
//! same feature and the same terms.

/// The spectral method's building blocks (see `src/methods/spectral/`).
pub mod spectral {
    pub use crate::methods::{
        spectral::fitted_file::fitted_file,
        spectral::frames::{frames_with_slots, generate_frames_with, per_nanometre},
        spectral::placement::{FITTED_MAX_SAMPLES, Placement},
        spectral::response::{Response, basis_of},
        spectral::scheme::{Correction, FrameScheme, Order, Strata},
        spectral_fit::{EXPONENTS, FITTED},
    };
}
