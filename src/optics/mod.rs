//! Optics: how the index of refraction varies with wavelength, as analytic
//! models relative to reference lines or as catalogued materials.

pub(crate) mod dispersion;
pub(crate) mod materials;
