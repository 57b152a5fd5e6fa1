//! The building blocks and tuning knobs behind the defaults, for the examples
//! that fit them, the benches and the tests that check them against published
//! values. Nothing here is covered by semantic versioning: names and signatures
//! change when the methods do.
//!
//! - [`spectral`]: the spectral method's placements, strata, frame orders and
//!   per-frame corrections, and the response it integrates;
//! - [`colour`]: the visible grid, colorimetry and the matrices of chromatic
//!   adaptation and of sRGB ⇄ XYZ;
//! - [`number`]: the number writers every emitter shares;
//! - [`gauss_legendre`]: Gauss–Legendre nodes and weights.

/// The spectral method's building blocks (see `src/methods/spectral/`).
pub mod spectral {
    pub use crate::methods::spectral::{
        Correction, EXPONENTS, FITTED, FITTED_MAX_SAMPLES, FrameScheme, Order, Placement, Response,
        Strata, basis_of, generate_frame_with, generate_frames_with, per_nanometre,
    };
}

/// Colour science used by the judge and checked by the tests (see `src/colour/`).
pub mod colour {
    pub use crate::colour::adaptation::{bradford, xy_to_xyz};
    pub use crate::colour::basis::GamutBands;
    pub use crate::colour::colorimetry::Colorimetry;
    pub use crate::colour::grid::VisibleGrid;
    pub use crate::colour::space::{SRGB_TO_XYZ, XYZ_TO_SRGB};
}

pub use crate::config::material_range;
pub use crate::sampling::quadrature::gauss_legendre;

/// The number writers every emitter shares (see `src/emit/number.rs`).
pub mod number {
    pub use crate::emit::number::{f32_literal, f64_literal, fixed, fixed_signed, general};
}
