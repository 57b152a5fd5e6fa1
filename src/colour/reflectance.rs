//! Measured reflectance spectra on their published grids, and how to read them
//! between the measured wavelengths.

/// A published set of reflectance spectra sharing one evenly spaced wavelength grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SpectrumSet {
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
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.spectra.len()
    }

    /// Every spectrum, in the published order.
    pub(crate) fn iter(&self) -> impl Iterator<Item = Reflectance> + '_ {
        self.spectra.iter().map(|&(name, values)| Reflectance {
            name,
            start_nm: self.start_nm,
            step_nm: self.step_nm,
            values,
        })
    }

    /// The spectrum called `name` (exact match).
    #[cfg(test)]
    pub(crate) fn get(&self, name: &str) -> Option<Reflectance> {
        self.iter().find(|r| r.name == name)
    }

    /// The first and last measured wavelengths, nm.
    #[cfg(test)]
    pub(crate) fn range_nm(&self) -> (f64, f64) {
        self.iter()
            .next()
            .map_or((self.start_nm, self.start_nm), |r| r.range_nm())
    }
}

/// One measured reflectance spectrum on an evenly spaced grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Reflectance {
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
    #[cfg(test)]
    pub(crate) fn range_nm(&self) -> (f64, f64) {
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
    pub(crate) fn at(&self, lambda_nm: f64) -> f64 {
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
    pub(crate) fn resample(&self, first_nm: f64, last_nm: f64, step_nm: f64) -> Vec<f64> {
        let count = ((last_nm - first_nm) / step_nm + 1e-9).floor() as usize + 1;
        (0..count)
            .map(|i| self.at(first_nm + i as f64 * step_nm))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let resampled = r.resample(400.0, 420.0, 5.0);
        let want = [0.2, 0.3, 0.4, 0.6, 0.8];
        assert_eq!(resampled.len(), want.len());
        for (got, want) in resampled.iter().zip(want) {
            assert!((got - want).abs() < 1e-15, "{resampled:?}");
        }
        // The last wavelength is kept when rounding puts it a hair past the end.
        assert_eq!(r.resample(400.0, 420.0, 20.0 / 3.0).len(), 4);
    }
}
