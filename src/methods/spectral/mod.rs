//! The spectral method: bins that partition the visible range.
//!
//! The linear-sRGB input `c` is read as the reflectance spectrum ρ(λ) = b(λ)·c
//! through a spectral-upsampling basis b (by default Mallett & Yuksel's 2019
//! basis, [`crate::colour::basis`]), lit by D65. Sample n stands for bin n of a partition of 380–780 nm and gets
//!
//! ```text
//! K_n = M_XYZ→sRGB · ∫_bin n CMF(λ)·D65(λ)·b(λ)ᵀ dλ / ∫ ȳ(λ)·D65(λ) dλ
//! ```
//!
//! so that a pixel's colour is the observer's response to the spectrum, bin by
//! bin, each bin seen through its own refraction. Σ K_n is the basis's
//! reproduction of the sRGB primaries (the identity to about 1e-3); the small
//! residual is divided out on the right, so Σ K_n = I exactly. As the bins get
//! narrower the approximation converges to a spectral render of the upsampled
//! spectrum, unlike the diagonal method, whose error stops falling.
//!
//! Placement ([`Placement::default_for`]): for N up to [`FITTED_MAX_SAMPLES`]
//! the bin edges and sample wavelengths are the fitted ones of [`FITTED`];
//! for larger N the edges sit at equal quantiles of a placement density
//! p(λ) = w(λ)^α · |du/dλ|^β, with w = (x̄ + ȳ + z̄)·D65 the observer's
//! sensitivity and u the normalised dispersion (many narrow bins where the eye
//! is sensitive and where the refraction changes fastest), and each bin's offset
//! is the w-weighted mean of u over the bin. Both were fitted on the training
//! scene of `judge::eval` (feature `judge`): `cargo run -p specgen-research --release
//! -- spectral --write` regenerates `spectral_fit.rs`. A sample's reported wavelength is
//! where u takes its offset.
//!
//! Temporal sequences ([`generate_frames`], [`FrameScheme`], `scheme.rs`;
//! `sequence.rs`; the fitted orders in the generated `fitted.rs`) keep the bins and
//! cut each into M strata: frame f samples one stratum of every bin, with that
//! stratum's own matrix, and is then corrected so that its matrices sum to I.
//! Over the M frames every stratum is visited once, so the frame average tends
//! to the per-nanometre limit ([`per_nanometre`]) as M grows.
//!
//! The method has no mode, range or correction to set ([`crate::Spectral`]): the bins
//! always cover 380–780 nm and the matrices always sum to the identity.
//!
//! In a working space other than sRGB ([`crate::colour::working_space`]),
//! M_XYZ→sRGB becomes the space's conversion from D65-relative XYZ and b the
//! basis read in the space's coordinates ([`crate::colour::basis::Basis::in_space`]).
//! With an sRGB basis (Mallett–Yuksel, fitted) that is b·A⁻¹, A the space's
//! conversion from linear sRGB, so K_n = A·K_n(sRGB)·A⁻¹: the same light
//! transport as in sRGB. The `gamut` basis is built for the space instead.

// The tuning knobs are public through `crate::experimental`, from these modules.
// Without the `research` feature nothing outside the crate reads them, and the
// alternatives the defaults were chosen against stay for the research crate.
mod cumulative;
mod fitted;
#[cfg(any(test, feature = "research"))]
#[cfg_attr(not(feature = "research"), allow(unreachable_pub))]
pub(crate) mod fitted_file;
#[cfg_attr(not(feature = "research"), allow(dead_code, unreachable_pub))]
pub(crate) mod frames;
#[cfg_attr(not(feature = "research"), allow(dead_code, unreachable_pub))]
pub(crate) mod placement;
#[cfg_attr(not(feature = "research"), allow(dead_code, unreachable_pub))]
pub(crate) mod response;
#[cfg_attr(not(feature = "research"), allow(dead_code, unreachable_pub))]
pub(crate) mod scheme;
mod sequence;

pub(crate) use frames::{generate_frame, generate_frames};
pub(crate) use response::basis_of;
