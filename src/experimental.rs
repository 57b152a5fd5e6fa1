//! The building blocks and tuning knobs behind the defaults, for the examples
//! that fit them, the benches and the tests that check them against published
//! values. Nothing here is covered by semantic versioning: names and signatures
//! change when the methods do.
//!
//! - [`spectral`]: the spectral method's placements, strata, frame orders and
//!   per-frame corrections, and the response it integrates.

/// The spectral method's building blocks (see `src/methods/spectral/`).
pub mod spectral {
    pub use crate::methods::{
        spectral::frames::{
            Correction, FrameScheme, Order, Strata, frames_with_slots, generate_frames_with,
            per_nanometre,
        },
        spectral::placement::{FITTED_MAX_SAMPLES, Placement},
        spectral::response::{Response, basis_of},
        spectral_fit::{EXPONENTS, FITTED},
    };
}
