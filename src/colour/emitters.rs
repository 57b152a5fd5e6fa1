//! Saturated light sources inside Rec.2020, for judging wide-gamut working spaces.
//!
//! Measured surface colours (ColorChecker, memory colours) lie well inside sRGB.
//! What a Rec.2020 or ACES pipeline adds is light more saturated than that:
//! LEDs, lasers, neon. These spectra are defined physically rather than
//! measured, so they are exact and need no licence:
//!
//! - LEDs: Gaussian emission bands, FWHM 20 nm with peaks every 10 nm from 450
//!   to 650 nm, and FWHM 40 nm with peaks every 20 nm from 460 to 640 nm;
//! - lasers: 2 nm FWHM lines at 445, 465, 520, 532, 638 and 650 nm (the lines of
//!   RGB laser projectors; 532 nm is Rec.2020's green primary).
//!
//! Many of these lie outside Rec.2020 (the violet-blue LEDs below its blue-red
//! edge, the cyan ones beyond its blue-green edge). Each is clipped into the
//! gamut the way a physical source gets there: mixed with the least D65 white
//! that lifts every Rec.2020 channel to at least [`MARGIN`] of the source's
//! largest channel before the mixing, which moves its chromaticity straight
//! towards white. Each is then scaled so its
//! largest Rec.2020 channel is 1, as bright as the white it sits next to in a
//! scene.
//!
//! A source is stored as its radiance relative to D65, a "reflectance" under
//! D65 that may exceed 1, so that it goes through the same integrals as
//! surfaces. None of these spectra is used to fit anything.

use crate::colour::colorimetry::Colorimetry;
use crate::colour::grid::VisibleGrid;
use crate::colour::illuminant::d65;
use crate::colour::observer::Cmf;
use crate::colour::working_space::ColourSpace;

/// The smallest Rec.2020 channel of a clipped source, as a fraction of its largest.
pub(crate) const MARGIN: f64 = 0.005;

/// (name, peak nm, FWHM nm) of every source, in the order of the scene.
pub(crate) fn sources() -> Vec<(String, f64, f64)> {
    let mut out = Vec::new();
    for peak in (450..=650).step_by(10) {
        out.push((format!("LED {peak} nm / 20 nm"), peak as f64, 20.0));
    }
    for peak in (460..=640).step_by(20) {
        out.push((format!("LED {peak} nm / 40 nm"), peak as f64, 40.0));
    }
    for peak in [445, 465, 520, 532, 638, 650] {
        out.push((format!("laser {peak} nm"), peak as f64, 2.0));
    }
    out
}

/// Every source as (name, radiance relative to D65 at 380, 381, …, 780 nm),
/// clipped into Rec.2020 and scaled as the module describes.
pub(crate) fn wide_gamut() -> Vec<(String, Vec<f64>)> {
    let colorimetry = Colorimetry::new(Cmf::Cie1931);
    let rec2020 = ColourSpace::Rec2020.matrices();
    let rgb = |r: &[f64]| rec2020.rgb_of(colorimetry.xyz(r)).0;
    let white = rgb(&[1.0; VisibleGrid::LEN]);
    sources()
        .into_iter()
        .map(|(name, peak, fwhm)| {
            let sigma = fwhm / (8.0 * std::f64::consts::LN_2).sqrt();
            let mut r: Vec<f64> = VisibleGrid::wavelengths()
                .map(|l| (-0.5 * ((l - peak) / sigma).powi(2)).exp() / d65(l))
                .collect();
            let c = rgb(&r);
            let floor = MARGIN * c.iter().copied().fold(f64::MIN, f64::max);
            let t = (0..3)
                .map(|k| (floor - c[k]) / white[k])
                .fold(0.0, f64::max);
            r.iter_mut().for_each(|v| *v += t);
            let c = rgb(&r);
            let scale = 1.0 / c.iter().copied().fold(f64::MIN, f64::max);
            r.iter_mut().for_each(|v| *v *= scale);
            (name, r)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_source_is_inside_rec2020_and_some_are_outside_srgb() {
        let colorimetry = Colorimetry::new(Cmf::Cie1931);
        let all = wide_gamut();
        assert_eq!(all.len(), 37);
        let mut outside_srgb = 0;
        for (name, r) in &all {
            assert!(r.iter().all(|v| *v >= 0.0), "{name}");
            let xyz = colorimetry.xyz(r);
            let c = ColourSpace::Rec2020.matrices().rgb_of(xyz).0;
            let max = c.iter().copied().fold(f64::MIN, f64::max);
            assert!((max - 1.0).abs() < 1e-12, "{name}: {c:?}");
            // Inside Rec.2020, by about the margin.
            assert!(c.iter().all(|&v| v > 0.5 * MARGIN), "{name}: {c:?}");
            let s = ColourSpace::Srgb.matrices().rgb_of(xyz).0;
            if s.iter().any(|&v| v < 0.0) {
                outside_srgb += 1;
            }
        }
        assert!(outside_srgb >= 30, "{outside_srgb} outside sRGB");
    }

    #[test]
    fn each_source_is_its_gaussian_plus_the_least_white_then_scaled() {
        // r = s·(g/D65 + t): s and t from the peak (g = 1) and from 100 nm past
        // it, then g = ½ checked at half the FWHM on either side.
        let colorimetry = Colorimetry::new(Cmf::Cie1931);
        let rec2020 = ColourSpace::Rec2020.matrices();
        let white = rec2020.rgb_of(colorimetry.xyz(&[1.0; VisibleGrid::LEN])).0;
        let at = |l: f64| (l - VisibleGrid::wavelength(0)).round() as usize;
        let mut clipped = 0;
        for ((name, r), (_, peak, fwhm)) in wide_gamut().iter().zip(sources()) {
            let far = if peak < 580.0 {
                peak + 100.0
            } else {
                peak - 100.0
            };
            let g_far =
                (-0.5 * (100.0 / (fwhm / (8.0 * std::f64::consts::LN_2).sqrt())).powi(2)).exp();
            let (a, b) = (1.0 / d65(peak), g_far / d65(far));
            let s = (r[at(peak)] - r[at(far)]) / (a - b);
            let t = r[at(peak)] / s - a;
            for l in [peak - fwhm / 2.0, peak + fwhm / 2.0] {
                let want = s * (0.5 / d65(l) + t);
                assert!(
                    (r[at(l)] - want).abs() < 1e-9 * r[at(peak)],
                    "{name} at {l}"
                );
            }
            // Before the white and the scale, the source's own colour c₀; the white
            // lifts its smallest channel to the margin of c₀'s largest.
            let c = rec2020.rgb_of(colorimetry.xyz(r)).0;
            let c0: Vec<f64> = (0..3).map(|k| c[k] / s - t * white[k]).collect();
            let floor = MARGIN * c0.iter().copied().fold(f64::MIN, f64::max);
            let lifted = (0..3)
                .map(|k| c0[k] + t * white[k])
                .fold(f64::MAX, f64::min);
            assert!(t > -1e-12, "{name}: {t}");
            if t > 1e-12 {
                assert!(
                    (lifted - floor).abs() < 1e-9 * floor,
                    "{name}: {lifted} {floor}"
                );
                clipped += 1;
            } else {
                assert!(c0.iter().all(|&v| v >= floor), "{name}: {c0:?}");
            }
        }
        assert!(clipped >= 10, "{clipped} clipped");
    }
}
