//! Ways of turning wavelength samples into the matrices K_n.

pub(crate) mod diagonal;
pub(crate) mod spectral;
// Read outside the crate only through `crate::experimental` (feature `research`).
#[cfg_attr(not(feature = "research"), allow(dead_code, unreachable_pub))]
pub(crate) mod spectral_fit;

use crate::Choice;
use crate::choice::choice;
use crate::colour::basis::Basis;
use crate::colour::observer::Cmf;
use crate::sampling::{Mode, WavelengthRange};

/// How the matrices K_n are built, with the settings that method reads and
/// no others: a setting one method ignores cannot be given to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// The specification's K_n = M⁻¹·Diag(W_n)·M: each XYZ component spread in the
    /// shape of its own matching function (the reference tool's method).
    Diagonal(Diagonal),
    /// Bins that partition the visible range, each integrating the observer's
    /// response to an upsampled spectrum: converges to a spectral render.
    Spectral(Spectral),
}

/// The settings of [`Method::Diagonal`]. [`Diagonal::default`] is the reference tool's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diagonal {
    /// How the samples are placed.
    pub mode: Mode,
    /// The sampled range ([`Mode::Fraunhofer`] does not read it, but it is
    /// validated in every mode, as the reference tool does).
    pub range: WavelengthRange,
    /// Normalise the weights so that Σ K_n = I (the reference tool's default).
    pub correct: bool,
}

impl Default for Diagonal {
    fn default() -> Self {
        Diagonal {
            mode: Mode::Fraunhofer,
            range: WavelengthRange::default(),
            correct: true,
        }
    }
}

/// The settings of [`Method::Spectral`]. Its bins always tile 380–780 nm and
/// its matrices always sum to the identity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Spectral {
    /// How a colour is read as a spectrum; `None`: the most accurate in the
    /// working space ([`Config::basis`](crate::Config::basis) resolves it).
    pub basis: Option<Basis>,
    /// Number of per-frame sample sets (1 = a single set).
    pub frames: usize,
}

impl Default for Spectral {
    fn default() -> Self {
        Spectral {
            basis: None,
            frames: 1,
        }
    }
}

impl Default for Method {
    fn default() -> Self {
        Method::Diagonal(Diagonal::default())
    }
}

impl Method {
    /// Which method, without its settings.
    pub fn kind(&self) -> MethodKind {
        match self {
            Method::Diagonal(_) => MethodKind::Diagonal,
            Method::Spectral(_) => MethodKind::Spectral,
        }
    }

    /// The name used on the command line and in JSON.
    pub fn name(&self) -> &'static str {
        self.kind().name()
    }

    /// How many per-frame sample sets the method builds (the diagonal method one).
    pub fn frames(&self) -> usize {
        match self {
            Method::Diagonal(_) => 1,
            Method::Spectral(s) => s.frames,
        }
    }

    /// Whether Σ K_n = I: always for the spectral method, unless told
    /// otherwise for the diagonal one.
    pub fn corrected(&self) -> bool {
        match self {
            Method::Diagonal(d) => d.correct,
            Method::Spectral(_) => true,
        }
    }
}

choice! {
    /// The methods by name, without their settings: what `--method` chooses.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum MethodKind {
        /// [`Method::Diagonal`].
        Diagonal = "diagonal",
        /// [`Method::Spectral`].
        Spectral = "spectral",
    }
}

impl MethodKind {
    /// The observer this method uses unless told otherwise: the reference tool's
    /// Wyman fit for the diagonal method (so its output is unchanged), and the
    /// CIE 1931 2° 1 nm table for the spectral method, because sRGB and the
    /// evaluation's truth are defined on that observer and the bins integrate it
    /// exactly rather than through a fit.
    pub(crate) fn default_cmf(self) -> Cmf {
        match self {
            MethodKind::Diagonal => Cmf::Wyman,
            MethodKind::Spectral => Cmf::Cie1931,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_diagonal_method_can_leave_the_weights_uncorrected() {
        let raw = Method::Diagonal(Diagonal {
            correct: false,
            ..Diagonal::default()
        });
        assert!(!raw.corrected());
        assert!(Method::default().corrected());
        assert!(Method::Spectral(Spectral::default()).corrected());
    }

    #[test]
    fn a_method_names_its_kind_and_counts_its_frames() {
        let spectral = Method::Spectral(Spectral {
            frames: 16,
            ..Spectral::default()
        });
        assert_eq!(spectral.kind(), MethodKind::Spectral);
        assert_eq!(spectral.name(), "spectral");
        assert_eq!(spectral.frames(), 16);
        assert_eq!(Method::default().kind(), MethodKind::Diagonal);
        assert_eq!(Method::default().name(), "diagonal");
        assert_eq!(Method::default().frames(), 1);
        assert_eq!(MethodKind::Diagonal.default_cmf(), Cmf::Wyman);
        assert_eq!(MethodKind::Spectral.default_cmf(), Cmf::Cie1931);
    }
}
