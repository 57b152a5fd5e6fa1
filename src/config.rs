//! Everything that determines a table, validated in one place.

use crate::Choice;
use crate::colour::observer::Cmf;
use crate::colour::working_space::ColourSpace;
use crate::error::{Error, Setting};
use crate::methods::{Diagonal, Method, MethodKind, Spectral};
use crate::optics::dispersion::{DispersionModel, LINES_HELIUM_D, LINES_SODIUM_D, ReferenceLines};
use crate::optics::materials::Material;
use crate::sampling::{Mode, WavelengthRange};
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
pub(crate) const MATERIAL_CHECKED_NM: (f64, f64) = (380.0, 780.0);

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

impl Choice for ReferenceLine {
    const ALL: &'static [ReferenceLine] = &[ReferenceLine::SodiumD, ReferenceLine::HeliumD];

    fn name(self) -> &'static str {
        match self {
            ReferenceLine::SodiumD => "D",
            ReferenceLine::HeliumD => "d",
        }
    }
}

impl ReferenceLine {
    /// The wavelengths of this choice.
    pub fn lines(self) -> ReferenceLines {
        match self {
            ReferenceLine::SodiumD => LINES_SODIUM_D,
            ReferenceLine::HeliumD => LINES_HELIUM_D,
        }
    }
}

/// The settings of one table. [`Config::default`] is the reference tool's default.
///
/// The settings that belong to one method only (the diagonal method's mode,
/// range and correction, the spectral method's basis and frames) live in
/// [`Method`]. It serialises (serde) in the shape of the `config` object of
/// the JSON output.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Number of wavelength samples, N.
    pub samples: usize,
    /// How the matrices are built, with that method's own settings.
    pub method: Method,
    /// Model for the IOR offsets.
    pub dispersion: DispersionModel,
    /// Colour matching functions weighting the samples.
    pub cmf: Cmf,
    /// Lines the offsets are normalised to.
    pub reference_line: ReferenceLine,
    /// A catalogued material whose measured dispersion replaces [`Config::dispersion`]
    /// for the offsets ([`Material::find`] looks one up by name).
    pub material: Option<&'static Material>,
    /// The linear RGB the matrices act on: the renderer's working colour space.
    pub colour_space: ColourSpace,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            samples: 4,
            method: Method::default(),
            dispersion: DispersionModel::Cauchy,
            cmf: Cmf::Wyman,
            reference_line: ReferenceLine::SodiumD,
            material: None,
            colour_space: ColourSpace::Srgb,
        }
    }
}

impl Config {
    /// The diagonal method with `samples` samples placed by `mode` over the
    /// default range, corrected; everything else as [`Config::default`].
    pub fn diagonal(samples: usize, mode: Mode) -> Config {
        Config {
            samples,
            method: Method::Diagonal(Diagonal {
                mode,
                ..Diagonal::default()
            }),
            ..Config::default()
        }
    }

    /// The spectral method with `samples` bins, one frame and its default
    /// observer (CIE 1931 2° at 1 nm); everything else as [`Config::default`].
    pub fn spectral(samples: usize) -> Config {
        Config {
            samples,
            method: Method::Spectral(Spectral::default()),
            cmf: MethodKind::Spectral.default_cmf(),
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
        match &self.method {
            Method::Spectral(spectral) => self.validate_spectral(spectral),
            Method::Diagonal(diagonal) => self.validate_diagonal(diagonal),
        }
    }

    fn validate_spectral(&self, spectral: &Spectral) -> Result<(), Error> {
        if !(1..=MAX_FRAMES).contains(&spectral.frames) {
            return Err(Error::FrameCount {
                got: spectral.frames,
                max: MAX_FRAMES,
            });
        }
        // The spectral method places its own bins over 380-780 nm: the
        // observer must cover those bins.
        let (lo, hi) = crate::colour::grid::VisibleGrid::RANGE_NM;
        match self.cmf.table_range() {
            Some((t_lo, t_hi)) if t_lo > lo || t_hi < hi => Err(Error::ObserverTooNarrow {
                cmf: self.cmf.name(),
            }),
            _ => Ok(()),
        }
    }

    fn validate_diagonal(&self, diagonal: &Diagonal) -> Result<(), Error> {
        let WavelengthRange { min_nm, max_nm } = diagonal.range;
        for (setting, value) in [(Setting::Min, min_nm), (Setting::Max, max_nm)] {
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
        if min_nm >= max_nm {
            return Err(Error::EmptyRange {
                min: min_nm,
                max: max_nm,
            });
        }
        if diagonal.mode == Mode::Fraunhofer && !(3..=4).contains(&self.samples) {
            return Err(Error::FraunhoferCount { got: self.samples });
        }
        let uses_range = diagonal.mode.uses_range();
        if let (true, Some(material)) = (uses_range, self.material) {
            let (valid_min, valid_max) = material_range(material);
            if min_nm < valid_min || max_nm > valid_max {
                return Err(Error::MaterialRange {
                    material: material.name,
                    published: material.valid_nm,
                    valid_min,
                    valid_max,
                    min: min_nm,
                    max: max_nm,
                });
            }
        }
        let table = self.cmf.table_range().filter(|_| uses_range);
        if let Some((table_min, table_max)) =
            table.filter(|&(table_min, table_max)| min_nm < table_min || max_nm > table_max)
        {
            return Err(Error::RangeOutsideTable {
                table: self.cmf.name(),
                table_min,
                table_max,
                min: min_nm,
                max: max_nm,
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
/// range joined with `MATERIAL_CHECKED_NM`.
pub fn material_range(material: &Material) -> (f64, f64) {
    (
        material.valid_nm.0.min(MATERIAL_CHECKED_NM.0),
        material.valid_nm.1.max(MATERIAL_CHECKED_NM.1),
    )
}
