//! The spectral truth of the judging scene and the shader model it is
//! compared with.
//!
//! - Truth: at each pixel centre x, the CIE 1931 2° response (1 nm steps,
//!   380–780 nm) to the spectrum that each wavelength sees at x + s·u(λ).
//! - Approximation: `Σ_n K_n · c(x + s·offset_n)` with c the colour of the
//!   patch there in the configuration's working space (linear sRGB by
//!   default), averaged over the frames of a temporal sequence.
//!
//! A pixel sees each patch through a run of samples with neighbouring offsets,
//! so the approximation sums their matrices from running sums ([`Truth::render`]):
//! its cost grows with the number of patches a pixel's samples cross, not with
//! N·M.

use crate::colour::colorimetry::Colorimetry;
use crate::colour::matrix::Mat3;
use crate::colour::working_space::ColourSpace;
use crate::judge::difference::{ciede2000, lab};
use crate::judge::scene::Scene;
use crate::judge::stats::Stats;
use crate::table::Table;

/// The observer and light the truth is integrated with: CIE 1931 2° at 1 nm
/// times D65, normalised so a perfect white has Y = 1.
pub type Observer = Colorimetry;

/// The scene's truth at one spread, reusable across many approximations.
#[derive(Debug, Clone)]
pub struct Truth {
    /// F–C spread, pixels.
    pub spread_px: f64,
    /// Where in each pixel it is sampled (0.5: the centre).
    pub phase: f64,
    /// CIELAB of each pixel.
    pub lab: Vec<[f64; 3]>,
    /// Each patch's colour in the working space (what the approximation is given).
    patch_rgb: Vec<[f64; 3]>,
    /// Observer white, for Lab.
    white: [f64; 3],
    to_xyz: Mat3,
}

impl Truth {
    /// Integrate the scene through the medium at `spread_px`.
    pub fn new(scene: &Scene, observer: &Observer, medium: &[f64], spread_px: f64) -> Truth {
        Truth::sampled_at(scene, observer, medium, spread_px, 0.5)
    }

    /// As [`Truth::new`], with pixel `px` sampled at `px + phase` instead of its
    /// centre: fitting over several phases keeps a placement from exploiting
    /// where edges fall between pixel centres.
    pub fn sampled_at(
        scene: &Scene,
        observer: &Observer,
        medium: &[f64],
        spread_px: f64,
        phase: f64,
    ) -> Truth {
        Truth::sampled_in(
            scene,
            observer,
            medium,
            spread_px,
            phase,
            &ColourSpace::Srgb,
        )
    }

    /// As [`Truth::sampled_at`], for tables that act on colours of `space`: the
    /// approximation is given each patch's colour in that space, and its
    /// result is read back to XYZ from that space.
    pub fn sampled_in(
        scene: &Scene,
        observer: &Observer,
        medium: &[f64],
        spread_px: f64,
        phase: f64,
        space: &ColourSpace,
    ) -> Truth {
        let to_rgb = space.from_xyz();
        let lab = truth_xyz(scene, observer, medium, spread_px, phase)
            .into_iter()
            .map(|xyz| lab(xyz, observer.white))
            .collect();
        let patch_rgb = scene
            .patches
            .iter()
            .map(|p| to_rgb.apply(observer.xyz(&p.reflectance)))
            .collect();
        Truth {
            spread_px,
            phase,
            lab,
            patch_rgb,
            white: observer.white,
            to_xyz: space.to_xyz_exact(),
        }
    }

    /// CIELAB of a colour in the working space, against the scene's white.
    pub(super) fn lab_of_xyz(&self, xyz: [f64; 3]) -> [f64; 3] {
        lab(xyz, self.white)
    }

    /// Linear sRGB of each pixel of the frame average of `frames`:
    /// `Σ_f Σ_n K_{f,n} · c(x + s·offset_{f,n}) / M`, no clamping.
    pub fn render(&self, scene: &Scene, frames: &[Table]) -> Vec<[f64; 3]> {
        let weight = 1.0 / frames.len() as f64;
        let pooled = Pooled::new(
            frames
                .iter()
                .flat_map(|t| t.samples.iter().map(|s| (s.offset, s.matrix))),
            self.spread_px,
            weight,
        );
        (0..scene.width())
            .map(|px| pooled.apply(self, scene, px as f64 + self.phase))
            .collect()
    }

    /// CIELAB of a rendered linear-sRGB colour, against the scene's white.
    pub(super) fn lab_of(&self, rgb: [f64; 3]) -> [f64; 3] {
        // No clamp: the truth itself leaves the sRGB gamut at saturated
        // fringes, and the score compares colours, not displays.
        lab(self.to_xyz.apply(rgb), self.white)
    }

    /// Per-pixel CIEDE2000 of the frame average of `frames` against the truth.
    pub fn delta_e(&self, scene: &Scene, frames: &[Table]) -> Vec<f64> {
        self.render(scene, frames)
            .into_iter()
            .zip(&self.lab)
            .map(|(rgb, truth)| ciede2000(*truth, self.lab_of(rgb)))
            .collect()
    }

    /// Summary statistics of [`Truth::delta_e`].
    pub fn score(&self, scene: &Scene, frames: &[Table]) -> Stats {
        Stats::of(&self.delta_e(scene, frames))
    }

    /// Frame-to-frame variation of `frames`: at each pixel, the mean over the
    /// frames of the CIEDE2000 between that frame's image and the frame
    /// average; summarised over the pixels. Zero for a single frame.
    pub fn flicker(&self, scene: &Scene, frames: &[Table]) -> Stats {
        let average: Vec<[f64; 3]> = self
            .render(scene, frames)
            .into_iter()
            .map(|rgb| self.lab_of(rgb))
            .collect();
        let mut sum = vec![0.0; scene.width()];
        for table in frames {
            let pooled = Pooled::new(
                table.samples.iter().map(|s| (s.offset, s.matrix)),
                self.spread_px,
                1.0,
            );
            for (px, total) in sum.iter_mut().enumerate() {
                let rgb = pooled.apply(self, scene, px as f64 + self.phase);
                *total += ciede2000(average[px], self.lab_of(rgb));
            }
        }
        let m = frames.len() as f64;
        Stats::of(&sum.iter().map(|s| s / m).collect::<Vec<_>>())
    }
}

/// XYZ of each pixel of `scene` seen through `medium` at `spread_px`, pixel
/// `px` sampled at `px + phase`: the CIE 1931 response to the spectrum each
/// wavelength sees there.
pub(super) fn truth_xyz(
    scene: &Scene,
    observer: &Observer,
    medium: &[f64],
    spread_px: f64,
    phase: f64,
) -> Vec<[f64; 3]> {
    let shifts: Vec<f64> = medium.iter().map(|u| spread_px * u).collect();
    (0..scene.width())
        .map(|px| {
            let x = px as f64 + phase;
            let mut xyz = [0.0; 3];
            for (i, shift) in shifts.iter().enumerate() {
                let r = scene.patches[scene.patch_at(x + shift)].reflectance[i];
                for k in 0..3 {
                    xyz[k] += observer.weights[i][k] * r;
                }
            }
            xyz
        })
        .collect()
}

/// Samples of one or many frames sorted by where they look (spread × offset),
/// with running sums of their matrices. A pixel sees each patch through a run
/// of consecutive samples, so it costs a binary search per patch it crosses,
/// not a matrix product per sample.
pub(super) struct Pooled {
    /// spread × offset of each sample, ascending.
    shift: Vec<f64>,
    /// prefix[i] = Σ_{j < i} weight · K_j.
    prefix: Vec<Mat3>,
}

impl Pooled {
    pub(super) fn new(
        samples: impl Iterator<Item = (f64, Mat3)>,
        spread_px: f64,
        weight: f64,
    ) -> Pooled {
        let mut samples: Vec<(f64, Mat3)> = samples.map(|(o, m)| (spread_px * o, m)).collect();
        samples.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut prefix = Vec::with_capacity(samples.len() + 1);
        let mut running = Mat3::ZERO;
        prefix.push(running);
        for (_, m) in &samples {
            running = running + *m * weight;
            prefix.push(running);
        }
        Pooled {
            shift: samples.into_iter().map(|s| s.0).collect(),
            prefix,
        }
    }

    /// Σ weight · K_i · c(x + shift_i).
    pub(super) fn apply(&self, truth: &Truth, scene: &Scene, x: f64) -> [f64; 3] {
        let width = scene.patch_px as f64;
        let count = scene.patches.len() as i64;
        let mut rgb = [0.0; 3];
        let mut i = 0;
        while i < self.shift.len() {
            let cell = ((x + self.shift[i]) / width).floor();
            let boundary = (cell + 1.0) * width;
            let j = i + 1 + self.shift[i + 1..].partition_point(|&s| x + s < boundary);
            let patch = (cell as i64).rem_euclid(count) as usize;
            let k = self.prefix[j] - self.prefix[i];
            let part = k.apply(truth.patch_rgb[patch]);
            for c in 0..3 {
                rgb[c] += part[c];
            }
            i = j;
        }
        rgb
    }
}
