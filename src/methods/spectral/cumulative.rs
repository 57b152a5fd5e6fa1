//! Running sums of the response over the visible grid, the integrals the
//! strata of a temporal sequence are cut from.

use super::response::Response;
use crate::colour::matrix::Mat3;
use crate::colour::value::Xyz;

/// Running sums of the response over the grid cells, read at fractional cell
/// positions t ∈ [0, cells] (the cell's content spread evenly over its width).
pub(super) struct Cumulative {
    pub(super) weight: Vec<f64>,
    pub(super) weighted_offset: Vec<f64>,
    pub(super) matrix: Vec<Mat3>,
    pub(super) white: Vec<Xyz>,
}

impl Cumulative {
    pub(super) fn new(response: &Response) -> Cumulative {
        let n = response.lambda.len();
        let mut c = Cumulative {
            weight: Vec::with_capacity(n + 1),
            weighted_offset: Vec::with_capacity(n + 1),
            matrix: Vec::with_capacity(n + 1),
            white: Vec::with_capacity(n + 1),
        };
        let (mut w, mut wu, mut m, mut white) = (0.0, 0.0, Mat3::ZERO, Xyz::default());
        for i in 0..=n {
            c.weight.push(w);
            c.weighted_offset.push(wu);
            c.matrix.push(m);
            c.white.push(white);
            if i < n {
                let s = response.sensitivity[i].max(0.0);
                w += s;
                wu += s * response.offset[i];
                m += response.cell[i];
                white += response.white_xyz[i];
            }
        }
        c
    }

    pub(super) fn cells(&self) -> usize {
        self.weight.len() - 1
    }

    /// The cell holding position `t` and how far into it `t` lies.
    pub(super) fn split(&self, t: f64) -> (usize, f64) {
        let i = (t.floor().max(0.0) as usize).min(self.cells() - 1);
        (i, (t - i as f64).clamp(0.0, 1.0))
    }

    pub(super) fn weight_at(&self, t: f64) -> f64 {
        running_at(&self.weight, t)
    }

    pub(super) fn weighted_offset_at(&self, t: f64) -> f64 {
        let (i, f) = self.split(t);
        self.weighted_offset[i] + f * (self.weighted_offset[i + 1] - self.weighted_offset[i])
    }

    pub(super) fn matrix_at(&self, t: f64) -> Mat3 {
        let (i, f) = self.split(t);
        self.matrix[i] + (self.matrix[i + 1] - self.matrix[i]) * f
    }

    pub(super) fn white_at(&self, t: f64) -> Xyz {
        let (i, f) = self.split(t);
        self.white[i] + (self.white[i + 1] - self.white[i]) * f
    }
}

/// A running sum over the grid cells (`sum[i]` = Σ of cells before i) at the
/// fractional position t.
pub(super) fn running_at(sum: &[f64], t: f64) -> f64 {
    let cells = sum.len() - 1;
    let i = (t.floor().max(0.0) as usize).min(cells - 1);
    let f = (t - i as f64).clamp(0.0, 1.0);
    sum[i] + f * (sum[i + 1] - sum[i])
}

/// The position at which the running sum `sum` reaches `target`.
pub(super) fn position_of(sum: &[f64], target: f64) -> f64 {
    let cells = sum.len() - 1;
    let i = sum.partition_point(|&w| w <= target).clamp(1, cells) - 1;
    let cell = sum[i + 1] - sum[i];
    if cell > 0.0 {
        i as f64 + ((target - sum[i]) / cell).clamp(0.0, 1.0)
    } else {
        i as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    #[test]
    fn running_sums_are_read_linearly_within_a_cell() {
        let sum = [0.0, 1.0, 3.0, 6.0];
        assert_eq!(running_at(&sum, 1.5), 2.0);
        assert_eq!(running_at(&sum, 2.25), 3.75);
        assert_eq!(running_at(&sum, -1.0), 0.0);
        assert_eq!(running_at(&sum, 3.0), 6.0);
        assert_eq!(running_at(&sum, 5.0), 6.0);
        assert_eq!(position_of(&sum, 2.0), 1.5);
        assert_eq!(position_of(&sum, 3.75), 2.25);
        assert_eq!(position_of(&sum, 0.0), 0.0);
        assert_eq!(position_of(&sum, 0.5), 0.5);
        assert_eq!(position_of(&sum, 6.0), 3.0);
        assert_eq!(position_of(&sum, 7.0), 3.0);
        assert_eq!(position_of(&sum, -1.0), 0.0);
        // A cell that adds nothing is not crossed.
        assert_eq!(position_of(&[0.0, 1.0, 1.0], 1.5), 1.0);
        assert_eq!(position_of(&[0.0, 1.0, 1.0, 2.0], 1.5), 2.5);
    }

    #[test]
    fn the_cumulative_sums_spread_a_cell_evenly_over_its_width() {
        let config = Config::spectral(4);
        let mut response = Response::new(&config).unwrap();
        for (i, s) in response.sensitivity.iter_mut().enumerate() {
            *s = if i == 10 { -1.0 } else { 2.0 };
        }
        for (i, u) in response.offset.iter_mut().enumerate() {
            *u = i as f64;
        }
        let c = Cumulative::new(&response);
        assert_eq!(c.cells(), 4000);
        // A negative sensitivity counts as none.
        assert_eq!(c.weight_at(10.0), 20.0);
        assert_eq!(c.weight_at(11.0), 20.0);
        assert_eq!(c.weight_at(12.5), 23.0);
        assert_eq!(c.weight_at(4000.0), 2.0 * 3999.0);
        // Σ w·u over cells 0 and 1, then half of cell 2.
        assert_eq!(c.weighted_offset_at(2.5), 2.0 + 0.5 * 4.0);
        let m = c.matrix_at(1.5);
        let want = response.cell[0] + response.cell[1] * 0.5;
        assert!(m.max_abs_diff(&want) < 1e-15);
        let w = c.white_at(1.25);
        let want = response.white_xyz[0] + response.white_xyz[1] * 0.25;
        for k in 0..3 {
            assert!((w.0[k] - want.0[k]).abs() <= 1e-15);
        }
        assert_eq!(c.split(-2.0), (0, 0.0));
        assert_eq!(c.split(3.75), (3, 0.75));
        assert_eq!(c.split(4000.0), (3999, 1.0));
    }
}
