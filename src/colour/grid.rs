//! The visible grid: the 380–780 nm range that the spectral method partitions
//! and that the judging integrates, at 1 nm.

/// The visible range at 1 nm steps, 380, 381, …, 780 nm (401 wavelengths).
///
/// sRGB, the CIE tables and the Mallett–Yuksel basis all cover it; every spectral
/// integral in the crate runs over it, so the bins of the spectral method tile
/// exactly the wavelengths the truth is rendered at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct VisibleGrid;

impl VisibleGrid {
    /// First wavelength, nm.
    pub(crate) const FIRST_NM: usize = 380;
    /// Last wavelength, nm.
    pub(crate) const LAST_NM: usize = 780;
    /// Number of wavelengths (1 nm apart).
    pub(crate) const LEN: usize = Self::LAST_NM - Self::FIRST_NM + 1;
    /// The range as (first, last) in nm.
    pub(crate) const RANGE_NM: (f64, f64) = (Self::FIRST_NM as f64, Self::LAST_NM as f64);

    /// The wavelength of grid point `i`, nm.
    pub(crate) fn wavelength(i: usize) -> f64 {
        (Self::FIRST_NM + i) as f64
    }

    /// Every grid wavelength in increasing order.
    pub(crate) fn wavelengths() -> impl ExactSizeIterator<Item = f64> {
        (0..Self::LEN).map(Self::wavelength)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn covers_380_to_780_at_1nm() {
        assert_eq!(VisibleGrid::LEN, 401);
        let all: Vec<f64> = VisibleGrid::wavelengths().collect();
        assert_eq!((all[0], all[400]), VisibleGrid::RANGE_NM);
        assert_eq!(all[200], 580.0);
    }
}
