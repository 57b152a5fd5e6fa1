//! Colorimetry under D65: an observer's weights on the visible grid.

use crate::colour::grid::VisibleGrid;
use crate::colour::illuminant::d65;
use crate::colour::observer::Cmf;
use crate::colour::value::Xyz;

/// An observer under D65 tabulated at 1 nm over the [`VisibleGrid`], normalised so that a perfect
/// white reflector has Y = 1.
// Public for the judge's observer; without the judge only the basis fit reads it.
#[cfg_attr(not(feature = "judge"), allow(unreachable_pub))]
#[derive(Debug, Clone)]
pub struct Colorimetry {
    /// CMF(λ)·D65(λ) / Σ ȳ·D65 at 380, 381, …, 780 nm: the XYZ each
    /// wavelength adds per unit of reflectance.
    pub weights: Vec<Xyz>,
    /// XYZ of a perfect reflector.
    #[cfg_attr(not(feature = "judge"), allow(dead_code))]
    pub white: Xyz,
}

#[cfg_attr(not(feature = "judge"), allow(unreachable_pub))]
impl Colorimetry {
    /// Tabulate `cmf` under D65.
    pub fn new(cmf: Cmf) -> Colorimetry {
        let raw: Vec<Xyz> = VisibleGrid::wavelengths()
            .map(|l| cmf.sample(l) * d65(l))
            .collect();
        let y: f64 = raw.iter().map(|w| w.0[1]).sum();
        let weights: Vec<Xyz> = raw.iter().map(|w| Xyz(w.0.map(|v| v / y))).collect();
        let white = weights.iter().copied().sum();
        Colorimetry { weights, white }
    }

    /// XYZ of a reflectance tabulated at 1 nm over 380–780 nm.
    pub fn xyz(&self, reflectance: &[f64]) -> Xyz {
        self.weights
            .iter()
            .zip(reflectance)
            .map(|(&w, &r)| w * r)
            .sum()
    }
}

/// The observer the judge integrates with: CIE 1931 2° at 1 nm.
impl Default for Colorimetry {
    fn default() -> Self {
        Colorimetry::new(Cmf::Cie1931)
    }
}
