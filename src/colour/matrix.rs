//! The 3×3 matrix type used throughout: K_n, colour-space conversions.

use serde::Serialize;
use std::ops::{Add, AddAssign, Mul, Neg, Sub};

/// A 3×3 matrix stored row-major: `m.0[r][c]` is row `r`, column `c`.
///
/// Applied to a column vector, `m * v` gives output channel `r` as
/// `Σ_c m[r][c] · v[c]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(transparent)]
pub struct Mat3(pub [[f64; 3]; 3]);

impl Mat3 {
    /// The zero matrix.
    pub const ZERO: Mat3 = Mat3([[0.0; 3]; 3]);
    /// The identity matrix.
    pub const IDENTITY: Mat3 = Mat3([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);

    /// Entry at row `r`, column `c`.
    pub fn at(&self, r: usize, c: usize) -> f64 {
        self.0[r][c]
    }

    /// Column `c` as an array (GLSL's constructor order lists columns).
    pub fn column(&self, c: usize) -> [f64; 3] {
        [self.0[0][c], self.0[1][c], self.0[2][c]]
    }

    /// `self · diag(d) · rhs`, summed in the order the reference tool's
    /// column-major product uses, so results match it to the last bit.
    pub(crate) fn sandwich_diagonal(&self, d: [f64; 3], rhs: &Mat3) -> Mat3 {
        let mut out = [[0.0; 3]; 3];
        for (r, row) in out.iter_mut().enumerate() {
            for (c, value) in row.iter_mut().enumerate() {
                *value = (self.0[r][0] * d[0]) * rhs.0[0][c]
                    + (self.0[r][1] * d[1]) * rhs.0[1][c]
                    + (self.0[r][2] * d[2]) * rhs.0[2][c];
            }
        }
        Mat3(out)
    }

    /// Apply to a column vector.
    pub fn apply(&self, v: [f64; 3]) -> [f64; 3] {
        let m = &self.0;
        [
            m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
            m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
        ]
    }

    /// The inverse, or `None` when the matrix is singular.
    pub fn inverse(&self) -> Option<Mat3> {
        let m = &self.0;
        let cof = |r0: usize, r1: usize, c0: usize, c1: usize| {
            m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]
        };
        let det = m[0][0] * cof(1, 2, 1, 2) - m[0][1] * cof(1, 2, 0, 2) + m[0][2] * cof(1, 2, 0, 1);
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let adj = [
            [cof(1, 2, 1, 2), -cof(0, 2, 1, 2), cof(0, 1, 1, 2)],
            [-cof(1, 2, 0, 2), cof(0, 2, 0, 2), -cof(0, 1, 0, 2)],
            [cof(1, 2, 0, 1), -cof(0, 2, 0, 1), cof(0, 1, 0, 1)],
        ];
        Some(Mat3(adj.map(|row| row.map(|v| v / det))))
    }

    /// Largest absolute entry of `self − other`.
    pub fn max_abs_diff(&self, other: &Mat3) -> f64 {
        let entries = self.0.iter().flatten().zip(other.0.iter().flatten());
        entries.map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
    }
}

impl Add for Mat3 {
    type Output = Mat3;
    fn add(self, rhs: Mat3) -> Mat3 {
        let mut out = self.0;
        for (r, row) in out.iter_mut().enumerate() {
            for (c, value) in row.iter_mut().enumerate() {
                *value += rhs.0[r][c];
            }
        }
        Mat3(out)
    }
}

impl AddAssign for Mat3 {
    fn add_assign(&mut self, rhs: Mat3) {
        *self = *self + rhs;
    }
}

/// Summed in the iterator's order, from zero (as a running `acc + m` is).
impl std::iter::Sum for Mat3 {
    fn sum<I: Iterator<Item = Mat3>>(iter: I) -> Mat3 {
        iter.fold(Mat3::ZERO, |acc, m| acc + m)
    }
}

impl Sub for Mat3 {
    type Output = Mat3;
    fn sub(self, rhs: Mat3) -> Mat3 {
        self + -rhs
    }
}

impl Neg for Mat3 {
    type Output = Mat3;
    fn neg(self) -> Mat3 {
        Mat3(self.0.map(|row| row.map(|v| -v)))
    }
}

/// Every entry times a scalar.
impl Mul<f64> for Mat3 {
    type Output = Mat3;
    fn mul(self, s: f64) -> Mat3 {
        Mat3(self.0.map(|row| row.map(|v| v * s)))
    }
}

impl Mul for Mat3 {
    type Output = Mat3;
    fn mul(self, rhs: Mat3) -> Mat3 {
        let mut out = [[0.0; 3]; 3];
        for (r, row) in out.iter_mut().enumerate() {
            for (c, value) in row.iter_mut().enumerate() {
                *value = self.0[r][0] * rhs.0[0][c]
                    + self.0[r][1] * rhs.0[1][c]
                    + self.0[r][2] * rhs.0[2][c];
            }
        }
        Mat3(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: Mat3 = Mat3([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]]);
    const B: Mat3 = Mat3([[0.5, -1.0, 2.0], [3.0, 0.25, -4.0], [1.0, 1.0, 1.0]]);

    #[test]
    fn entrywise_operations_are_worked_by_hand() {
        assert_eq!(
            A - B,
            Mat3([[0.5, 3.0, 1.0], [1.0, 4.75, 10.0], [6.0, 7.0, 9.0]])
        );
        assert_eq!(
            A + B,
            Mat3([[1.5, 1.0, 5.0], [7.0, 5.25, 2.0], [8.0, 9.0, 11.0]])
        );
        assert_eq!(
            -B,
            Mat3([[-0.5, 1.0, -2.0], [-3.0, -0.25, 4.0], [-1.0, -1.0, -1.0]])
        );
        assert_eq!(
            B * 2.0,
            Mat3([[1.0, -2.0, 4.0], [6.0, 0.5, -8.0], [2.0, 2.0, 2.0]])
        );
    }

    #[test]
    fn products_and_inverse_are_worked_by_hand() {
        // Row 1 of A·B: 1·(0.5, −1, 2) + 2·(3, 0.25, −4) + 3·(1, 1, 1).
        assert_eq!(
            A * B,
            Mat3([[9.5, 2.5, -3.0], [23.0, 3.25, -6.0], [37.5, 5.0, -8.0]])
        );
        assert_eq!(A.apply([1.0, 0.0, -1.0]), [-2.0, -2.0, -3.0]);
        assert_eq!(A.column(1), [2.0, 5.0, 8.0]);
        // det A = −3; the adjugate's first row is (2, 4, −3).
        let inv = A.inverse().unwrap();
        assert!(
            inv.max_abs_diff(&Mat3([
                [-2.0 / 3.0, -4.0 / 3.0, 1.0],
                [-2.0 / 3.0, 11.0 / 3.0, -2.0],
                [1.0, -2.0, 1.0],
            ])) < 1e-15
        );
        assert!(
            Mat3([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]])
                .inverse()
                .is_none()
        );
        // Sums run in order from zero, as the running sums they replace.
        assert_eq!([A, B].into_iter().sum::<Mat3>(), Mat3::ZERO + A + B);
        let mut c = A;
        c += B;
        assert_eq!(c, A + B);
        // The largest entry of A − B: 6 − (−4).
        assert_eq!(A.max_abs_diff(&B), 10.0);
    }
}
