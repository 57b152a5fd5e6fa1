//! Measured reflectance spectra: sets of published surface colours to build and
//! judge dispersion matrices on.
//!
//! [`training_sets`] are the samples a method may be fitted to; [`judging_sets`]
//! are held out for scoring, so that a score measures how a method does on
//! surfaces it has not seen. Each set keeps the spacing it was published at;
//! [`Reflectance::at`] interpolates.

use crate::data::reflectances::{CES_CIE224, COLORCHECKER_N_OHTA, PMC_LUO2024, TCS_CIE1995};

/// A published set of reflectance spectra sharing one evenly spaced wavelength grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumSet {
    /// Short name of the set.
    pub name: &'static str,
    /// Where the numbers come from.
    pub source: &'static str,
    /// First wavelength of the grid, nm.
    pub start_nm: f64,
    /// Grid spacing, nm.
    pub step_nm: f64,
    /// (sample name, reflectance factor 0–1 at each grid wavelength), in the
    /// published order.
    pub spectra: &'static [(&'static str, &'static [f64])],
}

impl SpectrumSet {
    /// Number of spectra in the set.
    pub fn len(&self) -> usize {
        self.spectra.len()
    }

    /// Whether the set has no spectra.
    pub fn is_empty(&self) -> bool {
        self.spectra.is_empty()
    }

    /// Every spectrum, in the published order.
    pub fn iter(&self) -> impl Iterator<Item = Reflectance> + '_ {
        self.spectra.iter().map(|&(name, values)| Reflectance {
            name,
            start_nm: self.start_nm,
            step_nm: self.step_nm,
            values,
        })
    }

    /// The spectrum called `name` (exact match).
    pub fn get(&self, name: &str) -> Option<Reflectance> {
        self.iter().find(|r| r.name == name)
    }

    /// The first and last measured wavelengths, nm.
    pub fn range_nm(&self) -> (f64, f64) {
        self.iter()
            .next()
            .map_or((self.start_nm, self.start_nm), |r| r.range_nm())
    }
}

/// One measured reflectance spectrum on an evenly spaced grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reflectance {
    /// The sample's name in its set.
    pub name: &'static str,
    /// Wavelength of `values[0]`, nm.
    pub start_nm: f64,
    /// Spacing of `values`, nm.
    pub step_nm: f64,
    /// Reflectance factor (0–1) at `start_nm + i · step_nm`.
    pub values: &'static [f64],
}

impl Reflectance {
    /// The first and last measured wavelengths, nm.
    pub fn range_nm(&self) -> (f64, f64) {
        let last = self.values.len().saturating_sub(1) as f64;
        (self.start_nm, self.start_nm + last * self.step_nm)
    }

    /// The reflectance at `lambda_nm`: linear interpolation between the measured
    /// values, exact at the measured wavelengths.
    ///
    /// Outside the measured range the nearest end value holds (constant
    /// extension): a surface does not turn black just past where the instrument
    /// stopped, and CIE 015 recommends the nearest measured value for data missing
    /// at the ends of a range. NaN gives NaN.
    pub fn at(&self, lambda_nm: f64) -> f64 {
        let Some(&last) = self.values.last() else {
            return f64::NAN;
        };
        if lambda_nm.is_nan() {
            return f64::NAN;
        }
        let x = (lambda_nm - self.start_nm) / self.step_nm;
        if x <= 0.0 {
            return self.values[0];
        }
        let i = x.floor() as usize;
        if i + 1 >= self.values.len() {
            return last;
        }
        let t = x - i as f64;
        self.values[i] * (1.0 - t) + self.values[i + 1] * t
    }

    /// The reflectance at `first_nm`, `first_nm + step_nm`, … up to and including
    /// `last_nm` (for example 380–780 nm at 1 nm), through [`Reflectance::at`].
    pub fn resample(&self, first_nm: f64, last_nm: f64, step_nm: f64) -> Vec<f64> {
        let count = ((last_nm - first_nm) / step_nm + 1e-9).floor() as usize + 1;
        (0..count)
            .map(|i| self.at(first_nm + i as f64 * step_nm))
            .collect()
    }
}

/// Spectra a method may be fitted to: the 99 CES of CIE 224:2017 and the 14
/// test colour samples of CIE 13.3-1995.
pub fn training_sets() -> &'static [SpectrumSet] {
    static SETS: [SpectrumSet; 2] = [CES_CIE224, TCS_CIE1995];
    &SETS
}

/// Spectra held out for judging, never for fitting: the ColorChecker Classic as
/// Ohta measured it (the spectra ISO 17321-1 tabulates) and Luo's
/// preferred-memory-colour chart. No sample in them is in [`training_sets`].
pub fn judging_sets() -> &'static [SpectrumSet] {
    static SETS: [SpectrumSet; 2] = [COLORCHECKER_N_OHTA, PMC_LUO2024];
    &SETS
}

/// The set called `name` among the training and judging sets (exact match).
pub fn set(name: &str) -> Option<&'static SpectrumSet> {
    training_sets()
        .iter()
        .chain(judging_sets())
        .find(|s| s.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all() -> impl Iterator<Item = &'static SpectrumSet> {
        training_sets().iter().chain(judging_sets())
    }

    #[test]
    fn sets_have_their_published_sizes_and_ranges() {
        let shape = |name: &str| {
            let s = set(name).unwrap();
            (s.len(), s.range_nm(), s.step_nm)
        };
        assert_eq!(shape("CIE 224:2017 CES"), (99, (380.0, 780.0), 5.0));
        assert_eq!(shape("CIE 13.3-1995 TCS"), (14, (360.0, 830.0), 5.0));
        assert_eq!(shape("ColorChecker N Ohta"), (24, (380.0, 780.0), 5.0));
        assert_eq!(shape("PMC"), (30, (400.0, 700.0), 10.0));
        assert!(set("nope").is_none());
    }

    #[test]
    fn every_spectrum_is_a_reflectance_on_its_grid() {
        for s in all() {
            assert!(!s.source.is_empty());
            let width = s.spectra[0].1.len();
            for r in s.iter() {
                assert_eq!(r.values.len(), width, "{} {}", s.name, r.name);
                assert!(
                    r.values.iter().all(|v| (0.0..=1.0).contains(v)),
                    "{} {}",
                    s.name,
                    r.name
                );
            }
            let mut names: Vec<_> = s.iter().map(|r| r.name).collect();
            names.sort_unstable();
            names.dedup();
            assert_eq!(names.len(), s.len(), "{}: duplicate names", s.name);
        }
    }

    #[test]
    fn published_values() {
        let ces = set("CIE 224:2017 CES").unwrap();
        assert_eq!(ces.spectra[0].0, "CES01");
        assert_eq!(ces.spectra[98].0, "CES99");
        assert_eq!(ces.get("CES03").unwrap().at(380.0), 1e-05);
        assert_eq!(ces.get("CES04").unwrap().at(385.0), 0.47793);
        let tcs = set("CIE 13.3-1995 TCS").unwrap();
        // CIE 13.3 TCS01 (7.5 R 6/4) at 360 and 400 nm.
        let tcs01 = tcs.get("TCS01").unwrap();
        assert_eq!((tcs01.at(360.0), tcs01.at(380.0)), (0.116, 0.219));
        let ohta = set("ColorChecker N Ohta").unwrap();
        assert_eq!(ohta.get("dark skin").unwrap().at(380.0), 0.048);
        let pmc = set("PMC").unwrap();
        // Luo (2024) tabulates percent: Caucasian 18.74 % at 420 nm.
        assert_eq!(pmc.get("Caucasian").unwrap().at(420.0), 0.1874);
    }

    #[test]
    fn judging_is_disjoint_from_training() {
        for judge in judging_sets() {
            assert!(training_sets().iter().all(|t| t.name != judge.name));
            for r in judge.iter() {
                for t in training_sets() {
                    assert!(t.iter().all(|s| s.values != r.values), "{}", r.name);
                }
            }
        }
    }

    #[test]
    fn interpolates_inside_and_holds_the_ends_outside() {
        let r = Reflectance {
            name: "ramp",
            start_nm: 400.0,
            step_nm: 10.0,
            values: &[0.2, 0.4, 0.8],
        };
        assert_eq!(r.at(400.0), 0.2);
        assert_eq!(r.at(410.0), 0.4);
        assert_eq!(r.at(420.0), 0.8);
        assert!((r.at(405.0) - 0.3).abs() < 1e-15);
        assert!((r.at(417.5) - 0.7).abs() < 1e-15);
        assert_eq!(r.at(300.0), 0.2);
        assert_eq!(r.at(420.1), 0.8);
        assert_eq!(r.at(1e9), 0.8);
        assert!(r.at(f64::NAN).is_nan());
        assert_eq!(r.range_nm(), (400.0, 420.0));
        assert_eq!(r.resample(400.0, 420.0, 5.0).len(), 5);
    }

    #[test]
    fn resampled_to_1nm_keeps_the_measured_values() {
        let pmc = set("PMC").unwrap();
        for r in pmc.iter() {
            // PMC is tabulated from 400 to 700 nm; 780 nm holds the last row.
            let fine = r.resample(400.0, 780.0, 1.0);
            assert_eq!(fine.len(), 381);
            for (i, &v) in r.values.iter().enumerate() {
                assert_eq!(fine[10 * i], v, "{} at {} nm", r.name, 400 + 10 * i);
            }
            assert_eq!(fine[380], r.values[r.values.len() - 1]);
        }
    }
}
