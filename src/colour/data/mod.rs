//! Published data tables, each in its own file with its source named at the top.

// Measured values that happen to lie near 1/π or e are data, not approximations of them.
#![allow(clippy::approx_constant)]

pub(super) mod cie1931_1nm;
pub(super) mod cie1931_5nm;
pub(super) mod cie1964_1nm;
pub(super) mod cie2015_10deg_1nm;
pub(super) mod cie2015_2deg_1nm;
pub(super) mod d65;
pub(super) mod mallett2019;
pub(super) mod reflectances;
