//! Ways of turning wavelength samples into the matrices K_n.

pub mod diagonal;
pub mod spectral;
pub(crate) mod spectral_fit;

use crate::colour::observer::Cmf;
use serde::Serialize;

/// How the matrices K_n are built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// The specification's K_n = M⁻¹·Diag(W_n)·M: each XYZ component spread in the
    /// shape of its own matching function (the reference tool's method).
    Diagonal,
    /// Bins that partition the visible range, each integrating the observer's
    /// response to an sRGB-upsampled spectrum: converges to a spectral render.
    Spectral,
}

impl Method {
    /// Every method, in the order `--help` lists them.
    pub const ALL: [Method; 2] = [Method::Diagonal, Method::Spectral];

    /// The observer this method uses unless told otherwise: the reference tool's
    /// Wyman fit for the diagonal method (so its output is unchanged), and the
    /// CIE 1931 2° 1 nm table for the spectral method, because sRGB and the
    /// evaluation's truth are defined on that observer and the bins integrate it
    /// exactly rather than through a fit.
    pub fn default_cmf(self) -> Cmf {
        match self {
            Method::Diagonal => Cmf::Wyman,
            Method::Spectral => Cmf::Cie1931,
        }
    }

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::Diagonal => "diagonal",
            Method::Spectral => "spectral",
        }
    }
}
