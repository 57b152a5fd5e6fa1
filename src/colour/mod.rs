//! Colour science: the visible grid, observers, illuminants, colorimetry, the
//! sRGB ⇄ XYZ matrices, the spectral-upsampling basis and measured reflectances.
//!
//! Every published table sits in `data/`, one file per dataset with its source
//! named at the top.

pub(crate) mod adaptation;
pub(crate) mod basis;
pub(crate) mod colorimetry;
mod data;
// The wide-gamut judging scene's sources: only the judge reads them.
#[cfg(feature = "judge")]
pub(crate) mod emitters;
pub(crate) mod grid;
pub(crate) mod illuminant;
pub(crate) mod interpolate;
pub(crate) mod matrix;
pub(crate) mod observer;
pub(crate) mod reflectance;
pub(crate) mod space;
pub(crate) mod spectra;
pub(crate) mod value;
pub(crate) mod working_space;
