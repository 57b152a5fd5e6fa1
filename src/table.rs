//! The result: per-sample wavelengths, weights, offsets and matrices.

use crate::colour::matrix::Mat3;
use crate::colour::value::Rgb;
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
/// M sets, the tile of [`Pattern::DEFAULT`](crate::interleave::Pattern::DEFAULT) (the whole screen for one set).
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

    /// Apply the table to N colours seen in its working space:
    /// Σ K_n · seen_n (no clamping).
    pub fn combine(&self, seen: &[Rgb]) -> Rgb {
        self.samples
            .iter()
            .zip(seen)
            .map(|(sample, colour)| Rgb(sample.matrix.apply(colour.0)))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::methods::{Method, Spectral};

    fn two_frames() -> (Config, Frames) {
        let config = Config {
            method: Method::Spectral(Spectral {
                frames: 2,
                ..Spectral::default()
            }),
            ..Config::spectral(6)
        };
        let frames = crate::generate_frames(&config).unwrap();
        (config, frames)
    }

    #[test]
    fn a_sequence_of_frames() {
        let (config, frames) = two_frames();
        assert_eq!(frames.len(), 2);
        assert_eq!(frames.samples_per_frame(), 6);
        assert_eq!(frames[1].config, config);
        assert_eq!((&frames).into_iter().count(), 2);
        assert!(frames.iter().all(|t| t.samples.len() == 6));
        assert_eq!(frames.first(), Some(&frames[0]));
        let tables = frames.into_tables();
        assert_eq!(tables.len(), 2);
        assert_ne!(tables[0], tables[1], "each frame has its own bins");
        let one = Frames::from(tables[0].clone());
        assert_eq!((one.len(), one.samples_per_frame()), (1, 6));
        assert_eq!(Frames::new(vec![]), None);
    }

    #[test]
    fn offsets_and_combination() {
        // The reference tool's default: Fraunhofer F, e, D, C, Cauchy offsets
        // normalised to D (0) and one apart from F to C.
        let table = crate::generate(&Config::default()).unwrap();
        let offsets = table.offsets();
        assert_eq!(offsets.len(), 4);
        assert_eq!(offsets[2], 0.0);
        assert!((offsets[0] - offsets[3] - 1.0).abs() < 1e-12);
        // Σ K_n · white is white, the matrices summing to the identity to ~1e-7.
        let white = table.combine(&[Rgb([1.0; 3]); 4]).0;
        assert!(white.iter().all(|c| (c - 1.0).abs() < 1e-6), "{white:?}");
        // Red alone in one sample: that sample's first column.
        let black = Rgb([0.0; 3]);
        let red = table.combine(&[black, Rgb([1.0, 0.0, 0.0]), black, black]);
        assert_eq!(red.0, table.samples[1].matrix.column(0));
        assert!(red.0[0] > 0.0);
    }

    #[test]
    fn check_finite_names_the_number_at_fault() {
        let table = crate::generate(&Config::default()).unwrap();
        assert_eq!(table.check_finite(), Ok(()));
        let what = |t: &Table| match t.check_finite() {
            Err(crate::Error::NotFinite { what, .. }) => what,
            other => panic!("{other:?}"),
        };
        // The largest f32 fits; anything beyond it (or not finite) does not.
        let mut edge = table.clone();
        edge.samples[0].offset = f32::MAX as f64;
        assert_eq!(edge.check_finite(), Ok(()));
        for bad in [f64::NAN, f64::INFINITY, 1e39, -1e39] {
            let mut t = table.clone();
            t.samples[1].wavelength_nm = bad;
            assert_eq!(what(&t), "wavelength");
            let mut t = table.clone();
            t.samples[1].offset = bad;
            assert_eq!(what(&t), "IOR offset");
            let mut t = table.clone();
            t.samples[1].weight = bad;
            assert_eq!(what(&t), "weight");
            let mut t = table.clone();
            t.samples[1].xyz_weight[2] = bad;
            assert_eq!(what(&t), "weight");
            let mut t = table.clone();
            t.samples[1].matrix.0[1][2] = bad;
            assert_eq!(what(&t), "matrix entry");
            let mut t = table.clone();
            t.sum.0[2][2] = bad;
            assert_eq!(what(&t), "sum");
            let mut t = table.clone();
            t.xyz_weight_sum[0] = bad;
            assert_eq!(what(&t), "sum");
            let mut t = table.clone();
            t.average_offset_distance = bad;
            assert_eq!(what(&t), "average offset distance");
        }
    }
}
