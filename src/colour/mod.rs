//! Colour science: the visible grid, observers, illuminants, colorimetry, the
//! sRGB ⇄ XYZ matrices, the spectral-upsampling basis and measured reflectances.
//!
//! Every published table sits in `data/`, one file per dataset with its source
//! named at the top.

pub mod adaptation;
pub mod basis;
pub mod colorimetry;
mod data;
pub mod emitters;
pub mod grid;
pub mod illuminant;
pub(crate) mod interpolate;
pub mod matrix;
pub mod observer;
pub mod reflectance;
pub mod space;
pub mod spectra;
pub mod working_space;
