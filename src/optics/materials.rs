//! A catalogue of transparent materials and their measured dispersion.
//!
//! Each entry is a published dispersion formula with its coefficients exactly as
//! their source prints them. From a material's n(λ) the shader's two numbers
//! follow for any [`ReferenceLines`]: the base IOR n_ref and the Abbe number
//! V = (n_ref − 1)/(n_F − n_C). [`Material::normalised_offset`] is the measured
//! counterpart of [`crate::optics::dispersion::DispersionModel::offset`]: 0 at the
//! reference line, and n_F − n_C apart by 1 between the F and C lines.
//!
//! Glass makers and Malitson quote indices relative to air; Daimon & Masumura's
//! water is relative to vacuum (about 3.6e-4 higher). Both differ from each other
//! far less than a renderer can show.

use crate::error::Error;
use crate::optics::dispersion::{LINES_HELIUM_D, ReferenceLines};
use serde::Serialize;

/// A dispersion formula n(λ).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub(crate) enum Formula {
    /// Sellmeier: n² = 1 + Σᵢ Bᵢ·λ²/(λ² − Cᵢ), λ in µm, terms (Bᵢ, Cᵢ) with Cᵢ in µm².
    Sellmeier(&'static [(f64, f64)]),
}

impl Formula {
    /// n at `lambda_nm`; NaN below a resonance, where the formula has no real root.
    pub(crate) fn evaluate(&self, lambda_nm: f64) -> f64 {
        match self {
            Formula::Sellmeier(terms) => {
                let l2 = (lambda_nm * 1e-3).powi(2);
                let n2 = 1.0 + terms.iter().map(|&(b, c)| b * l2 / (l2 - c)).sum::<f64>();
                n2.sqrt()
            }
        }
    }
}

/// Every catalogued formula is checked smooth and monotonic over this range,
/// so a material holds over it as well as over its published range.
pub(crate) const MATERIAL_CHECKED_NM: (f64, f64) = (380.0, 780.0);

/// A catalogued material.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Material {
    /// Canonical name, the one the output writes; [`Material::find`] takes it or an alias.
    pub name: &'static str,
    /// Other names [`Material::find`] accepts.
    pub aliases: &'static [&'static str],
    /// Where the formula and its coefficients are published.
    pub source: &'static str,
    /// The dispersion formula.
    pub(crate) formula: Formula,
    /// The wavelengths, nm, the formula was fitted over; outside it is an
    /// extrapolation (still smooth and monotonic over 380–780 nm for every entry).
    pub valid_nm: (f64, f64),
}

impl Material {
    /// The refractive index at `lambda_nm`.
    pub fn refractive_index(&self, lambda_nm: f64) -> f64 {
        self.formula.evaluate(lambda_nm)
    }

    /// The index at the reference line of `lines` (n_d for `LINES_HELIUM_D`).
    pub fn reference_index(&self, lines: &ReferenceLines) -> f64 {
        self.refractive_index(lines.reference)
    }

    /// n_F − n_C, the principal dispersion for `lines`.
    pub(crate) fn principal_dispersion(&self, lines: &ReferenceLines) -> f64 {
        self.refractive_index(lines.f) - self.refractive_index(lines.c)
    }

    /// The Abbe number (n_ref − 1)/(n_F − n_C) for `lines`.
    pub fn abbe(&self, lines: &ReferenceLines) -> f64 {
        (self.reference_index(lines) - 1.0) / self.principal_dispersion(lines)
    }

    /// glTF `KHR_materials_dispersion`'s `dispersion` = 20/V_d (helium d lines).
    pub fn gltf_dispersion(&self) -> f64 {
        20.0 / self.abbe(&LINES_HELIUM_D)
    }

    /// (n(λ) − n_ref)/(n_F − n_C): the IOR offset the shader scales by
    /// (n_ref − 1)/V, so that `ior + ((ior − 1)/V)·offset` is this material's n(λ).
    pub fn normalised_offset(&self, lambda_nm: f64, lines: &ReferenceLines) -> f64 {
        (self.refractive_index(lambda_nm) - self.reference_index(lines))
            / self.principal_dispersion(lines)
    }

    /// The wavelengths over which the formula is used, nm: its published range
    /// joined with the visible 380–780 nm, over which every catalogued formula is
    /// checked smooth and monotonic.
    pub fn accepted_nm(&self) -> (f64, f64) {
        (
            self.valid_nm.0.min(MATERIAL_CHECKED_NM.0),
            self.valid_nm.1.max(MATERIAL_CHECKED_NM.1),
        )
    }

    /// Whether `query` names this material (see [`Material::find`]).
    fn answers_to(&self, query: &str) -> bool {
        let key = normalise(query);
        std::iter::once(self.name)
            .chain(self.aliases.iter().copied())
            .any(|n| normalise(n) == key)
    }
}

/// Names compared without case, hyphens, underscores or spaces.
fn normalise(name: &str) -> String {
    name.chars()
        .filter(|c| !matches!(c, '-' | '_' | ' '))
        .flat_map(char::to_lowercase)
        .collect()
}

/// A Malitson-style resonance wavelength λᵢ (µm) as the Sellmeier Cᵢ = λᵢ² (µm²),
/// so the published digits stay visible.
const fn squared(lambda_um: f64) -> f64 {
    lambda_um * lambda_um
}

const SCHOTT: &str = "SCHOTT AG, optical glass data sheet (Sellmeier B1–B3, C1–C3 in µm²; \
    indices relative to air)";

/// Every catalogued material, in the order [`Material::all`] lists them.
static CATALOGUE: &[Material] = &[
    Material {
        name: "N-BK7",
        aliases: &["BK7"],
        source: SCHOTT,
        formula: Formula::Sellmeier(&[
            (1.03961212, 0.00600069867),
            (0.231792344, 0.0200179144),
            (1.01046945, 103.560653),
        ]),
        valid_nm: (300.0, 2500.0),
    },
    Material {
        name: "N-SF10",
        aliases: &[],
        source: SCHOTT,
        formula: Formula::Sellmeier(&[
            (1.62153902, 0.0122241457),
            (0.256287842, 0.0595736775),
            (1.64447552, 147.468793),
        ]),
        valid_nm: (380.0, 2500.0),
    },
    Material {
        name: "N-SF11",
        aliases: &[],
        source: SCHOTT,
        formula: Formula::Sellmeier(&[
            (1.73759695, 0.013188707),
            (0.313747346, 0.0623068142),
            (1.89878101, 155.23629),
        ]),
        valid_nm: (370.0, 2500.0),
    },
    Material {
        name: "N-F2",
        aliases: &[],
        source: SCHOTT,
        formula: Formula::Sellmeier(&[
            (1.39757037, 0.00995906143),
            (0.159201403, 0.0546931752),
            (1.2686543, 119.248346),
        ]),
        valid_nm: (365.0, 2500.0),
    },
    Material {
        name: "fused-silica",
        aliases: &["silica", "fused quartz", "quartz glass", "SiO2"],
        source: "I. H. Malitson, \"Interspecimen comparison of the refractive index of \
            fused silica\", J. Opt. Soc. Am. 55, 1205–1209 (1965)",
        formula: Formula::Sellmeier(&[
            (0.6961663, squared(0.0684043)),
            (0.4079426, squared(0.1162414)),
            (0.8974794, squared(9.896161)),
        ]),
        valid_nm: (210.0, 3710.0),
    },
    Material {
        name: "diamond",
        aliases: &["C"],
        source: "F. Peter, \"Über Brechungsindizes und Absorptionskonstanten des Diamanten \
            zwischen 644 und 226 mµ\", Z. Phys. 15, 358–368 (1923); two-term Sellmeier fit \
            with resonances at 175 and 106 nm",
        formula: Formula::Sellmeier(&[(0.3306, squared(0.1750)), (4.3356, squared(0.1060))]),
        valid_nm: (226.0, 644.0),
    },
    Material {
        name: "sapphire",
        aliases: &["Al2O3", "corundum", "sapphire-o"],
        source: "I. H. Malitson and M. J. Dodge, \"Refractive index and birefringence of \
            synthetic sapphire\", J. Opt. Soc. Am. 62, 1405 (1972); ordinary ray",
        formula: Formula::Sellmeier(&[
            (1.4313493, squared(0.0726631)),
            (0.65054713, squared(0.1193242)),
            (5.3414021, squared(18.028251)),
        ]),
        valid_nm: (200.0, 5500.0),
    },
    Material {
        name: "water",
        aliases: &["H2O"],
        source: "M. Daimon and A. Masumura, \"Measurement of the refractive index of \
            distilled water from the near-infrared region to the ultraviolet region\", \
            Appl. Opt. 46, 3811–3820 (2007); 20 °C fit, relative to vacuum",
        formula: Formula::Sellmeier(&[
            (5.684027565e-1, 5.101829712e-3),
            (1.726177391e-1, 1.821153936e-2),
            (2.086189578e-2, 2.620722293e-2),
            (1.130748688e-1, 1.069792721e1),
        ]),
        valid_nm: (182.0, 1129.0),
    },
    Material {
        name: "polycarbonate",
        aliases: &["PC"],
        source: "N. Sultanova, S. Kasarova and I. Nikolov, \"Dispersion properties of \
            optical polymers\", Acta Phys. Pol. A 116, 585–587 (2009)",
        formula: Formula::Sellmeier(&[(1.4182, 0.021304)]),
        valid_nm: (436.8, 1052.0),
    },
    Material {
        name: "PMMA",
        aliases: &["acrylic", "acrylic glass", "plexiglass"],
        source: "N. Sultanova, S. Kasarova and I. Nikolov, \"Dispersion properties of \
            optical polymers\", Acta Phys. Pol. A 116, 585–587 (2009)",
        formula: Formula::Sellmeier(&[(1.1819, 0.011313)]),
        valid_nm: (437.0, 1052.0),
    },
];

impl Material {
    /// Every catalogued material.
    pub fn all() -> &'static [Material] {
        CATALOGUE
    }

    /// The catalogued material called `name` or one of its aliases, ignoring case,
    /// hyphens, underscores and spaces (`"n-bk7"`, `"N BK7"`, `"nbk7"` and `"BK7"`
    /// all find N-BK7), or the error that names what was asked for.
    pub fn find(name: &str) -> Result<&'static Material, Error> {
        CATALOGUE
            .iter()
            .find(|m| m.answers_to(name))
            .ok_or_else(|| Error::UnknownMaterial {
                name: name.to_string(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optics::dispersion::LINES_SODIUM_D;

    fn get(name: &str) -> &'static Material {
        Material::find(name).unwrap_or_else(|_| panic!("{name} not catalogued"))
    }

    #[test]
    fn datasheet_nd_and_vd() {
        // (name, n_d, V_d) as the makers' data sheets and Malitson print them.
        for (name, nd, vd) in [
            ("N-BK7", 1.51680, 64.17),
            ("N-SF10", 1.72828, 28.53),
            ("N-SF11", 1.78472, 25.68),
            ("N-F2", 1.62005, 36.43),
            ("fused-silica", 1.45846, 67.82),
        ] {
            let m = get(name);
            let n = m.reference_index(&LINES_HELIUM_D);
            let v = m.abbe(&LINES_HELIUM_D);
            assert!((n - nd).abs() < 1e-4, "{name}: n_d = {n}");
            assert!((v - vd).abs() < 0.05, "{name}: V_d = {v}");
        }
    }

    #[test]
    fn crystals_liquids_and_polymers_match_handbook_values() {
        // Diamond: n_D 2.417 and B–G (430.8–686.7 nm) dispersion 0.044, as gemmology quotes.
        let diamond = get("diamond");
        assert!((diamond.reference_index(&LINES_SODIUM_D) - 2.417).abs() < 1e-3);
        let bg = diamond.refractive_index(430.8) - diamond.refractive_index(686.7);
        assert!((bg - 0.044).abs() < 1e-3, "diamond B–G {bg}");
        // Sapphire, ordinary ray: n_D 1.768, V_d 72.2.
        let sapphire = get("sapphire");
        assert!((sapphire.reference_index(&LINES_SODIUM_D) - 1.768).abs() < 5e-4);
        assert!((sapphire.abbe(&LINES_HELIUM_D) - 72.2).abs() < 0.2);
        // Water at 20 °C: n_D 1.33299 in air, 1.33336 relative to vacuum.
        let water = get("water");
        assert!((water.reference_index(&LINES_SODIUM_D) - 1.33336).abs() < 5e-5);
        assert!((water.abbe(&LINES_HELIUM_D) - 55.8).abs() < 0.3);
        // Polymers: n_D of PC 1.585 and PMMA 1.491 to the spread between grades.
        assert!((get("PC").reference_index(&LINES_SODIUM_D) - 1.585).abs() < 2e-3);
        assert!((get("PMMA").reference_index(&LINES_SODIUM_D) - 1.491).abs() < 2e-3);
    }

    #[test]
    fn offsets_are_normalised_to_the_lines() {
        for m in Material::all() {
            for lines in [LINES_SODIUM_D, LINES_HELIUM_D] {
                assert_eq!(m.normalised_offset(lines.reference, &lines), 0.0);
                let span =
                    m.normalised_offset(lines.f, &lines) - m.normalised_offset(lines.c, &lines);
                assert!((span - 1.0).abs() < 1e-12, "{}: {span}", m.name);
                // The shader's reconstruction gives back the material's own n(λ).
                let (ior, v) = (m.reference_index(&lines), m.abbe(&lines));
                for lambda in [400.0, 550.0, 700.0] {
                    let shader = ior + (ior - 1.0) / v * m.normalised_offset(lambda, &lines);
                    assert!((shader - m.refractive_index(lambda)).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn index_falls_with_wavelength_over_the_visible() {
        for m in Material::all() {
            let mut previous = f64::INFINITY;
            for lambda in (380..=780).map(f64::from) {
                let n = m.refractive_index(lambda);
                assert!(n.is_finite() && n > 1.0, "{} at {lambda}: {n}", m.name);
                assert!(n < previous, "{} rises at {lambda} nm", m.name);
                previous = n;
            }
            assert!(m.abbe(&LINES_HELIUM_D) > 0.0);
        }
    }

    #[test]
    fn lookup_ignores_case_and_separators() {
        for query in ["N-BK7", "n-bk7", "N BK7", "n_bk7", "NBK7", "bk7"] {
            assert_eq!(
                Material::find(query).ok().map(|m| m.name),
                Some("N-BK7"),
                "{query}"
            );
        }
        assert_eq!(
            Material::find("Fused Silica").ok().map(|m| m.name),
            Some("fused-silica")
        );
        assert_eq!(
            Material::find("fused_silica").ok().map(|m| m.name),
            Some("fused-silica")
        );
        assert_eq!(
            Material::find("sio2").ok().map(|m| m.name),
            Some("fused-silica")
        );
        assert_eq!(
            Material::find("n-sf11").ok().map(|m| m.name),
            Some("N-SF11")
        );
        assert_eq!(Material::find("h2o").ok().map(|m| m.name), Some("water"));
        assert_eq!(Material::find("acrylic").ok().map(|m| m.name), Some("PMMA"));
        assert!(Material::find("unobtainium").is_err());
        assert!(Material::find("").is_err());
    }

    #[test]
    fn names_are_unambiguous() {
        let mut keys: Vec<String> = Material::all()
            .iter()
            .flat_map(|m| std::iter::once(m.name).chain(m.aliases.iter().copied()))
            .map(normalise)
            .collect();
        let count = keys.len();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), count, "two materials share a name");
        for m in Material::all() {
            assert!(
                !m.source.is_empty() && m.valid_nm.0 < m.valid_nm.1,
                "{}",
                m.name
            );
        }
    }

    #[test]
    fn gltf_dispersion_is_twenty_over_vd() {
        let bk7 = get("N-BK7");
        assert!((bk7.gltf_dispersion() - 20.0 / 64.17).abs() < 1e-4);
    }
}
