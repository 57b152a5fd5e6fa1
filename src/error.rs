//! Typed errors returned by the library.
//!
//! Each variant names the setting at fault so that a front end can point at the
//! flag or field the user wrote; see [`Error::setting`].

use thiserror::Error;

/// A number as a message shows it: as written for everyday magnitudes, in
/// exponent form (`1e308`, `5e-324`) otherwise, so no message echoes hundreds
/// of digits.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-3..1e7).contains(&v.abs()) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

/// A wavelength to one decimal, as [`Num`] beyond everyday magnitudes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Num1(pub f64);

impl std::fmt::Display for Num1 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (0.1..1e7).contains(&v.abs()) {
            write!(f, "{v:.1}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

fn primaries_message(problem: PrimariesProblem) -> &'static str {
    match problem {
        PrimariesProblem::NonFinite => "every chromaticity coordinate must be a finite number",
        PrimariesProblem::Collinear => {
            "the three primaries lie on one line in the xy diagram and span no gamut"
        }
        PrimariesProblem::WhiteOutside => {
            "the white point must lie strictly inside the triangle of the primaries"
        }
        PrimariesProblem::WhiteNoLuminance => "the white point's y must be positive",
    }
}

/// The setting of a [`Config`](crate::Config) an error refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Setting {
    /// [`Config::samples`](crate::Config::samples).
    Samples,
    /// [`Diagonal::mode`](crate::Diagonal::mode).
    Mode,
    /// The [`WavelengthRange::min_nm`](crate::WavelengthRange::min_nm) of [`Diagonal::range`](crate::Diagonal::range).
    Min,
    /// The [`WavelengthRange::max_nm`](crate::WavelengthRange::max_nm) of [`Diagonal::range`](crate::Diagonal::range).
    Max,
    /// [`Config::cmf`](crate::Config::cmf).
    Cmf,
    /// [`Config::material`](crate::Config::material).
    Material,
    /// [`Spectral::frames`](crate::Spectral::frames).
    Frames,
    /// [`Config::colour_space`](crate::Config::colour_space): which named space.
    ColourSpace,
    /// The primaries of a custom [`Config::colour_space`](crate::Config::colour_space).
    Primaries,
    /// The white point of a custom [`Config::colour_space`](crate::Config::colour_space).
    White,
}

/// What is wrong with a set of [`Primaries`](crate::colour::working_space::Primaries).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PrimariesProblem {
    /// A coordinate is NaN or infinite.
    NonFinite,
    /// The three primaries lie on one line (or two coincide): they span no gamut.
    Collinear,
    /// The white point is on or outside the primaries' triangle, so some
    /// primary would have to be added with a negative amount to make white.
    WhiteOutside,
    /// The white point's y is not positive (it has no luminance).
    WhiteNoLuminance,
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
    /// A wavelength bound is NaN, infinite or outside the accepted
    /// `lowest..=highest` (1 nm to 0.1 mm).
    #[error(
        "a wavelength must be a number of nanometres from {} to {}, got {}",
        Num(*lowest),
        Num(*highest),
        Num(*value)
    )]
    InvalidWavelength {
        /// Which bound.
        setting: Setting,
        /// The value given.
        value: f64,
        /// Smallest wavelength accepted, nm.
        lowest: f64,
        /// Largest wavelength accepted, nm.
        highest: f64,
    },
    /// The range is empty or reversed.
    #[error(
        "the minimum wavelength ({} nm) must be smaller than the maximum ({} nm)",
        Num(*min),
        Num(*max)
    )]
    EmptyRange {
        /// Lower bound given.
        min: f64,
        /// Upper bound given.
        max: f64,
    },
    /// A tabulated observer was asked for wavelengths it does not cover.
    #[error(
        "the {table} table covers {}-{} nm; the range {}-{} nm leaves it",
        Num(*table_min),
        Num(*table_max),
        Num(*min),
        Num(*max)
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
    /// Normalisation would divide by (nearly) zero: the samples see less than
    /// `MIN_RESPONSE` of this matching
    /// function's integral over 380–780 nm.
    #[error(
        "the samples ({}-{} nm) see essentially none of {component}, so Σ K_n = I cannot be reached; widen the range, choose another observer or leave the weights uncorrected",
        Num1(*min),
        Num1(*max)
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
    /// A material's dispersion formula was asked for wavelengths outside the
    /// range it holds over: its published range joined with 380–780 nm, where
    /// every catalogued formula is checked smooth and monotonic.
    #[error(
        "the {material} formula holds for {}-{} nm (published for {}-{} nm, and checked over 380-780 nm); the range {}-{} nm leaves it",
        Num(*valid_min),
        Num(*valid_max),
        Num(published.0),
        Num(published.1),
        Num(*min),
        Num(*max)
    )]
    MaterialRange {
        /// The material's name.
        material: &'static str,
        /// The range it was published for.
        published: (f64, f64),
        /// Shortest wavelength allowed.
        valid_min: f64,
        /// Longest wavelength allowed.
        valid_max: f64,
        /// Lower bound given.
        min: f64,
        /// Upper bound given.
        max: f64,
    },
    /// A number of the generated table is not finite, or too large for the
    /// 32-bit floats the shader formats write. Validation is meant to refuse
    /// every configuration that leads here; this is the last line of defence.
    #[error("the {what} at {} nm is not a finite 32-bit number ({}); choose a range nearer the visible", Num1(*wavelength_nm), Num(*value))]
    NotFinite {
        /// Which number: "IOR offset", "weight" or "matrix entry".
        what: &'static str,
        /// The sample wavelength it belongs to.
        wavelength_nm: f64,
        /// The value computed.
        value: f64,
    },
    /// No named colour space has this name.
    #[error("unknown colour space '{name}'")]
    UnknownColourSpace {
        /// The name given.
        name: String,
    },
    /// A custom colour space's primaries or white point span no usable gamut.
    #[error("{}", primaries_message(*problem))]
    InvalidPrimaries {
        /// The primaries or the white point.
        setting: Setting,
        /// What is wrong.
        problem: PrimariesProblem,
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
            Error::FrameCount { .. } => Setting::Frames,
            Error::ObserverTooNarrow { .. } => Setting::Cmf,
            Error::EmptyRange { .. } | Error::NoResponse { .. } | Error::NotFinite { .. } => {
                Setting::Min
            }
            Error::MaterialRange { min, valid_min, .. } => {
                if min < valid_min {
                    Setting::Min
                } else {
                    Setting::Max
                }
            }
            Error::UnknownColourSpace { .. } => Setting::ColourSpace,
            Error::InvalidPrimaries { setting, .. } => *setting,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages() {
        for (v, shown) in [
            (0.0, "0"),
            (589.3, "589.3"),
            (0.001, "0.001"),
            (-2.5, "-2.5"),
            (1e308, "1e308"),
            (5e-324, "5e-324"),
            (1e7, "1e7"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
        ] {
            assert_eq!(Num(v).to_string(), shown, "{v}");
        }
        for (v, shown) in [
            (0.0, "0.0"),
            (656.27, "656.3"),
            (0.1, "0.1"),
            (0.05, "5e-2"),
            (1e9, "1e9"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(Num1(v).to_string(), shown, "{v}");
        }
    }

    #[test]
    fn primaries_problems_have_their_own_messages() {
        let message = |problem| {
            Error::InvalidPrimaries {
                setting: Setting::Primaries,
                problem,
            }
            .to_string()
        };
        assert_eq!(
            message(PrimariesProblem::WhiteNoLuminance),
            "the white point's y must be positive"
        );
        assert!(message(PrimariesProblem::Collinear).contains("one line"));
        assert!(message(PrimariesProblem::NonFinite).contains("finite"));
        assert!(message(PrimariesProblem::WhiteOutside).contains("inside the triangle"));
    }

    #[test]
    fn a_range_error_names_the_bound_at_fault() {
        let material = |min, max| Error::MaterialRange {
            material: "polycarbonate",
            published: (436.8, 1052.0),
            valid_min: 380.0,
            valid_max: 1052.0,
            min,
            max,
        };
        assert_eq!(material(379.0, 700.0).setting(), Setting::Min);
        assert_eq!(material(380.0, 1100.0).setting(), Setting::Max);
        assert_eq!(material(400.0, 1100.0).setting(), Setting::Max);
        let table = |min, max| Error::RangeOutsideTable {
            table: "cie1931-5nm",
            table_min: 380.0,
            table_max: 780.0,
            min,
            max,
        };
        assert_eq!(table(379.0, 700.0).setting(), Setting::Min);
        assert_eq!(table(380.0, 800.0).setting(), Setting::Max);
        assert_eq!(table(400.0, 800.0).setting(), Setting::Max);
    }
}
