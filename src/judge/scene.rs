//! The judging scene: a periodic 1-D strip of reflectance spectra under D65,
//! with sharp edges between them and against white and black, and the
//! medium's dispersion it is seen through.

use crate::Choice;
use crate::colour::grid::VisibleGrid;
use crate::colour::spectra;
use crate::optics::dispersion::ReferenceLines;
use crate::optics::materials::Material;
use serde::Serialize;

/// Default patch width, pixels.
pub const DEFAULT_PATCH_PX: usize = 32;

/// One region of the scene: a reflectance at 1 nm over 380–780 nm.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    /// Sample name (e.g. "CES 12", "white").
    pub name: String,
    /// Reflectance at 380, 381, …, 780 nm.
    pub reflectance: Vec<f64>,
}

/// A periodic 1-D strip of patches of equal width.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// What the scene shows.
    pub name: String,
    /// The patches from left to right.
    pub patches: Vec<Patch>,
    /// Width of every patch, pixels.
    pub patch_px: usize,
}

impl Scene {
    /// The standard scene of `set`, every spectrum resampled to 1 nm over 380–780 nm.
    pub fn standard(set: SceneSet, patch_px: usize) -> Scene {
        let sets = match set {
            SceneSet::Judging => spectra::judging_sets(),
            SceneSet::Training => spectra::training_sets(),
            SceneSet::WideGamut => {
                let patches = crate::colour::emitters::wide_gamut()
                    .into_iter()
                    .map(|(name, reflectance)| Patch { name, reflectance })
                    .collect();
                return Scene::from_spectra(set.name(), patches, patch_px);
            }
        };
        let patches = sets
            .iter()
            .flat_map(|s| s.iter().map(move |r| (s.name, r)))
            .map(|(set_name, r)| Patch {
                name: format!("{set_name}: {}", r.name),
                reflectance: r.resample(
                    VisibleGrid::FIRST_NM as f64,
                    VisibleGrid::LAST_NM as f64,
                    1.0,
                ),
            })
            .collect();
        Scene::from_spectra(set.name(), patches, patch_px)
    }

    /// Lay out `spectra` as `s_i, white, s_i, black, s_i` for each i in turn, so
    /// every sample meets white, black and its neighbour in the list.
    pub fn from_spectra(name: &str, spectra: Vec<Patch>, patch_px: usize) -> Scene {
        let white = Patch {
            name: "white".into(),
            reflectance: vec![1.0; VisibleGrid::LEN],
        };
        let black = Patch {
            name: "black".into(),
            reflectance: vec![0.0; VisibleGrid::LEN],
        };
        let mut patches = Vec::with_capacity(spectra.len() * 5);
        for s in spectra {
            patches.push(s.clone());
            patches.push(white.clone());
            patches.push(s.clone());
            patches.push(black.clone());
            patches.push(s);
        }
        Scene {
            name: name.to_string(),
            patches,
            patch_px: patch_px.max(1),
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> usize {
        self.patches.len() * self.patch_px
    }

    /// Index of the patch at position `x` (pixels, periodic).
    pub(super) fn patch_at(&self, x: f64) -> usize {
        let period = self.width() as f64;
        let p = x.rem_euclid(period);
        ((p / self.patch_px as f64) as usize).min(self.patches.len() - 1)
    }
}

/// The normalised dispersion u(λ) of the medium at 380, 381, …, 780 nm.
pub fn medium_offsets(material: &Material, lines: &ReferenceLines) -> Vec<f64> {
    (0..VisibleGrid::LEN)
        .map(|i| material.normalised_offset(VisibleGrid::wavelength(i), lines))
        .collect()
}

/// Which spectra a scene shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SceneSet {
    /// `spectra::judging_sets`: held out from every fit.
    Judging,
    /// `spectra::training_sets`: what the spectral method's placement was fitted on.
    Training,
    /// `emitters::wide_gamut`: LEDs and
    /// lasers clipped into Rec.2020, mostly outside sRGB; held out from every fit.
    #[serde(rename = "wide-gamut")]
    WideGamut,
}

impl Choice for SceneSet {
    const ALL: &'static [SceneSet] = &[SceneSet::Judging, SceneSet::Training, SceneSet::WideGamut];

    fn name(self) -> &'static str {
        match self {
            SceneSet::Judging => "judging",
            SceneSet::Training => "training",
            SceneSet::WideGamut => "wide-gamut",
        }
    }
}
