//! Working colour spaces: the linear RGB a renderer shades in.
//!
//! A space is three primaries and a white point, as CIE 1931 xy
//! chromaticities. Its RGB → XYZ matrix is the normalised primary matrix of
//! SMPTE RP 177-1993: the primaries' XYZ columns, each scaled so that
//! RGB (1, 1, 1) is the white at Y = 1, in full double precision.
//!
//! Every colour specgen reads is relative to D65 (the scene is lit by D65; an
//! engine's sRGB textures are D65). A space whose white is not D65 (the ACES
//! spaces, whose white is near D60) receives that content through a Bradford
//! adaptation from D65 to its white, as ACES' own sRGB input transforms and
//! engines' colour pipelines do (Unreal's working-colour-space conversions,
//! OpenColorIO's ACES configurations): D65 white becomes RGB (1, 1, 1), and
//! the operator K_n that specgen writes for the space is the sRGB operator seen
//! through that conversion. [`SpaceMatrices::xyz_to_rgb`] is the whole map
//! from D65-relative XYZ into the space's RGB.
//!
//! `srgb` keeps the rounded published matrices of [`crate::colour::space`] (the
//! reference tool's), so that its output is unchanged.

use crate::colour::adaptation::{bradford, xy_to_xyz};
use crate::colour::matrix::Mat3;
use crate::colour::space::{SRGB_TO_XYZ, XYZ_TO_SRGB};
use crate::colour::value::{Rgb, Xyz};
pub(crate) use crate::error::PrimariesProblem;
use crate::error::{Error, Setting};
use serde::Serialize;
use serde::ser::{SerializeStruct, Serializer};

/// CIE D65 as ITU-R BT.709, BT.2020 and SMPTE EG 432-1 (Display P3) give it.
pub(crate) const D65_XY: [f64; 2] = [0.3127, 0.3290];
/// The ACES white point (SMPTE ST 2065-1:2012, near D60).
pub(crate) const ACES_WHITE_XY: [f64; 2] = [0.32168, 0.33767];

/// Three primaries and a white point, CIE 1931 xy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Primaries {
    /// Red, green and blue primaries, (x, y) each.
    pub rgb: [[f64; 2]; 3],
    /// The white point, (x, y): the colour of RGB (1, 1, 1).
    pub white: [f64; 2],
}

impl Primaries {
    /// Check that the primaries span a gamut containing the white point.
    pub(crate) fn check(&self) -> Result<(), PrimariesProblem> {
        let all = self.rgb.iter().flatten().chain(&self.white);
        if all.clone().any(|v| !v.is_finite()) {
            return Err(PrimariesProblem::NonFinite);
        }
        let [r, g, b] = self.rgb;
        let cross = |o: [f64; 2], p: [f64; 2], q: [f64; 2]| {
            (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])
        };
        let area = cross(r, g, b);
        // Relative to the triangle's size, so that nearly coincident points count.
        let side = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
        let longest = side(r, g).max(side(g, b)).max(side(b, r));
        if longest == 0.0 || area.abs() <= 1e-6 * longest * longest {
            return Err(PrimariesProblem::Collinear);
        }
        if self.white[1] <= 0.0 {
            return Err(PrimariesProblem::WhiteNoLuminance);
        }
        let w = self.white;
        let inside = [cross(w, g, b), cross(r, w, b), cross(r, g, w)]
            .iter()
            .all(|&a| a / area > 1e-9);
        if !inside {
            return Err(PrimariesProblem::WhiteOutside);
        }
        Ok(())
    }

    /// The normalised primary matrix (SMPTE RP 177): RGB → XYZ with the white at
    /// Y = 1. Assumes valid primaries ([`ColourSpace::validate`]).
    pub fn npm(&self) -> Mat3 {
        // Columns x, y, z = 1 − x − y of each primary (any scale: the white fixes it).
        let mut p = [[0.0; 3]; 3];
        for (c, [x, y]) in self.rgb.iter().enumerate() {
            p[0][c] = *x;
            p[1][c] = *y;
            p[2][c] = 1.0 - x - y;
        }
        let p = Mat3(p);
        let white = xy_to_xyz(self.white);
        let scale = p
            .inverse()
            .expect("checked primaries are not collinear")
            .apply(white.0);
        Mat3(p.0.map(|row| [0, 1, 2].map(|c| row[c] * scale[c])))
    }

    /// Whether the white point is D65 ([`D65_XY`]) exactly.
    pub(crate) fn is_d65(&self) -> bool {
        self.white == D65_XY
    }
}

/// A linear working colour space.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum ColourSpace {
    /// Linear sRGB / ITU-R BT.709 primaries, D65: what every real-time engine
    /// renders in by default. Uses the reference tool's rounded matrices.
    #[default]
    Srgb,
    /// Display P3 (SMPTE EG 432-1 P3 primaries with D65), linear.
    DisplayP3,
    /// ITU-R BT.2020 primaries, D65, linear.
    Rec2020,
    /// ACEScg: AP1 primaries, ACES white (SMPTE ST 2065-1 / Academy S-2014-004).
    AcesCg,
    /// ACES2065-1: AP0 primaries, ACES white (SMPTE ST 2065-1).
    Aces2065_1,
    /// Primaries and white given by the user.
    Custom(Primaries),
}

impl ColourSpace {
    /// The named spaces, in the order `--help` lists them.
    pub const NAMED: [ColourSpace; 5] = [
        ColourSpace::Srgb,
        ColourSpace::DisplayP3,
        ColourSpace::Rec2020,
        ColourSpace::AcesCg,
        ColourSpace::Aces2065_1,
    ];

    /// Other spellings [`ColourSpace::from_name`] accepts, with what they mean.
    #[cfg(any(feature = "cli", test))]
    pub(crate) const ALIASES: [(&'static str, ColourSpace); 3] = [
        ("rec709", ColourSpace::Srgb),
        ("p3-d65", ColourSpace::DisplayP3),
        ("ap1", ColourSpace::AcesCg),
    ];

    /// The name used on the command line and in JSON (`custom` for given primaries).
    pub fn name(&self) -> &'static str {
        match self {
            ColourSpace::Srgb => "srgb",
            ColourSpace::DisplayP3 => "display-p3",
            ColourSpace::Rec2020 => "rec2020",
            ColourSpace::AcesCg => "acescg",
            ColourSpace::Aces2065_1 => "aces2065-1",
            ColourSpace::Custom(_) => "custom",
        }
    }

    /// The named space called `name` (case-insensitive, aliases included).
    #[cfg(any(feature = "cli", test))]
    pub(crate) fn from_name(name: &str) -> Result<ColourSpace, Error> {
        let lower = name.to_ascii_lowercase();
        ColourSpace::NAMED
            .iter()
            .map(|s| (s.name(), *s))
            .chain(ColourSpace::ALIASES)
            .find(|(n, _)| *n == lower)
            .map(|(_, s)| s)
            .ok_or_else(|| Error::UnknownColourSpace {
                name: name.to_string(),
            })
    }

    /// Whether this is sRGB, whose output is the reference tool's.
    pub fn is_srgb(&self) -> bool {
        *self == ColourSpace::Srgb
    }

    /// The primaries and white point, as the standards give them.
    pub fn primaries(&self) -> Primaries {
        let p = |rgb: [[f64; 2]; 3], white: [f64; 2]| Primaries { rgb, white };
        match self {
            // ITU-R BT.709-6, item 1.3.
            ColourSpace::Srgb => p([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]], D65_XY),
            // SMPTE EG 432-1:2010 (P3 primaries) with D65, as Apple's Display P3.
            ColourSpace::DisplayP3 => p([[0.680, 0.320], [0.265, 0.690], [0.150, 0.060]], D65_XY),
            // ITU-R BT.2020-2, table 3.
            ColourSpace::Rec2020 => p([[0.708, 0.292], [0.170, 0.797], [0.131, 0.046]], D65_XY),
            // Academy S-2014-004 (ACEScg), AP1.
            ColourSpace::AcesCg => p(
                [[0.713, 0.293], [0.165, 0.830], [0.128, 0.044]],
                ACES_WHITE_XY,
            ),
            // SMPTE ST 2065-1:2012, AP0.
            ColourSpace::Aces2065_1 => p(
                [[0.7347, 0.2653], [0.0, 1.0], [0.0001, -0.0770]],
                ACES_WHITE_XY,
            ),
            ColourSpace::Custom(p) => *p,
        }
    }

    /// Check a custom space's primaries (the named ones are always valid).
    pub fn validate(&self) -> Result<(), Error> {
        match self {
            ColourSpace::Custom(p) => p.check().map_err(|problem| Error::InvalidPrimaries {
                setting: match problem {
                    PrimariesProblem::WhiteOutside | PrimariesProblem::WhiteNoLuminance => {
                        Setting::White
                    }
                    PrimariesProblem::NonFinite if p.white.iter().any(|v| !v.is_finite()) => {
                        Setting::White
                    }
                    _ => Setting::Primaries,
                },
                problem,
            }),
            _ => Ok(()),
        }
    }

    /// Every matrix of the space, computed together; see [`SpaceMatrices`]
    /// for which are the reference tool's rounded sRGB pair and which exact.
    pub fn matrices(&self) -> SpaceMatrices {
        // Linear sRGB → XYZ as the exact inverse of the rounded XYZ → sRGB.
        let srgb_to_xyz_exact = || {
            XYZ_TO_SRGB
                .inverse()
                .expect("the sRGB matrix is invertible")
        };
        match self {
            ColourSpace::Srgb => SpaceMatrices {
                xyz_to_rgb: XYZ_TO_SRGB,
                rgb_to_xyz: SRGB_TO_XYZ,
                rgb_to_xyz_exact: srgb_to_xyz_exact(),
                srgb_to_rgb: Mat3::IDENTITY,
                rgb_to_srgb: Mat3::IDENTITY,
            },
            _ => {
                let p = self.primaries();
                let inverse = p.npm().inverse().expect("checked primaries are invertible");
                let xyz_to_rgb = if p.is_d65() {
                    inverse
                } else {
                    inverse * bradford(xy_to_xyz(D65_XY), xy_to_xyz(p.white))
                };
                let exact = xyz_to_rgb
                    .inverse()
                    .expect("checked primaries are invertible");
                SpaceMatrices {
                    xyz_to_rgb,
                    rgb_to_xyz: exact,
                    rgb_to_xyz_exact: exact,
                    srgb_to_rgb: xyz_to_rgb * srgb_to_xyz_exact(),
                    rgb_to_srgb: XYZ_TO_SRGB * exact,
                }
            }
        }
    }

    /// One line naming the space for comments and captions: its name, primaries
    /// and white, and the adaptation when the white is not D65.
    pub fn describe(&self) -> String {
        let p = self.primaries();
        let xy = |c: [f64; 2]| format!("{} {}", c[0], c[1]);
        // sRGB's white is D65 too.
        let adaptation = if p.is_d65() {
            ""
        } else {
            ", D65 content Bradford-adapted to this white"
        };
        format!(
            "colour space {} (primaries xy R {}, G {}, B {}; white {}{adaptation})",
            self.name(),
            xy(p.rgb[0]),
            xy(p.rgb[1]),
            xy(p.rgb[2]),
            xy(p.white),
        )
    }
}

/// The matrices of a working space, each under one name ([`ColourSpace::matrices`]).
///
/// "XYZ" is D65-relative: a space whose white is not D65 (the ACES spaces)
/// receives D65 content through a Bradford adaptation to its white, so that
/// D65 white becomes RGB (1, 1, 1).
///
/// sRGB keeps the reference tool's rounded published pair (Lindbloom's sRGB
/// matrices, [`xyz_to_rgb`](SpaceMatrices::xyz_to_rgb) and
/// [`rgb_to_xyz`](SpaceMatrices::rgb_to_xyz)), which are inverses of each
/// other only to about 1e-7, so that its output stays the reference tool's;
/// [`rgb_to_xyz_exact`](SpaceMatrices::rgb_to_xyz_exact) is the exact inverse
/// for round trips. Every other space's matrices are computed in full double
/// precision, and its `rgb_to_xyz` is the exact one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpaceMatrices {
    /// D65-relative XYZ → the space's RGB: the inverse normalised primary
    /// matrix after any adaptation; for sRGB the rounded published XYZ → sRGB.
    pub xyz_to_rgb: Mat3,
    /// The space's RGB → D65-relative XYZ as the diagonal method reads colours:
    /// for sRGB the rounded published sRGB → XYZ, otherwise the same as
    /// [`rgb_to_xyz_exact`](SpaceMatrices::rgb_to_xyz_exact).
    pub rgb_to_xyz: Mat3,
    /// The exact inverse of [`xyz_to_rgb`](SpaceMatrices::xyz_to_rgb), for
    /// round trips that must return what they were given (scoring, previews).
    pub rgb_to_xyz_exact: Mat3,
    /// Linear sRGB → the space (A), through D65-relative XYZ: the identity for
    /// sRGB. An engine brings sRGB textures into the space with this matrix.
    pub srgb_to_rgb: Mat3,
    /// The space → linear sRGB (A⁻¹): the identity for sRGB.
    pub rgb_to_srgb: Mat3,
}

impl SpaceMatrices {
    /// The space's RGB of D65-relative `xyz` ([`SpaceMatrices::xyz_to_rgb`]).
    pub(crate) fn rgb_of(&self, xyz: Xyz) -> Rgb {
        Rgb(self.xyz_to_rgb.apply(xyz.0))
    }

    /// D65-relative XYZ of `rgb` by the exact inverse
    /// ([`SpaceMatrices::rgb_to_xyz_exact`]): what scoring reads colours back with.
    #[cfg(feature = "judge")]
    pub(crate) fn xyz_of(&self, rgb: Rgb) -> Xyz {
        Xyz(self.rgb_to_xyz_exact.apply(rgb.0))
    }
}

/// `{"name": …, "primaries": [xr, yr, xg, yg, xb, yb], "white": [x, y]}`.
impl Serialize for ColourSpace {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let p = self.primaries();
        let primaries: Vec<f64> = p.rgb.iter().flatten().copied().collect();
        let mut s = serializer.serialize_struct("ColourSpace", 3)?;
        s.serialize_field("name", self.name())?;
        s.serialize_field("primaries", &primaries)?;
        s.serialize_field("white", &p.white)?;
        s.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_white_must_lie_inside_by_more_than_a_billionth_of_the_area() {
        // Primaries (0, 0), (1, 0), (0, 1): twice the area is 1, and the white's
        // weight against the blue-red side is its x exactly.
        let at = |x: f64| {
            Primaries {
                rgb: [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
                white: [x, 0.3],
            }
            .check()
        };
        assert_eq!(at(1e-9), Err(PrimariesProblem::WhiteOutside));
        assert_eq!(at(2e-9), Ok(()));
    }

    #[test]
    fn descriptions_name_the_adaptation_only_for_another_white() {
        let line = |s: ColourSpace| s.describe();
        assert!(!line(ColourSpace::Srgb).contains("Bradford"));
        assert!(!line(ColourSpace::DisplayP3).contains("Bradford"));
        assert!(line(ColourSpace::DisplayP3).starts_with(
            "colour space display-p3 (primaries xy R 0.68 0.32, G 0.265 0.69, B 0.15 0.06; white 0.3127 0.329"
        ));
        assert!(
            line(ColourSpace::AcesCg)
                .ends_with("white 0.32168 0.33767, D65 content Bradford-adapted to this white)")
        );
    }

    #[test]
    fn names_round_trip() {
        for s in ColourSpace::NAMED {
            assert_eq!(ColourSpace::from_name(s.name()), Ok(s));
        }
        assert_eq!(ColourSpace::from_name("Rec709"), Ok(ColourSpace::Srgb));
        assert!(matches!(
            ColourSpace::from_name("adobe-rgb"),
            Err(Error::UnknownColourSpace { .. })
        ));
    }

    #[test]
    fn srgb_keeps_the_reference_matrices() {
        let s = ColourSpace::Srgb;
        let m = s.matrices();
        assert_eq!(m.xyz_to_rgb, XYZ_TO_SRGB);
        assert_eq!(m.rgb_to_xyz, SRGB_TO_XYZ);
        assert_eq!(m.rgb_to_xyz_exact, XYZ_TO_SRGB.inverse().unwrap());
        assert_ne!(m.rgb_to_xyz_exact, SRGB_TO_XYZ);
        assert_ne!(s.primaries().npm(), SRGB_TO_XYZ);
        assert_eq!(m.srgb_to_rgb, Mat3::IDENTITY);
        assert_eq!(m.rgb_to_srgb, Mat3::IDENTITY);
        // Elsewhere the exact inverse is the only one.
        let p3 = ColourSpace::DisplayP3.matrices();
        assert_eq!(p3.rgb_to_xyz, p3.rgb_to_xyz_exact);
        assert_eq!(p3.rgb_to_xyz_exact, p3.xyz_to_rgb.inverse().unwrap());
        // The NPM of the BT.709 primaries agrees with the rounded matrix (whose
        // white is the tabulated D65, not the rounded chromaticity).
        assert!(s.primaries().npm().max_abs_diff(&SRGB_TO_XYZ) < 3e-4);
    }

    #[test]
    fn degenerate_primaries_are_refused() {
        let good = ColourSpace::Rec2020.primaries();
        let with = |f: &dyn Fn(&mut Primaries)| {
            let mut p = good;
            f(&mut p);
            p.check()
        };
        assert_eq!(good.check(), Ok(()));
        assert_eq!(
            with(&|p| p.rgb[1] = [0.4195, 0.169]),
            Err(PrimariesProblem::Collinear)
        );
        assert_eq!(
            with(&|p| p.white = [0.8, 0.1]),
            Err(PrimariesProblem::WhiteOutside)
        );
        assert_eq!(
            with(&|p| p.rgb[0][0] = f64::NAN),
            Err(PrimariesProblem::NonFinite)
        );
        assert_eq!(
            with(&|p| p.rgb[2] = p.rgb[0]),
            Err(PrimariesProblem::Collinear)
        );
        assert_eq!(ColourSpace::Aces2065_1.primaries().check(), Ok(()));
    }

    #[test]
    fn the_collinear_threshold_is_relative_to_the_longest_side() {
        // A sliver of height h on a side of length 2, far from the origin so that
        // the side lengths depend on differences only: its area 2h against the
        // threshold 1e-6 · 2² = 4e-6, on both sides (and under 1e-6 · 2.24², what
        // a side of √5 would give).
        let sliver = |h: f64| Primaries {
            rgb: [[10.0, 10.0], [12.0, 10.0], [11.0, 10.0 + h]],
            white: [11.0, 10.0 + h / 3.0],
        };
        assert_eq!(sliver(2.2e-6).check(), Ok(()));
        assert_eq!(sliver(1e-6).check(), Err(PrimariesProblem::Collinear));
    }

    #[test]
    fn a_non_finite_white_is_the_whites_problem() {
        let p = ColourSpace::Rec2020.primaries();
        let setting = |space: ColourSpace| match space.validate() {
            Err(Error::InvalidPrimaries {
                setting,
                problem: PrimariesProblem::NonFinite,
            }) => setting,
            other => panic!("{other:?}"),
        };
        let white = Primaries {
            white: [f64::NAN, 0.3],
            ..p
        };
        assert_eq!(setting(ColourSpace::Custom(white)), Setting::White);
        let mut rgb = p;
        rgb.rgb[1][1] = f64::INFINITY;
        assert_eq!(setting(ColourSpace::Custom(rgb)), Setting::Primaries);
    }

    #[test]
    fn the_order_of_the_primaries_does_not_matter() {
        // Clockwise (red, blue, green) turns every signed area negative.
        let p = ColourSpace::Rec2020.primaries();
        let [r, g, b] = p.rgb;
        let clockwise = Primaries {
            rgb: [r, b, g],
            ..p
        };
        assert_eq!(clockwise.check(), Ok(()));
        let outside = Primaries {
            white: [0.8, 0.1],
            ..clockwise
        };
        assert_eq!(outside.check(), Err(PrimariesProblem::WhiteOutside));
    }

    #[test]
    fn the_aces_primaries_give_the_published_matrices() {
        // SMPTE ST 2065-1 (AP0) and Academy S-2014-004 (AP1): RGB → XYZ, to the
        // ten decimals the documents print.
        let ap0 = Mat3([
            [0.952_552_395_9, 0.0, 0.000_093_678_6],
            [0.343_966_449_8, 0.728_166_096_6, -0.072_132_546_4],
            [0.0, 0.0, 1.008_825_184_4],
        ]);
        let ap1 = Mat3([
            [0.662_454_181_1, 0.134_004_206_5, 0.156_187_687_0],
            [0.272_228_716_8, 0.674_081_765_8, 0.053_689_517_4],
            [-0.005_574_649_5, 0.004_060_733_5, 1.010_339_100_3],
        ]);
        let npm0 = ColourSpace::Aces2065_1.primaries().npm();
        let npm1 = ColourSpace::AcesCg.primaries().npm();
        assert!(npm0.max_abs_diff(&ap0) < 1e-9, "{npm0:?}");
        assert!(npm1.max_abs_diff(&ap1) < 1e-9, "{npm1:?}");
    }

    #[test]
    fn a_space_with_another_white_maps_d65_white_to_its_own() {
        // XYZ is D65-relative: Bradford to the ACES white, then the space's inverse
        // NPM, takes D65's white to (1, 1, 1).
        let d65 = xy_to_xyz(D65_XY).0;
        for space in [ColourSpace::AcesCg, ColourSpace::Aces2065_1] {
            let white = space.matrices().xyz_to_rgb.apply(d65);
            for v in white {
                assert!((v - 1.0).abs() < 1e-12, "{space:?}: {white:?}");
            }
        }
    }

    #[test]
    fn the_conversions_from_and_to_srgb_are_inverses_and_the_published_ones() {
        // ITU-R BT.2087-0: linear Rec.2020 → linear sRGB (BT.709), four decimals.
        let bt2087 = Mat3([
            [1.6605, -0.5876, -0.0728],
            [-0.1246, 1.1329, -0.0083],
            [-0.0182, -0.1006, 1.1187],
        ]);
        let m = ColourSpace::Rec2020.matrices();
        assert!(
            m.rgb_to_srgb.max_abs_diff(&bt2087) < 1e-3,
            "{:?}",
            m.rgb_to_srgb
        );
        for space in ColourSpace::NAMED {
            let m = space.matrices();
            let round = m.rgb_to_srgb * m.srgb_to_rgb;
            assert!(round.max_abs_diff(&Mat3::IDENTITY) < 1e-12, "{space:?}");
        }
    }

    #[test]
    fn a_white_outside_or_without_luminance_is_the_whites_problem() {
        let with_white = |white: [f64; 2]| {
            ColourSpace::Custom(Primaries {
                rgb: [[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]],
                white,
            })
        };
        for white in [[0.9, 0.05], [0.3, 0.0]] {
            let e = with_white(white).validate().unwrap_err();
            assert_eq!(e.setting(), Setting::White, "{white:?}: {e}");
        }
        let collinear = ColourSpace::Custom(Primaries {
            rgb: [[0.1, 0.1], [0.2, 0.2], [0.3, 0.3]],
            white: D65_XY,
        });
        assert_eq!(
            collinear.validate().unwrap_err().setting(),
            Setting::Primaries
        );
    }
}
