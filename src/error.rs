//! Typed errors returned by the library.
//!
//! Each variant names the setting at fault so that a front end can point at the
//! flag or field the user wrote; see [`Error::setting`].

use thiserror::Error;

/// The setting of a [`Config`](crate::Config) an error refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Setting {
    /// [`Config::samples`](crate::Config::samples).
    Samples,
    /// [`Config::mode`](crate::Config::mode).
    Mode,
    /// [`Config::min_nm`](crate::Config::min_nm).
    Min,
    /// [`Config::max_nm`](crate::Config::max_nm).
    Max,
    /// [`Config::cmf`](crate::Config::cmf).
    Cmf,
    /// [`Config::material`](crate::Config::material).
    Material,
    /// [`Config::frames`](crate::Config::frames).
    Frames,
}

/// Everything that can go wrong when building a table.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The sample count is outside what the chosen mode supports.
    #[error("the number of samples must be an integer from {min} to {max}, got {got}")]
    SampleCount {
        /// The requested count.
        got: usize,
        /// Smallest count allowed.
        min: usize,
        /// Largest count allowed.
        max: usize,
    },
    /// Fraunhofer sampling has fixed line sets for three and four samples only.
    #[error("the Fraunhofer lines come in sets of 3 (F, D, C) or 4 (F, e, D, C), got {got}")]
    FraunhoferCount {
        /// The requested count.
        got: usize,
    },
    /// A wavelength bound is NaN, infinite, zero or negative.
    #[error("a wavelength must be a positive, finite number of nanometres, got {value}")]
    InvalidWavelength {
        /// Which bound.
        setting: Setting,
        /// The value given.
        value: f64,
    },
    /// The range is empty or reversed.
    #[error("the minimum wavelength ({min} nm) must be smaller than the maximum ({max} nm)")]
    EmptyRange {
        /// Lower bound given.
        min: f64,
        /// Upper bound given.
        max: f64,
    },
    /// A tabulated observer was asked for wavelengths it does not cover.
    #[error(
        "the {table} table covers {table_min}-{table_max} nm; the range {min}-{max} nm leaves it"
    )]
    RangeOutsideTable {
        /// Name of the table.
        table: &'static str,
        /// First tabulated wavelength.
        table_min: f64,
        /// Last tabulated wavelength.
        table_max: f64,
        /// Lower bound given.
        min: f64,
        /// Upper bound given.
        max: f64,
    },
    /// Normalisation would divide by zero: no sample sees this matching function.
    #[error(
        "the samples ({min:.1}-{max:.1} nm) see none of {component}, so Σ K_n = I cannot be reached; widen the range, choose another observer or leave the weights uncorrected"
    )]
    NoResponse {
        /// Which matching function.
        component: &'static str,
        /// Shortest sample wavelength.
        min: f64,
        /// Longest sample wavelength.
        max: f64,
    },
    /// No catalogued material has this name.
    #[error("unknown material '{name}'")]
    UnknownMaterial {
        /// The name given.
        name: String,
    },
    /// The frame count is zero or too large.
    #[error("the number of frames must be an integer from 1 to {max}, got {got}")]
    FrameCount {
        /// The requested count.
        got: usize,
        /// Largest count allowed.
        max: usize,
    },
    /// Temporal sequences are built from moving bins, which only the spectral
    /// method has.
    #[error(
        "{frames} frames need the spectral method: the diagonal method's error is a bias that per-frame jitter does not average away"
    )]
    FramesNeedSpectral {
        /// The requested count.
        frames: usize,
    },
    /// The spectral method integrates 380-780 nm; this observer's table is narrower.
    #[error("the {cmf} table does not cover 380-780 nm, which the spectral method integrates")]
    ObserverTooNarrow {
        /// Name of the observer.
        cmf: &'static str,
    },
}

impl Error {
    /// The setting the error is about, for front ends that name it in their message.
    pub fn setting(&self) -> Setting {
        match self {
            Error::SampleCount { .. } | Error::FraunhoferCount { .. } => Setting::Samples,
            Error::InvalidWavelength { setting, .. } => *setting,
            Error::UnknownMaterial { .. } => Setting::Material,
            Error::FrameCount { .. } | Error::FramesNeedSpectral { .. } => Setting::Frames,
            Error::ObserverTooNarrow { .. } => Setting::Cmf,
            Error::EmptyRange { .. } | Error::NoResponse { .. } => Setting::Min,
            Error::RangeOutsideTable { min, table_min, .. } => {
                if min < table_min {
                    Setting::Min
                } else {
                    Setting::Max
                }
            }
        }
    }
}

/// Everything that can go wrong when drawing a plot or a preview picture.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PictureError {
    /// The configuration (or one to compare with) is invalid.
    #[error(transparent)]
    Config(#[from] Error),
    /// The F–C spread is negative, NaN, infinite or too large.
    #[error("the F-C spread must be a number of pixels from 0 to {max}, got {got}")]
    Spread {
        /// The spread given.
        got: f64,
        /// Largest spread allowed.
        max: f64,
    },
    /// A side of the picture is outside what can be drawn.
    #[error("each side must be an integer from {min} to {max} pixels, got {width}x{height}")]
    Size {
        /// Width given.
        width: usize,
        /// Height given.
        height: usize,
        /// Smallest side allowed.
        min: usize,
        /// Largest side allowed.
        max: usize,
    },
    /// The drawing library refused to draw (it has no failure mode with the
    /// embedded font; kept typed rather than panicking).
    #[error("drawing failed: {0}")]
    Drawing(String),
}
