//! The result: per-sample wavelengths, weights, offsets and matrices.

use crate::colour::matrix::Mat3;
use crate::config::Config;
use crate::interleave::Interleave;
use crate::optics::dispersion::average_offset_distance;
use serde::Serialize;

/// One wavelength sample of a table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sample {
    /// Position in the table, from 0.
    pub index: usize,
    /// Sample wavelength in nm.
    pub wavelength_nm: f64,
    /// Quadrature weight in nm (1 for Fraunhofer lines).
    pub weight: f64,
    /// The XYZ weight W_n = CMF(λ_n)·weight, after normalisation unless disabled.
    pub xyz_weight: [f64; 3],
    /// Normalised IOR offset: ior_n = n_ref + ((n_ref − 1)/V)·offset.
    pub offset: f64,
    /// K_n, row-major: `matrix[r][c]` is how much input channel c adds to output channel r.
    pub matrix: Mat3,
}

/// A temporal sequence of tables, one per frame: never empty, every frame with
/// the same number of samples, all built from one configuration.
///
/// A sequence of one frame is the single table of [`crate::generate`].
///
/// It carries which set each pixel shows on each frame ([`Interleave`]): for
/// M sets, [`Interleave::for_sets`].
#[derive(Debug, Clone, PartialEq)]
pub struct Frames(Vec<Table>, Interleave);

impl Frames {
    /// The sequence of `tables`; `None` if it is empty or the frames differ in size.
    pub fn new(tables: Vec<Table>) -> Option<Frames> {
        let n = tables.first()?.samples.len();
        let interleave = Interleave::for_sets(tables.len());
        tables
            .iter()
            .all(|t| t.samples.len() == n)
            .then_some(Frames(tables, interleave))
    }

    /// Which set pixel (x, y) shows on each frame: set
    /// `(frame + offset(x, y)) mod M`.
    pub fn interleave(&self) -> &Interleave {
        &self.1
    }

    /// The first frame (the only one when the sequence has one).
    pub fn first(&self) -> &Table {
        &self.0[0]
    }

    /// The configuration the sequence was built from.
    pub fn config(&self) -> &Config {
        &self.0[0].config
    }

    /// Samples per frame, N.
    pub fn samples_per_frame(&self) -> usize {
        self.0[0].samples.len()
    }

    /// The tables, frame 0 first.
    pub fn into_tables(self) -> Vec<Table> {
        self.0
    }
}

impl std::ops::Deref for Frames {
    type Target = [Table];

    fn deref(&self) -> &[Table] {
        &self.0
    }
}

impl<'a> IntoIterator for &'a Frames {
    type Item = &'a Table;
    type IntoIter = std::slice::Iter<'a, Table>;

    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

impl From<Table> for Frames {
    fn from(table: Table) -> Frames {
        Frames(vec![table], Interleave::screen())
    }
}

/// A complete set of constants for one configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table {
    /// The configuration that produced it.
    pub config: Config,
    /// The samples in order of increasing wavelength.
    pub samples: Vec<Sample>,
    /// Σ K_n (the identity to ~1e-7 when weights are normalised).
    pub sum: Mat3,
    /// Σ W_n ((1, 1, 1) when weights are normalised).
    pub xyz_weight_sum: [f64; 3],
    /// Mean |o_{n+1} − o_n| over consecutive samples.
    pub average_offset_distance: f64,
}

impl Table {
    /// The table of `samples` for `config`, its Σ K_n and Σ W_n given, the
    /// mean offset distance derived (0 for a single sample).
    pub(crate) fn assemble(
        config: &Config,
        samples: Vec<Sample>,
        sum: Mat3,
        xyz_weight_sum: [f64; 3],
    ) -> Table {
        let offsets: Vec<f64> = samples.iter().map(|s| s.offset).collect();
        Table {
            config: config.clone(),
            average_offset_distance: average_offset_distance(&offsets).unwrap_or(0.0),
            samples,
            sum,
            xyz_weight_sum,
        }
    }

    /// Refuse a table holding a number that is not finite or would not fit the
    /// 32-bit floats of the shader formats: every offset, weight and matrix
    /// entry, the sums and the average offset distance.
    pub fn check_finite(&self) -> Result<(), crate::Error> {
        let fits = |v: f64| v.is_finite() && v.abs() <= f32::MAX as f64;
        let first = self.samples.first().map_or(0.0, |s| s.wavelength_nm);
        let fail = |what, wavelength_nm, value| {
            Err(crate::Error::NotFinite {
                what,
                wavelength_nm,
                value,
            })
        };
        for s in &self.samples {
            if !fits(s.wavelength_nm) {
                return fail("wavelength", s.wavelength_nm, s.wavelength_nm);
            }
            if !fits(s.offset) {
                return fail("IOR offset", s.wavelength_nm, s.offset);
            }
            if let Some(&w) = std::iter::once(&s.weight)
                .chain(&s.xyz_weight)
                .find(|w| !fits(**w))
            {
                return fail("weight", s.wavelength_nm, w);
            }
            if let Some(&v) = s.matrix.0.iter().flatten().find(|v| !fits(**v)) {
                return fail("matrix entry", s.wavelength_nm, v);
            }
        }
        if let Some(&v) = self
            .sum
            .0
            .iter()
            .flatten()
            .chain(&self.xyz_weight_sum)
            .find(|v| !fits(**v))
        {
            return fail("sum", first, v);
        }
        if !fits(self.average_offset_distance) {
            return fail(
                "average offset distance",
                first,
                self.average_offset_distance,
            );
        }
        Ok(())
    }

    /// The offsets in sample order.
    pub fn offsets(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.offset).collect()
    }

    /// Apply the table to N seen colours: Σ K_n · seen_n (no clamping).
    pub fn combine(&self, seen: &[[f64; 3]]) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (sample, colour) in self.samples.iter().zip(seen) {
            let part = sample.matrix.apply(*colour);
            for k in 0..3 {
                out[k] += part[k];
            }
        }
        out
    }
}
