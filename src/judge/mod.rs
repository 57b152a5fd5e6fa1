//! Judging a table against a spectral render: colour difference, the scenes,
//! `eval`'s scores, `preview`'s images, `plot`'s figure of the sampling and `compare`'s
//! scores of two renders made elsewhere.
//!
//! Built with the `judge` feature; generation and emitting do not need it.
//!
//! # Public surface
//! - one module per command, each with its entry point and options: [`eval`]
//!   ([`eval::report`]), [`preview`] ([`preview::compute`]), [`plot`]
//!   ([`plot::plot`]) and [`compare`] ([`compare::compare`]);
//! - [`image`]: a preview's pictures as sRGB bytes, heat maps and PNG;
//! - at this root, the types those commands share: the scene sets and their
//!   media ([`SceneSet`], [`DEFAULT_PATCH_PX`], [`medium_offsets`]), the
//!   observer ([`Observer`]), the engine TAA model's settings and results
//!   ([`TaaOptions`], [`Rectify`], [`Settled`], [`History`] and its limits),
//!   [`Stats`], [`ciede2000`] and the one-line [`describe`] of a configuration.
//!
//! The truth, the scenes and the TAA model that the scores are built from
//! (`Truth`, `Scene`, `Patch`, `Model`) are for the research crate's searches and
//! the tests that check the scores: they are in `judge::experimental`, with the
//! `research` feature, and, like `specgen::experimental`, without a stability
//! promise.

mod caption;
pub mod compare;
mod difference;
pub mod eval;
mod font;
pub mod image;
pub mod plot;
pub mod preview;
mod scene;
mod stats;
mod taa;
mod truth;

pub use caption::describe;
pub use difference::ciede2000;
pub use scene::{DEFAULT_PATCH_PX, SceneSet, medium_offsets};
pub use stats::Stats;
pub use taa::{
    FILAMENT_IOR_JITTER, History, JITTER_FRAMES, MAX_WINDOW, Rectify, Settled, TaaOptions,
};
pub use truth::Observer;

/// The building blocks of the scores, for the research crate's searches, which score
/// candidates against them directly rather than through [`eval::report`].
#[cfg(feature = "research")]
pub mod experimental {
    pub use super::scene::{Patch, Scene};
    pub use super::taa::Model;
    pub use super::truth::Truth;
}
