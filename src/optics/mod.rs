//! Optics: how the index of refraction varies with wavelength, as analytic
//! models relative to reference lines or as catalogued materials.

pub mod dispersion;
pub mod materials;
