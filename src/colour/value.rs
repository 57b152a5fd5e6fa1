//! Typed colour values: CIE XYZ, linear RGB of the working space, CIELAB and
//! the per-component weights of a sample.
//!
//! Each is three `f64`s, as a bare `[f64; 3]` was; the type says which of them
//! a value is, so that handing XYZ to code that expects RGB, or Lab to code
//! that expects XYZ, does not compile. The array stays public (`.0`) for the
//! boundaries that are untyped by nature: serialised output, the emitters'
//! numbers, image and GPU buffers.
//!
//! The arithmetic is component by component, each channel on its own, so a
//! sum written with these operators rounds exactly as the hand-written
//! loops over the three channels it replaced: the output does not change by a
//! bit.

use crate::colour::matrix::Mat3;
use std::ops::{Add, AddAssign, Mul, Sub};

/// CIE XYZ tristimulus values (X, Y, Z). The colours the judge compares are
/// D65-relative with a perfect white reflector at Y = 1; a colour matching
/// function's x̄, ȳ, z̄ at one wavelength ([`Cmf::sample`](crate::Cmf::sample))
/// are XYZ too, of unit radiance there.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Xyz(pub [f64; 3]);

/// Linear RGB in the working space of the configuration that made it
/// ([`Config::colour_space`](crate::Config::colour_space), linear sRGB by
/// default): the colours a table's matrices act on.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Rgb(pub [f64; 3]);

/// CIE 1976 L\*a\*b\* (L\*, a\*, b\*), relative to the white it was computed against.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Lab(pub [f64; 3]);

/// Per-component weights of a sample on X, Y and Z: the diagonal W_n that the
/// diagonal method sandwiches between the working space's matrices. Not a
/// colour: the weights of a frame sum to (1, 1, 1), not to a white.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Weights(pub(crate) [f64; 3]);

impl Xyz {
    /// CIELAB of this colour relative to `white` (CIE 015:2018, eq. 8.8–8.11).
    pub fn to_lab(self, white: Xyz) -> Lab {
        const EPSILON: f64 = 216.0 / 24389.0;
        const KAPPA: f64 = 24389.0 / 27.0;
        let f = |t: f64| {
            if t > EPSILON {
                t.cbrt()
            } else {
                (KAPPA * t + 16.0) / 116.0
            }
        };
        let (xyz, white) = (self.0, white.0);
        let (fx, fy, fz) = (
            f(xyz[0] / white[0]),
            f(xyz[1] / white[1]),
            f(xyz[2] / white[2]),
        );
        Lab([116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)])
    }
}

/// The bare numbers, for the untyped boundaries (images, buffers, output).
impl From<Xyz> for [f64; 3] {
    fn from(v: Xyz) -> [f64; 3] {
        v.0
    }
}

/// The bare numbers, for the untyped boundaries (images, buffers, output).
impl From<Rgb> for [f64; 3] {
    fn from(v: Rgb) -> [f64; 3] {
        v.0
    }
}

impl Mat3 {
    /// The outer product `a · bᵀ`: entry (r, c) is `a[r] · b[c]`.
    pub(crate) fn outer(a: [f64; 3], b: [f64; 3]) -> Mat3 {
        Mat3(a.map(|ar| b.map(|bc| ar * bc)))
    }
}

/// The componentwise arithmetic of a three-`f64` value type: `+`, `-`, `+=`,
/// `* f64` and `Sum`, each channel on its own. One definition, so the types
/// cannot round differently.
macro_rules! componentwise {
    ($($value:ident),+) => {$(
        impl Add for $value {
            type Output = $value;
            fn add(self, rhs: $value) -> $value {
                let (a, b) = (self.0, rhs.0);
                $value([a[0] + b[0], a[1] + b[1], a[2] + b[2]])
            }
        }

        impl Sub for $value {
            type Output = $value;
            fn sub(self, rhs: $value) -> $value {
                let (a, b) = (self.0, rhs.0);
                $value([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
            }
        }

        impl AddAssign for $value {
            fn add_assign(&mut self, rhs: $value) {
                *self = *self + rhs;
            }
        }

        /// Every component times a scalar.
        impl Mul<f64> for $value {
            type Output = $value;
            fn mul(self, s: f64) -> $value {
                $value(self.0.map(|v| v * s))
            }
        }

        /// Summed in the iterator's order, from zero.
        impl std::iter::Sum for $value {
            fn sum<I: Iterator<Item = $value>>(iter: I) -> $value {
                iter.fold($value::default(), |acc, v| acc + v)
            }
        }
    )+};
}

componentwise!(Xyz, Rgb, Weights);

/// Component by component: how a correction rescales each of X, Y and Z.
impl Mul for Weights {
    type Output = Weights;
    fn mul(self, rhs: Weights) -> Weights {
        let (a, b) = (self.0, rhs.0);
        Weights([a[0] * b[0], a[1] * b[1], a[2] * b[2]])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_is_component_by_component() {
        let (a, b) = (Xyz([1.0, 2.0, 3.0]), Xyz([0.5, -1.0, 4.0]));
        assert_eq!(a + b, Xyz([1.5, 1.0, 7.0]));
        assert_eq!(a - b, Xyz([0.5, 3.0, -1.0]));
        assert_eq!(a * 2.0, Xyz([2.0, 4.0, 6.0]));
        assert_eq!([a, b].into_iter().sum::<Xyz>(), a + b);
        let mut c = a;
        c += b;
        assert_eq!(c, a + b);
        let (r, s) = (Rgb([1.0, 2.0, 3.0]), Rgb([3.0, 2.0, 1.0]));
        assert_eq!(r + s, Rgb([4.0; 3]));
        assert_eq!(r - s, Rgb([-2.0, 0.0, 2.0]));
        assert_eq!(r * 0.5, Rgb([0.5, 1.0, 1.5]));
        let mut t = r;
        t += s;
        assert_eq!(t, Rgb([4.0; 3]));
        assert_eq!([r, s, s].into_iter().sum::<Rgb>(), Rgb([7.0, 6.0, 5.0]));
        assert_eq!(<[f64; 3]>::from(r), [1.0, 2.0, 3.0]);
        assert_eq!(<[f64; 3]>::from(b), [0.5, -1.0, 4.0]);
        let w = Weights([1.0, 2.0, 4.0]);
        assert_eq!(w + Weights([1.0, -1.0, 0.5]), Weights([2.0, 1.0, 4.5]));
        let mut v = w;
        v += Weights([0.5; 3]);
        assert_eq!(v, Weights([1.5, 2.5, 4.5]));
        assert_eq!(w - Weights([1.0; 3]), Weights([0.0, 1.0, 3.0]));
        assert_eq!(w * 3.0, Weights([3.0, 6.0, 12.0]));
        assert_eq!(w * Weights([0.5; 3]), Weights([0.5, 1.0, 2.0]));
        assert_eq!([w, w].into_iter().sum::<Weights>(), w * 2.0);
        assert_eq!(
            Mat3::outer([1.0, 2.0, 3.0], [1.0, 0.0, -1.0]),
            Mat3([[1.0, 0.0, -1.0], [2.0, 0.0, -2.0], [3.0, 0.0, -3.0]])
        );
    }

    #[test]
    fn sums_round_as_the_loops_did() {
        // 0.1 + 0.2 + 0.3 in that order is not 0.6 in binary: the operators must
        // add in the iterator's order, as the hand-written loops did.
        let parts = [0.1, 0.2, 0.3].map(|v| Xyz([v, 1e16, -v]));
        let by_hand = [
            0.0 + 0.1 + 0.2 + 0.3,
            0.0 + 1e16 + 1e16 + 1e16,
            0.0 + -0.1 + -0.2 + -0.3,
        ];
        assert_eq!(parts.into_iter().sum::<Xyz>(), Xyz(by_hand));
    }

    const D65: Xyz = Xyz([0.95047, 1.0, 1.08883]);

    fn assert_lab(got: Lab, want: [f64; 3], tolerance: f64) {
        let close = got
            .0
            .iter()
            .zip(want)
            .all(|(g, w)| (g - w).abs() <= tolerance);
        assert!(close, "{got:?} where {want:?} is expected");
    }

    #[test]
    fn lab_of_known_colours() {
        // 18 % grey: L* = 116 · 0.18^(1/3) − 16.
        assert_lab((D65 * 0.18).to_lab(D65), [49.496_107_610, 0.0, 0.0], 1e-9);
        // Below (216/24389) the cube root gives way to the straight line:
        // L* = (24389/27) · Y.
        assert_lab((D65 * 0.005).to_lab(D65), [4.516_481_481, 0.0, 0.0], 1e-9);
        // The sRGB primaries red and blue (their XYZ are the columns of the
        // sRGB matrix), as Lindbloom's calculator gives them, D65.
        assert_lab(
            Xyz([0.4124564, 0.2126729, 0.0193339]).to_lab(D65),
            [53.2408, 80.0925, 67.2032],
            1e-4,
        );
        assert_lab(
            Xyz([0.1804375, 0.0721750, 0.9503041]).to_lab(D65),
            [32.2970, 79.1875, -107.8601],
            1e-4,
        );
        // One channel on each branch: X and Z on the line, Y on the cube root.
        assert_lab(
            Xyz([0.001 * D65.0[0], 0.5, 0.002 * D65.0[2]]).to_lab(D65),
            [76.069_261_014, -323.991_227_232, 128.039_083_485],
            1e-8,
        );
        // The white is relative: any white maps to L* = 100.
        assert_lab(
            Xyz([2.0, 4.0, 8.0]).to_lab(Xyz([2.0, 4.0, 8.0])),
            [100.0, 0.0, 0.0],
            1e-12,
        );
    }

    #[test]
    fn white_is_l100() {
        let w = Xyz([0.95047, 1.0, 1.08883]);
        let Lab(l) = w.to_lab(w);
        assert!((l[0] - 100.0).abs() < 1e-12 && l[1].abs() < 1e-12 && l[2].abs() < 1e-12);
    }
}
