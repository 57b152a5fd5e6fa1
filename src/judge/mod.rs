//! Judging a table against a spectral render: colour difference, the scenes,
//! `eval`'s scores, `preview`'s images, `plot`'s figure of the sampling and `compare`'s
//! scores of two renders made elsewhere.
//!
//! Built with the `judge` feature; generation and emitting do not need it.

pub mod caption;
pub mod compare;
pub mod difference;
pub mod eval;
pub(crate) mod font;
pub mod image;
pub mod plot;
pub mod preview;
pub mod scene;
pub mod stats;
pub mod taa;
pub mod truth;
