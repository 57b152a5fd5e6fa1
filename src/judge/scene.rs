//! The judging scene: a periodic 1-D strip of reflectance spectra under D65,
//! with sharp edges between them and against white and black, and the
//! medium's dispersion it is seen through.

use crate::Choice;
use crate::choice::choice;
use crate::colour::grid::VisibleGrid;
use crate::colour::spectra;
use crate::optics::dispersion::ReferenceLines;
use crate::optics::materials::Material;

/// Default patch width, pixels.
pub const DEFAULT_PATCH_PX: usize = 32;

// `pub` for `specgen::judge::experimental` (feature `research`); without it the
// scene is the judge's own.
#[cfg_attr(not(feature = "research"), allow(unreachable_pub))]
/// One region of the scene: a reflectance at 1 nm over 380–780 nm.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    /// Sample name (e.g. "CES 12", "white").
    pub name: String,
    /// Reflectance at 380, 381, …, 780 nm.
    pub reflectance: Vec<f64>,
}

#[cfg_attr(not(feature = "research"), allow(unreachable_pub))]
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

#[cfg_attr(not(feature = "research"), allow(unreachable_pub))]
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

    /// The strip as one row of regions: patch i over [i·w, (i + 1)·w).
    pub(crate) fn layout(&self) -> Layout {
        let w = self.patch_px as f64;
        let regions: Vec<(f64, usize)> =
            (0..self.patches.len()).map(|i| (i as f64 * w, i)).collect();
        Layout::new(&regions, self.width() as f64)
    }
}

/// The normalised dispersion u(λ) of the medium at 380, 381, …, 780 nm.
pub fn medium_offsets(material: &Material, lines: &ReferenceLines) -> Vec<f64> {
    (0..VisibleGrid::LEN)
        .map(|i| material.normalised_offset(VisibleGrid::wavelength(i), lines))
        .collect()
}

/// One row layout: regions between ascending edges, repeating with period
/// `edges.last()`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Layout {
    /// `patches.len() + 1` ascending positions, pixels; the first is 0.
    pub(crate) edges: Vec<f64>,
    /// Palette index of each region.
    pub(crate) patches: Vec<usize>,
}

impl Layout {
    pub(crate) fn new(regions: &[(f64, usize)], width: f64) -> Layout {
        // `regions` are (start, palette index), ascending from 0; regions that
        // rounding left empty are dropped rather than kept as zero-width cells.
        let mut edges = vec![0.0];
        let mut patches = Vec::new();
        for (i, &(start, patch)) in regions.iter().enumerate() {
            let end = regions.get(i + 1).map_or(width, |r| r.0);
            if end > start {
                if !patches.is_empty() {
                    edges.push(start);
                }
                patches.push(patch);
            }
        }
        edges.push(width);
        Layout { edges, patches }
    }

    /// The region at position `p`, and the start of the period it falls in.
    pub(crate) fn locate(&self, p: f64) -> (usize, f64) {
        let n = self.patches.len();
        let period = self.edges[n];
        let q = p.rem_euclid(period);
        let k = self.edges[1..].partition_point(|&e| e <= q).min(n - 1);
        (k, p - q)
    }

    /// From region `k` of the period starting at `base`, the region holding `p`
    /// at or beyond it: usually the next one, so step there before searching.
    pub(crate) fn advance(&self, mut k: usize, mut base: f64, p: f64) -> (usize, f64) {
        let n = self.patches.len();
        for _ in 0..4 {
            k += 1;
            if k == n {
                k = 0;
                base += self.edges[n];
            }
            if p < base + self.edges[k + 1] {
                return (k, base);
            }
        }
        self.locate(p)
    }
}

choice! {
    /// Which spectra a scene shows.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum SceneSet {
        /// `spectra::judging_sets`: held out from every fit.
        Judging = "judging",
        /// `spectra::training_sets`: what the spectral method's placement was fitted on.
        Training = "training",
        /// `emitters::wide_gamut`: LEDs and
        /// lasers clipped into Rec.2020, mostly outside sRGB; held out from every fit.
        WideGamut = "wide-gamut",
    }
}
