//! Interleaved gradient noise, still and animated over frames.

/// Interleaved gradient noise (Jimenez, "Next generation post processing in
/// Call of Duty: Advanced Warfare", SIGGRAPH 2014): fract(52.9829189 ·
/// fract(0.06711056 x + 0.00583715 y)).
pub(crate) fn ign(x: usize, y: usize) -> f64 {
    ign_at(x as f64, y as f64)
}

/// [`ign`] at any position.
fn ign_at(x: f64, y: f64) -> f64 {
    let inner = (0.06711056 * x + 0.00583715 * y).fract();
    (52.9829189 * inner).fract()
}

// The judge's TAA model is its only user.
#[cfg(any(test, feature = "judge"))]
/// Interleaved gradient noise animated over frames: pixel (x, y) of frame f
/// reads [`ign`] at (x, y) + 5.588238·(f mod 64)·(1, 1), the offset with
/// which Jimenez's noise stays low-discrepancy from frame to frame as well
/// (Wolfe, "Interleaved Gradient Noise: A Different Kind of Low Discrepancy
/// Sequence", 2022).
pub(crate) fn ign_frame(x: usize, y: usize, frame: usize) -> f64 {
    let shift = 5.588238 * (frame % 64) as f64;
    ign_at(x as f64 + shift, y as f64 + shift)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_animated_noise_follows_its_published_formula() {
        // Jimenez's noise read at (x, y) + 5.588238·(f mod 64)·(1, 1) (Wolfe 2022),
        // worked out by hand; frame 65 is frame 1 again.
        for (x, y, f, value) in [
            (3, 7, 1, 0.4304674395417649),
            (10, 2, 5, 0.20204752175540364),
            (0, 0, 2, 0.19688530140212634),
            (3, 7, 65, 0.4304674395417649),
        ] {
            assert!(
                (ign_frame(x, y, f) - value).abs() < 1e-12,
                "({x}, {y}, {f})"
            );
        }
        assert_eq!(ign_frame(5, 3, 0), ign(5, 3));
    }
}
