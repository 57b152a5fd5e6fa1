//! Everything that determines a table, validated in one place.

use crate::Choice;
use crate::choice::choice;
use crate::colour::basis::Basis;
use crate::colour::observer::Cmf;
use crate::colour::working_space::ColourSpace;
use crate::error::{Error, Setting};
use crate::methods::{Diagonal, Method, Spectral};
use crate::optics::dispersion::{DispersionModel, LINES_HELIUM_D, LINES_SODIUM_D, ReferenceLines};
use crate::optics::materials::Material;
use crate::sampling::{Mode, WavelengthRange};

/// Fewest samples a table can have.
pub(crate) const MIN_SAMPLES: usize = 3;
/// Most samples a table can have (a shader loop of more is no longer real-time).
pub(crate) const MAX_SAMPLES: usize = 1024;
/// Most frames a temporal sequence can have.
pub(crate) const MAX_FRAMES: usize = 1024;
/// Shortest wavelength bound accepted, nm (far ultraviolet; below it the
/// dispersion models leave any physical meaning and their offsets overflow).
pub(crate) const MIN_WAVELENGTH_NM: f64 = 1.0;
/// Longest wavelength bound accepted, nm (0.1 mm, far infrared).
pub(crate) const MAX_WAVELENGTH_NM: f64 = 100_000.0;

choice! {
    /// Which spectral lines the base IOR and the Abbe number refer to.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum ReferenceLine {
        /// Sodium D, 589.3 nm, with F 486.1 and C 656.3 nm: the reference tool's choice.
        SodiumD = "D",
        /// Helium d, 587.56 nm, with F 486.13 and C 656.27 nm: glTF's
        /// `KHR_materials_dispersion` (dispersion = 20/V_d).
        HeliumD = "d",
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
    /// Colour matching functions weighting the samples; `None`: the method's
    /// own ([`Config::cmf`] resolves it), as the command line leaves it to
    /// `--method` when no observer flag is given.
    pub cmf: Option<Cmf>,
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
            cmf: None,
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

    /// The spectral method with `samples` bins, one frame, its default
    /// observer (CIE 1931 2° at 1 nm) and the working space's best basis;
    /// everything else as [`Config::default`].
    pub fn spectral(samples: usize) -> Config {
        Config {
            samples,
            method: Method::Spectral(Spectral::default()),
            ..Config::default()
        }
    }

    /// The same configuration with the spectral method's `frames` per-frame
    /// sample sets (for temporal accumulation). A configuration of the
    /// diagonal method, which has no frames, becomes the spectral method's
    /// with its default basis; the other settings are kept.
    ///
    /// ```
    /// use specgen::{Config, Method};
    ///
    /// let config = Config::spectral(8).with_frames(4);
    /// assert_eq!(config.method.frames(), 4);
    /// let frames = specgen::generate_frames(&config)?;
    /// assert_eq!(frames.len(), 4);
    /// assert!(frames.iter().all(|table| table.samples.len() == 8));
    /// assert!(matches!(config.method, Method::Spectral(_)));
    /// # Ok::<(), specgen::Error>(())
    /// ```
    pub fn with_frames(self, frames: usize) -> Config {
        let basis = match self.method {
            Method::Spectral(spectral) => spectral.basis,
            Method::Diagonal(_) => None,
        };
        Config {
            method: Method::Spectral(Spectral { basis, frames }),
            ..self
        }
    }

    /// The observer the samples are weighted by: [`Config::cmf`]'s field
    /// where set, else the method's own (the reference tool's Wyman fit for
    /// the diagonal method, CIE 1931 2° at 1 nm for the spectral method,
    /// whose evaluation is defined on it).
    ///
    /// ```
    /// use specgen::{Cmf, Config, Method, Spectral};
    ///
    /// assert_eq!(Config::default().cmf(), Cmf::Wyman);
    /// let spectral = Config { method: Method::Spectral(Spectral::default()), ..Config::default() };
    /// assert_eq!(spectral.cmf(), Cmf::Cie1931);
    /// assert_eq!(Config { cmf: Some(Cmf::Cie1964), ..spectral }.cmf(), Cmf::Cie1964);
    /// ```
    pub fn cmf(&self) -> Cmf {
        self.cmf.unwrap_or(self.method.kind().default_cmf())
    }

    /// The spectral method's upsampling basis: its own where set, else the
    /// most accurate in the working space; `None` for the diagonal method,
    /// which reads no colour as a spectrum.
    pub fn basis(&self) -> Option<Basis> {
        match self.method {
            Method::Spectral(spectral) => Some(
                spectral
                    .basis
                    .unwrap_or(Basis::default_for(&self.colour_space)),
            ),
            Method::Diagonal(_) => None,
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
        match self.cmf().table_range() {
            Some((t_lo, t_hi)) if t_lo > lo || t_hi < hi => Err(Error::ObserverTooNarrow {
                cmf: self.cmf().name(),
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
            let (valid_min, valid_max) = material.accepted_nm();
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
        let table = self.cmf().table_range().filter(|_| uses_range);
        if let Some((table_min, table_max)) =
            table.filter(|&(table_min, table_max)| min_nm < table_min || max_nm > table_max)
        {
            return Err(Error::RangeOutsideTable {
                table: self.cmf().name(),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Setting;

    fn gaussian(min_nm: f64, max_nm: f64) -> Config {
        let mut config = Config::diagonal(8, Mode::Gaussian);
        if let Method::Diagonal(d) = &mut config.method {
            d.range = WavelengthRange { min_nm, max_nm };
        }
        config
    }

    fn refused(config: &Config) -> Setting {
        config.validate().expect_err("should be refused").setting()
    }

    #[test]
    fn reference_lines_are_the_published_wavelengths() {
        // The spectral lines in air as SCHOTT's optical glass catalogue lists
        // them: sodium D (doublet centre) 589.2938 nm, helium d 587.5618 nm,
        // hydrogen F (Hβ) 486.1327 nm and C (Hα) 656.2725 nm.
        let sodium = ReferenceLine::SodiumD.lines();
        assert!((sodium.reference - 589.2938).abs() < 0.01, "{sodium:?}");
        assert!((sodium.f - 486.1327).abs() < 0.05 && (sodium.c - 656.2725).abs() < 0.05);
        let helium = ReferenceLine::HeliumD.lines();
        assert!((helium.reference - 587.5618).abs() < 0.005, "{helium:?}");
        assert!((helium.f - 486.1327).abs() < 0.005 && (helium.c - 656.2725).abs() < 0.005);
        assert_eq!(ReferenceLine::SodiumD.name(), "D");
        assert_eq!(ReferenceLine::HeliumD.name(), "d");
    }

    #[test]
    fn constructors_set_what_they_name() {
        let d = Config::diagonal(5, Mode::Gaussian);
        assert_eq!(d.samples, 5);
        assert_eq!(
            d.method,
            Method::Diagonal(Diagonal {
                mode: Mode::Gaussian,
                range: WavelengthRange::default(),
                correct: true,
            })
        );
        assert_eq!(d.cmf(), Cmf::Wyman);
        let s = Config::spectral(7);
        assert_eq!(s.samples, 7);
        assert_eq!(s.method, Method::Spectral(Spectral::default()));
        assert_eq!(s.cmf(), Cmf::Cie1931);
    }

    #[test]
    fn the_observer_and_basis_follow_the_method_and_the_space() {
        let spectral = Config::spectral(6);
        assert_eq!((spectral.cmf, spectral.cmf()), (None, Cmf::Cie1931));
        assert_eq!(
            spectral.basis(),
            Some(Basis::default_for(&spectral.colour_space))
        );
        assert_eq!(Config::default().basis(), None);
        let chosen = Config {
            cmf: Some(Cmf::Cie1964),
            method: Method::Spectral(Spectral {
                basis: Some(Basis::Fitted),
                frames: 1,
            }),
            ..spectral.clone()
        };
        assert_eq!(
            (chosen.cmf(), chosen.basis()),
            (Cmf::Cie1964, Some(Basis::Fitted))
        );
        // The resolved values are what the table is made with.
        let named = Config {
            cmf: Some(spectral.cmf()),
            method: Method::Spectral(Spectral {
                basis: spectral.basis(),
                frames: 1,
            }),
            ..spectral.clone()
        };
        let samples = |c: &Config| crate::generate(c).unwrap().samples;
        assert_eq!(samples(&named), samples(&spectral));
    }

    #[test]
    fn with_frames_keeps_the_basis_and_makes_the_method_spectral() {
        let fitted = Config {
            method: Method::Spectral(Spectral {
                basis: Some(Basis::Fitted),
                frames: 1,
            }),
            ..Config::spectral(5)
        };
        assert_eq!(
            fitted.with_frames(3).method,
            Method::Spectral(Spectral {
                basis: Some(Basis::Fitted),
                frames: 3,
            })
        );
        let diagonal = Config::diagonal(8, Mode::Gaussian).with_frames(2);
        assert_eq!(
            diagonal.method,
            Method::Spectral(Spectral {
                basis: None,
                frames: 2
            })
        );
        assert_eq!((diagonal.samples, diagonal.cmf()), (8, Cmf::Cie1931));
    }

    #[test]
    fn sample_counts_at_the_limits() {
        for (n, ok) in [
            (2, false),
            (3, true),
            (MAX_SAMPLES, true),
            (MAX_SAMPLES + 1, false),
        ] {
            assert_eq!(
                Config::diagonal(n, Mode::Linear).validate().is_ok(),
                ok,
                "{n}"
            );
            assert_eq!(Config::spectral(n).validate().is_ok(), ok, "{n}");
        }
        assert_eq!(
            refused(&Config::diagonal(2, Mode::Linear)),
            Setting::Samples
        );
        // Fraunhofer has line sets of three and four only.
        for (n, ok) in [(3, true), (4, true), (5, false)] {
            assert_eq!(Config::diagonal(n, Mode::Fraunhofer).validate().is_ok(), ok);
        }
        assert_eq!(
            Config::diagonal(5, Mode::Fraunhofer).validate(),
            Err(Error::FraunhoferCount { got: 5 })
        );
    }

    #[test]
    fn frame_counts_at_the_limits() {
        for (frames, ok) in [
            (0, false),
            (1, true),
            (MAX_FRAMES, true),
            (MAX_FRAMES + 1, false),
        ] {
            let mut config = Config::spectral(8);
            config.method = Method::Spectral(Spectral {
                frames,
                ..Spectral::default()
            });
            assert_eq!(config.validate().is_ok(), ok, "{frames}");
        }
    }

    #[test]
    fn the_spectral_method_needs_an_observer_over_380_to_780() {
        // CIE 1931 and 1964 span 360-830 nm, the 5 nm table exactly 380-780 nm,
        // the CIE 2015 observers start at 390 nm.
        for (cmf, ok) in [
            (Cmf::Wyman, true),
            (Cmf::Cie1931Table5nm, true),
            (Cmf::Cie1931, true),
            (Cmf::Cie1964, true),
            (Cmf::Cie2015TwoDegree, false),
            (Cmf::Cie2015TenDegree, false),
        ] {
            let config = Config {
                cmf: Some(cmf),
                ..Config::spectral(8)
            };
            assert_eq!(config.validate().is_ok(), ok, "{cmf:?}");
        }
        let narrow = Config {
            cmf: Some(Cmf::Cie2015TwoDegree),
            ..Config::spectral(8)
        };
        assert_eq!(
            narrow.validate(),
            Err(Error::ObserverTooNarrow { cmf: "cie2015-2" })
        );
    }

    #[test]
    fn wavelength_bounds_and_their_order() {
        assert!(
            gaussian(MIN_WAVELENGTH_NM, MAX_WAVELENGTH_NM)
                .validate()
                .is_ok()
        );
        assert_eq!(refused(&gaussian(0.5, 700.0)), Setting::Min);
        assert_eq!(refused(&gaussian(400.0, 100_001.0)), Setting::Max);
        assert_eq!(refused(&gaussian(f64::NAN, 700.0)), Setting::Min);
        // An empty range is refused even in the mode that ignores it.
        assert_eq!(
            gaussian(500.0, 500.0).validate(),
            Err(Error::EmptyRange {
                min: 500.0,
                max: 500.0
            })
        );
        assert!(gaussian(500.0, 500.5).validate().is_ok());
        let mut fraunhofer = gaussian(600.0, 500.0);
        if let Method::Diagonal(d) = &mut fraunhofer.method {
            d.mode = Mode::Fraunhofer;
        }
        fraunhofer.samples = 4;
        assert!(fraunhofer.validate().is_err());
    }

    #[test]
    fn a_material_holds_over_its_published_range_and_the_visible() {
        // Sultanova et al. publish polycarbonate for 436.8-1052 nm, SCHOTT N-BK7
        // for 300-2500 nm and Peter's diamond for 226-644 nm.
        let pc = Material::find("polycarbonate").unwrap();
        assert_eq!(pc.accepted_nm(), (380.0, 1052.0));
        assert_eq!(
            Material::find("N-BK7").unwrap().accepted_nm(),
            (300.0, 2500.0)
        );
        assert_eq!(
            Material::find("diamond").unwrap().accepted_nm(),
            (226.0, 780.0)
        );
        let with_pc = |min, max| Config {
            material: Some(pc),
            ..gaussian(min, max)
        };
        assert!(with_pc(380.0, 1052.0).validate().is_ok());
        assert_eq!(refused(&with_pc(379.0, 700.0)), Setting::Min);
        assert_eq!(refused(&with_pc(400.0, 1053.0)), Setting::Max);
        // At its lower end exactly, the upper end is what is wrong.
        assert_eq!(refused(&with_pc(380.0, 1100.0)), Setting::Max);
        assert!(matches!(
            with_pc(300.0, 1100.0).validate(),
            Err(Error::MaterialRange {
                material: "polycarbonate",
                valid_min: 380.0,
                valid_max: 1052.0,
                ..
            })
        ));
        // Fraunhofer lines ignore the range, so the material does not judge it.
        let mut lines = with_pc(200.0, 1100.0);
        lines.method = Method::default();
        lines.samples = 4;
        assert!(lines.validate().is_ok());
    }

    #[test]
    fn a_tabulated_observer_must_cover_the_range() {
        let with_table = |min, max| Config {
            cmf: Some(Cmf::Cie1931Table5nm),
            ..gaussian(min, max)
        };
        assert!(with_table(380.0, 780.0).validate().is_ok());
        assert_eq!(refused(&with_table(379.9, 700.0)), Setting::Min);
        assert_eq!(refused(&with_table(400.0, 780.1)), Setting::Max);
        assert_eq!(refused(&with_table(380.0, 800.0)), Setting::Max);
        assert_eq!(
            with_table(370.0, 790.0).validate(),
            Err(Error::RangeOutsideTable {
                table: "cie1931-5nm",
                table_min: 380.0,
                table_max: 780.0,
                min: 370.0,
                max: 790.0,
            })
        );
        let mut lines = with_table(300.0, 900.0);
        lines.method = Method::default();
        lines.samples = 4;
        assert!(lines.validate().is_ok());
    }

    #[test]
    fn offsets_follow_the_material_data_sheet() {
        // SCHOTT's N-BK7 data sheet: n_F = 1.52238, n_d = 1.51680, n_C = 1.51432,
        // so (n_F − n_d)/(n_F − n_C) = 0.6923 and (n_C − n_d)/(n_F − n_C) = −0.3077.
        let config = Config {
            material: Some(Material::find("N-BK7").unwrap()),
            reference_line: ReferenceLine::HeliumD,
            ..Config::default()
        };
        assert!((config.offset_at(486.13) - 0.6923).abs() < 2e-3);
        assert!((config.offset_at(656.27) + 0.3077).abs() < 2e-3);
        // Without a material, Cauchy's 1/λ² law, 0 at D and 1 apart from F to C.
        let cauchy = Config::default();
        let expected = (1.0 / 500f64.powi(2) - 1.0 / 589.3f64.powi(2))
            / (1.0 / 486.1f64.powi(2) - 1.0 / 656.3f64.powi(2));
        assert!((cauchy.offset_at(500.0) - expected).abs() < 1e-12);
        assert!(cauchy.offset_at(700.0) < -0.4);
    }
}
