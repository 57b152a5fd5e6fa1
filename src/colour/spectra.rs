//! Measured reflectance spectra: sets of published surface colours to build and
//! judge dispersion matrices on.
//!
//! [`training_sets`] are the samples a method may be fitted to; [`judging_sets`]
//! are held out for scoring, so that a score measures how a method does on
//! surfaces it has not seen. Each set keeps the spacing it was published at;
//! [`Reflectance::at`](crate::colour::reflectance::Reflectance::at) interpolates.

use crate::colour::data::reflectances::{CES_CIE224, TCS_CIE1995};
#[cfg(feature = "judge")]
use crate::colour::data::reflectances::{COLORCHECKER_N_OHTA, PMC_LUO2024};
pub(crate) use crate::colour::reflectance::SpectrumSet;

/// Spectra a method may be fitted to: the 99 CES of CIE 224:2017 and the 14
/// test colour samples of CIE 13.3-1995.
pub(crate) fn training_sets() -> &'static [SpectrumSet] {
    static SETS: [SpectrumSet; 2] = [CES_CIE224, TCS_CIE1995];
    &SETS
}

/// Spectra held out for judging, never for fitting: the ColorChecker Classic as
/// Ohta measured it (the spectra ISO 17321-1 tabulates) and Luo's
/// preferred-memory-colour chart. No sample in them is in [`training_sets`].
#[cfg(feature = "judge")]
pub(crate) fn judging_sets() -> &'static [SpectrumSet] {
    static SETS: [SpectrumSet; 2] = [COLORCHECKER_N_OHTA, PMC_LUO2024];
    &SETS
}

/// The set called `name` among the training and judging sets (exact match).
#[cfg(test)]
fn set(name: &str) -> Option<&'static SpectrumSet> {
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
