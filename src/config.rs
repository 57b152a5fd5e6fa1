//! Everything that determines a table, validated in one place.

use crate::colour::basis::Basis;
use crate::colour::observer::Cmf;
use crate::colour::working_space::ColourSpace;
use crate::error::{Error, Setting};
use crate::methods::Method;
use crate::optics::dispersion::{DispersionModel, LINES_HELIUM_D, LINES_SODIUM_D, ReferenceLines};
use crate::optics::materials::Material;
use crate::sampling::Mode;
use serde::Serialize;

/// Fewest samples a table can have.
pub const MIN_SAMPLES: usize = 3;
/// Most samples a table can have (a shader loop of more is no longer real-time).
pub const MAX_SAMPLES: usize = 1024;
/// Most frames a temporal sequence can have.
pub const MAX_FRAMES: usize = 1024;
/// Shortest wavelength bound accepted, nm (far ultraviolet; below it the
/// dispersion models leave any physical meaning and their offsets overflow).
pub const MIN_WAVELENGTH_NM: f64 = 1.0;
/// Longest wavelength bound accepted, nm (0.1 mm, far infrared).
pub const MAX_WAVELENGTH_NM: f64 = 100_000.0;
/// Every catalogued formula is checked smooth and monotonic over this range,
/// so a material holds over it as well as over its published range.
pub const MATERIAL_CHECKED_NM: (f64, f64) = (380.0, 780.0);

/// Which spectral lines the base IOR and the Abbe number refer to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum ReferenceLine {
    /// Sodium D, 589.3 nm, with F 486.1 and C 656.3 nm: the reference tool's choice.
    #[serde(rename = "D")]
    SodiumD,
    /// Helium d, 587.56 nm, with F 486.13 and C 656.27 nm: glTF's
    /// `KHR_materials_dispersion` (dispersion = 20/V_d).
    #[serde(rename = "d")]
    HeliumD,
}

impl ReferenceLine {
    /// The wavelengths of this choice.
    pub fn lines(self) -> ReferenceLines {
        match self {
            ReferenceLine::SodiumD => LINES_SODIUM_D,
            ReferenceLine::HeliumD => LINES_HELIUM_D,
        }
    }

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            ReferenceLine::SodiumD => "D",
            ReferenceLine::HeliumD => "d",
        }
    }
}

/// The settings of one table. [`Config::default`] is the reference tool's default.
///
/// It serialises (serde) in the shape of the `config` object of the JSON output.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Number of wavelength samples, N.
    pub samples: usize,
    /// How the samples are placed.
    pub mode: Mode,
    /// Lower end of the sampled range in nm (unused by [`Mode::Fraunhofer`]).
    pub min_nm: f64,
    /// Upper end of the sampled range in nm (unused by [`Mode::Fraunhofer`]).
    pub max_nm: f64,
    /// Model for the IOR offsets.
    pub dispersion: DispersionModel,
    /// Colour matching functions weighting the samples.
    pub cmf: Cmf,
    /// Normalise the weights so that Σ K_n = I (the reference tool's default).
    pub correct: bool,
    /// Lines the offsets are normalised to.
    pub reference_line: ReferenceLine,
    /// How the matrices are built.
    pub method: Method,
    /// A catalogued material whose measured dispersion replaces [`Config::dispersion`]
    /// for the offsets ([`find`](crate::optics::materials::find) looks one up by name).
    pub material: Option<&'static Material>,
    /// Number of per-frame sample sets (1 = a single set).
    pub frames: usize,
    /// How the spectral method reads a colour as a spectrum (see
    /// [`Basis::default_for`] for the best one in each space).
    pub basis: Basis,
    /// The linear RGB the matrices act on: the renderer's working colour space.
    pub colour_space: ColourSpace,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            samples: 4,
            mode: Mode::Fraunhofer,
            min_nm: 420.0,
            max_nm: 680.0,
            dispersion: DispersionModel::Cauchy,
            cmf: Cmf::Wyman,
            correct: true,
            reference_line: ReferenceLine::SodiumD,
            method: Method::Diagonal,
            material: None,
            frames: 1,
            basis: Basis::Mallett2019,
            colour_space: ColourSpace::Srgb,
        }
    }
}

impl Config {
    /// The spectral method with `samples` bins and its default observer (CIE 1931
    /// 2° at 1 nm); everything else as [`Config::default`].
    pub fn spectral(samples: usize) -> Config {
        Config {
            samples,
            method: Method::Spectral,
            cmf: Method::Spectral.default_cmf(),
            ..Config::default()
        }
    }

    /// Check every setting and their combinations; the first problem found is returned.
    pub fn validate(&self) -> Result<(), Error> {
        self.colour_space.validate()?;
        if !(MIN_SAMPLES..=MAX_SAMPLES).contains(&self.samples) {
            return Err(Error::SampleCount {
                got: self.samples,
                min: MIN_SAMPLES,
                max: MAX_SAMPLES,
            });
        }
        if !(1..=MAX_FRAMES).contains(&self.frames) {
            return Err(Error::FrameCount {
                got: self.frames,
                max: MAX_FRAMES,
            });
        }
        if self.frames > 1 && self.method == Method::Diagonal {
            return Err(Error::FramesNeedSpectral {
                frames: self.frames,
            });
        }
        if self.method == Method::Spectral {
            // The spectral method places its own bins over 380-780 nm: the mode and
            // the range do not apply, but the observer must cover those bins.
            let (lo, hi) = crate::colour::grid::VisibleGrid::RANGE_NM;
            return match self.cmf.table_range() {
                Some((t_lo, t_hi)) if t_lo > lo || t_hi < hi => Err(Error::ObserverTooNarrow {
                    cmf: self.cmf.name(),
                }),
                _ => Ok(()),
            };
        }
        for (setting, value) in [(Setting::Min, self.min_nm), (Setting::Max, self.max_nm)] {
            if !(MIN_WAVELENGTH_NM..=MAX_WAVELENGTH_NM).contains(&value) {
                return Err(Error::InvalidWavelength {
                    setting,
                    value,
                    lowest: MIN_WAVELENGTH_NM,
                    highest: MAX_WAVELENGTH_NM,
                });
            }
        }
        // Checked in every mode, as the reference tool does, so a script's
        // reversed range is caught even where the mode ignores it.
        if self.min_nm >= self.max_nm {
            return Err(Error::EmptyRange {
                min: self.min_nm,
                max: self.max_nm,
            });
        }
        if self.mode == Mode::Fraunhofer && !(3..=4).contains(&self.samples) {
            return Err(Error::FraunhoferCount { got: self.samples });
        }
        if let (true, Some(material)) = (self.mode.uses_range(), self.material) {
            let (valid_min, valid_max) = material_range(material);
            if self.min_nm < valid_min || self.max_nm > valid_max {
                return Err(Error::MaterialRange {
                    material: material.name,
                    published: material.valid_nm,
                    valid_min,
                    valid_max,
                    min: self.min_nm,
                    max: self.max_nm,
                });
            }
        }
        let table = self.cmf.table_range().filter(|_| self.mode.uses_range());
        if let Some((table_min, table_max)) = table
            .filter(|&(table_min, table_max)| self.min_nm < table_min || self.max_nm > table_max)
        {
            return Err(Error::RangeOutsideTable {
                table: self.cmf.name(),
                table_min,
                table_max,
                min: self.min_nm,
                max: self.max_nm,
            });
        }
        Ok(())
    }

    /// The normalised IOR offset at `lambda_nm`: the material's measured dispersion
    /// when one is set, otherwise the analytic model, relative to the reference lines.
    pub fn offset_at(&self, lambda_nm: f64) -> f64 {
        let lines = self.reference_line.lines();
        match self.material {
            Some(material) => material.normalised_offset(lambda_nm, &lines),
            None => self.dispersion.offset(lambda_nm, &lines),
        }
    }
}

/// The wavelengths over which `material`'s formula is used: its published
/// range joined with [`MATERIAL_CHECKED_NM`].
pub fn material_range(material: &Material) -> (f64, f64) {
    (
        material.valid_nm.0.min(MATERIAL_CHECKED_NM.0),
        material.valid_nm.1.max(MATERIAL_CHECKED_NM.1),
    )
}
