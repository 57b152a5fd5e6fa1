//! Which of a temporal sequence's M sets each pixel uses on each frame.
//!
//! Under an engine's temporal anti-aliasing (an exponential history rectified
//! against the current frame's 3×3 neighbourhood) a whole screen that switches
//! sets together moves every pixel of a neighbourhood at once: the settled
//! colour then falls outside the current frame's box and the history is
//! thrown away. A tile of per-pixel offsets spreads the M sets over every
//! neighbourhood instead:
//!
//! ```text
//! set = (frame + offsets[(y mod height) · width + (x mod width)]) mod M
//! ```
//!
//! A box average of the frames (progressive refinement of a still image)
//! sees every set once per M frames at every pixel whatever the tile, so the
//! tile only matters to an exponential history.

use crate::choice::choice;
use crate::sampling::{bayer::bayer, ign::ign, roberts::r2};
use serde::Serialize;

/// Largest width or height of a tile.
pub const MAX_SIDE: usize = 256;

/// A tile of per-pixel set offsets, repeated over the screen.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Interleave {
    /// Columns of the tile (1 to [`MAX_SIDE`]).
    pub width: usize,
    /// Rows of the tile (1 to [`MAX_SIDE`]).
    pub height: usize,
    /// `width · height` offsets, row-major, each below the number of sets.
    pub offsets: Vec<u32>,
}

choice! {
    /// The tile families [`Interleave::pattern`] builds.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum Pattern {
        /// One offset for the whole screen: every pixel uses set `frame mod M`.
        Screen = "screen",
        /// Jimenez's interleaved gradient noise (2014) over 64×64 pixels.
        Ign = "ign",
        /// The 8×8 ordered-dither (Bayer) matrix.
        Bayer = "bayer",
        /// Roberts's R2 low-discrepancy lattice (2018) over 64×64 pixels.
        R2 = "r2",
        /// The rank-1 lattice (x + 6y) mod M: every 3×3 neighbourhood holds the
        /// same offsets, {dx + 6·dy} (nine different ones for M = 16), up to a
        /// shift; M by M / gcd(6, M) pixels, each side at most 64 (beyond M = 64
        /// the tile wraps with a seam, as small as the noise tiles).
        Lattice = "lattice",
    }
}

impl Pattern {
    /// The tile the output carries and `eval --taa` judges by default: the
    /// one that scored best through the engine model on the training scene.
    pub const DEFAULT: Pattern = Pattern::Lattice;
}

/// The steps of [`Pattern::Lattice`] along x and y.
const LATTICE: (usize, usize) = (1, 6);

/// Side of the noise tiles: wide enough that a 3×3 neighbourhood sees no
/// repeat, small enough to embed in a shader.
const NOISE_SIDE: usize = 64;

impl Interleave {
    /// The whole-screen rule: one offset, 0.
    pub(crate) fn screen() -> Interleave {
        Interleave {
            width: 1,
            height: 1,
            offsets: vec![0],
        }
    }

    /// The tile of `pattern` for `sets` sets (at least 1): each pixel's value
    /// of the pattern in [0, 1) scaled to 0 … sets − 1.
    pub fn pattern(pattern: Pattern, sets: usize) -> Interleave {
        let sets = sets.max(1);
        let (side, value): (usize, fn(usize, usize) -> f64) = match pattern {
            Pattern::Screen => return Interleave::screen(),
            Pattern::Lattice => return Interleave::lattice(sets, LATTICE),
            Pattern::Ign => (NOISE_SIDE, ign),
            Pattern::Bayer => (8, bayer),
            Pattern::R2 => (NOISE_SIDE, r2),
        };
        let offsets = (0..side * side)
            .map(|i| {
                // v ≤ 1 − 2⁻⁵³ and M·2⁻⁵³ is at least half a unit in the last
                // place of M, so v·M rounds below M and truncates to M − 1 at most.
                let v = value(i % side, i / side);
                (v * sets as f64) as u32
            })
            .collect();
        Interleave {
            width: side,
            height: side,
            offsets,
        }
    }

    /// The tile (a·x + b·y) mod `sets` over one period of each axis, at most
    /// `NOISE_SIDE` a side.
    fn lattice(sets: usize, (a, b): (usize, usize)) -> Interleave {
        let gcd = |mut p: usize, mut q: usize| {
            while q != 0 {
                (p, q) = (q, p % q);
            }
            p
        };
        let period = |step: usize| (sets / gcd(step, sets)).clamp(1, NOISE_SIDE);
        let (width, height) = (period(a), period(b));
        let offsets = (0..width * height)
            .map(|i| ((a * (i % width) + b * (i / width)) % sets) as u32)
            .collect();
        Interleave {
            width,
            height,
            offsets,
        }
    }

    /// The tile a sequence of `sets` sets is emitted with: [`Pattern::DEFAULT`]
    /// (whose tile for a single set is the whole screen's).
    pub(crate) fn for_sets(sets: usize) -> Interleave {
        Interleave::pattern(Pattern::DEFAULT, sets)
    }

    /// The offset of pixel (x, y).
    pub(crate) fn offset(&self, x: usize, y: usize) -> usize {
        self.offsets[(y % self.height) * self.width + x % self.width] as usize
    }

    /// The set pixel (x, y) uses on `frame`, of `sets`.
    pub fn set(&self, frame: usize, x: usize, y: usize, sets: usize) -> usize {
        (frame % sets + self.offset(x, y)) % sets
    }

    /// Whether every pixel uses the same set on each frame (the TAA model's shortcut).
    #[cfg(any(feature = "judge", test))]
    pub(crate) fn is_screen(&self) -> bool {
        self.offsets.iter().all(|&o| o == self.offsets[0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_tile_uses_every_set_and_stays_below_m() {
        for pattern in [Pattern::Ign, Pattern::Bayer, Pattern::R2, Pattern::Lattice] {
            for sets in [1, 2, 4, 16, 64] {
                let tile = Interleave::pattern(pattern, sets);
                assert_eq!(tile.offsets.len(), tile.width * tile.height);
                let mut seen = vec![0usize; sets];
                for &o in &tile.offsets {
                    seen[o as usize] += 1;
                }
                assert!(
                    seen.iter().all(|&c| c > 0),
                    "{pattern:?} M = {sets}: {seen:?}"
                );
            }
        }
    }

    #[test]
    fn tiles_hold_the_published_patterns_scaled_to_the_sets() {
        // The 8×8 Bayer matrix over 4 for 16 sets: its first two rows.
        let bayer = Interleave::pattern(Pattern::Bayer, 16);
        assert_eq!((bayer.width, bayer.height), (8, 8));
        assert_eq!(bayer.offsets[..8], [0, 8, 2, 10, 0, 8, 2, 10]);
        assert_eq!(bayer.offsets[8..16], [12, 4, 14, 6, 12, 4, 14, 6]);
        // Jimenez's noise, fract(52.9829189 · fract(0.06711056 x + 0.00583715 y)),
        // times 16 and truncated, worked out by hand at four pixels of the 64×64 tile.
        let ign = Interleave::pattern(Pattern::Ign, 16);
        assert_eq!((ign.width, ign.height), (64, 64));
        for (x, y, set) in [(5, 3, 11), (63, 0, 1), (0, 63, 7), (40, 17, 8)] {
            assert_eq!(ign.offset(x, y), set, "({x}, {y})");
            assert_eq!(ign.offset(x + 64, y + 128), set, "wrapped ({x}, {y})");
        }
    }

    #[test]
    fn the_r2_tile_follows_its_published_formula() {
        // Roberts's fract(½ + x/φ₂ + y/φ₂²), φ₂ = 1.324717957244746, times 16,
        // worked out by hand.
        let r2 = Interleave::pattern(Pattern::R2, 16);
        for (x, y, set) in [(3, 5, 9), (17, 2, 7), (63, 63, 15)] {
            assert_eq!(r2.offset(x, y), set, "({x}, {y})");
        }
    }

    #[test]
    fn a_single_set_is_the_whole_screen() {
        assert_eq!(Interleave::for_sets(1), Interleave::screen());
        assert_eq!(Interleave::screen().offsets, [0]);
        assert_eq!(
            (Interleave::screen().width, Interleave::screen().height),
            (1, 1)
        );
        assert_eq!(
            Interleave::for_sets(16),
            Interleave::pattern(Pattern::DEFAULT, 16)
        );
    }

    #[test]
    fn every_lattice_neighbourhood_holds_the_same_offsets() {
        let tile = Interleave::pattern(Pattern::Lattice, 16);
        assert_eq!((tile.width, tile.height), (16, 8));
        // (x + 6y) mod 16, worked out by hand.
        for (x, y, offset) in [
            (0, 0, 0),
            (1, 0, 1),
            (0, 1, 6),
            (3, 2, 15),
            (5, 2, 1),
            (15, 7, 9),
        ] {
            assert_eq!(tile.offset(x, y), offset, "({x}, {y})");
        }
        let around = |x: usize, y: usize| {
            let mut o: Vec<usize> = (0..9)
                .map(|i| {
                    let (dx, dy) = (x + 15 + i % 3, y + 15 + i / 3);
                    (tile.offset(dx, dy) + 16 - tile.offset(x, y)) % 16
                })
                .collect();
            o.sort();
            o
        };
        let first = around(0, 0);
        // Nine different sets in every neighbourhood.
        assert!(first.windows(2).all(|w| w[0] < w[1]), "{first:?}");
        for (x, y) in [(1, 0), (5, 9), (15, 15), (40, 3)] {
            assert_eq!(around(x, y), first);
        }
        let large = Interleave::pattern(Pattern::Lattice, 1024);
        assert_eq!((large.width, large.height), (NOISE_SIDE, NOISE_SIDE));
        // Cut at 64 a side, below the period: x + 6y itself.
        assert_eq!((large.offset(63, 63), large.offset(5, 1)), (441, 11));
        let tile = Interleave::pattern(Pattern::Lattice, 64);
        assert_eq!((tile.width, tile.height), (64, 32));
        assert_eq!(Interleave::pattern(Pattern::Lattice, 1).offsets, [0]);
    }

    #[test]
    fn each_pixel_visits_every_set_once_per_m_frames() {
        let tile = Interleave::pattern(Pattern::Ign, 16);
        for (x, y) in [(0, 0), (5, 7), (63, 63), (200, 3)] {
            let mut sets: Vec<usize> = (0..16).map(|f| tile.set(f + 3, x, y, 16)).collect();
            sets.sort();
            assert_eq!(sets, (0..16).collect::<Vec<_>>());
        }
        // A frame counter near its end does not overflow: usize::MAX is 15 mod 16.
        assert_eq!(
            tile.set(usize::MAX, 5, 7, 16),
            (15 + tile.offset(5, 7)) % 16
        );
        // The whole-screen rule is frame mod M everywhere.
        let screen = Interleave::screen();
        assert!(screen.is_screen() && !tile.is_screen());
        assert_eq!(screen.set(37, 11, 5, 16), 5);
    }
}
