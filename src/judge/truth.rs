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
use crate::colour::value::{Lab, Rgb, Xyz};
use crate::colour::working_space::{ColourSpace, SpaceMatrices};
use crate::judge::difference::ciede2000;
use crate::judge::scene::{Layout, Patch, Scene};
use crate::judge::stats::Stats;
use crate::table::Table;
use std::ops::AddAssign;

/// The observer and light the truth is integrated with: CIE 1931 2° at 1 nm
/// times D65, normalised so a perfect white has Y = 1.
pub type Observer = Colorimetry;

// `pub` for `specgen::judge::experimental` (feature `research`); without it the
// truth is the judge's own.
#[cfg_attr(not(feature = "research"), allow(unreachable_pub))]
/// The scene's truth at one spread, reusable across many approximations.
#[derive(Debug, Clone)]
pub struct Truth {
    /// F–C spread, pixels.
    pub spread_px: f64,
    /// Where in each pixel it is sampled (0.5: the centre).
    pub phase: f64,
    /// CIELAB of each pixel.
    pub lab: Vec<Lab>,
    /// Each patch's colour in the working space (what the approximation is given).
    patch_rgb: Vec<Rgb>,
    /// The scene as one row of regions.
    layout: Layout,
    /// Observer white, for Lab.
    white: Xyz,
    /// The working space's matrices: the approximation is read back to XYZ
    /// with the exact inverse of the one that gave it its colours.
    matrices: SpaceMatrices,
}

#[cfg_attr(not(feature = "research"), allow(unreachable_pub))]
impl Truth {
    /// Integrate the scene through the medium at `spread_px`.
    #[cfg(feature = "research")]
    pub fn new(scene: &Scene, observer: &Observer, medium: &[f64], spread_px: f64) -> Truth {
        Truth::sampled_at(scene, observer, medium, spread_px, 0.5)
    }

    /// As [`Truth::new`], with pixel `px` sampled at `px + phase` instead of its
    /// centre: fitting over several phases keeps a placement from exploiting
    /// where edges fall between pixel centres.
    #[cfg(feature = "research")]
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
        let matrices = space.matrices();
        let lab = truth_xyz(scene, observer, medium, spread_px, phase)
            .into_iter()
            .map(|xyz| xyz.to_lab(observer.white))
            .collect();
        let patch_rgb = scene
            .patches
            .iter()
            .map(|p| matrices.rgb_of(observer.xyz(&p.reflectance)))
            .collect();
        Truth {
            spread_px,
            phase,
            lab,
            patch_rgb,
            layout: scene.layout(),
            white: observer.white,
            matrices,
        }
    }

    /// CIELAB of an XYZ colour, against the scene's white.
    pub(super) fn lab_of_xyz(&self, xyz: Xyz) -> Lab {
        xyz.to_lab(self.white)
    }

    /// The working-space RGB (linear sRGB by default) of each pixel of the
    /// frame average of `frames`:
    /// `Σ_f Σ_n K_{f,n} · c(x + s·offset_{f,n}) / M`, no clamping.
    pub fn render(&self, scene: &Scene, frames: &[Table]) -> Vec<Rgb> {
        let shader = self.shader(frames);
        (0..scene.width())
            .map(|px| self.shade(&shader, px as f64 + self.phase))
            .collect()
    }

    /// The shader model of the frame average of `frames` over this scene's patches.
    pub(super) fn shader(&self, frames: &[Table]) -> ShaderRuns {
        ShaderRuns::new(self.patch_rgb.clone(), frames)
    }

    /// What `shader` gives at position `x`, pixels, at this truth's spread.
    pub(super) fn shade(&self, shader: &ShaderRuns, x: f64) -> Rgb {
        shader.at(&self.layout, x, self.spread_px)
    }

    /// CIELAB of a rendered working-space colour, against the scene's white.
    pub(super) fn lab_of(&self, rgb: Rgb) -> Lab {
        // No clamp: the truth itself leaves the sRGB gamut at saturated
        // fringes, and the score compares colours, not displays.
        self.matrices.xyz_of(rgb).to_lab(self.white)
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
        let average: Vec<Lab> = self
            .render(scene, frames)
            .into_iter()
            .map(|rgb| self.lab_of(rgb))
            .collect();
        let mut sum = vec![0.0; scene.width()];
        for table in frames {
            let shader = self.shader(std::slice::from_ref(table));
            for (px, total) in sum.iter_mut().enumerate() {
                let rgb = self.shade(&shader, px as f64 + self.phase);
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
) -> Vec<Xyz> {
    let (layout, spectral) = (
        scene.layout(),
        SpectralRuns::new(&scene.patches, observer, medium),
    );
    (0..scene.width())
        .map(|px| spectral.at(&layout, px as f64 + phase, spread_px))
        .collect()
}

/// A weighted sum over contributions sorted by their displacement
/// coefficient, split into runs that each see one region: the one integrator
/// of the truth (the wavelengths, [`SpectralRuns`]) and of the shader model
/// (the samples, [`ShaderRuns`]), for the judging strip and the preview's
/// pictures alike.
pub(crate) trait Runs: Sync {
    /// What the sum is: XYZ for the truth, working-space RGB for the shader.
    /// The array is what an [`Image`](crate::judge::preview::Image) stores.
    type Value: Copy + Default + AddAssign + Into<[f64; 3]>;
    /// The displacement coefficient of each contribution, ascending.
    fn coeff(&self) -> &[f64];
    /// The whole sum for a pixel that sees palette entry `patch` with every contribution.
    fn total(&self, patch: usize) -> Self::Value;
    /// Contributions `from..to` seeing `patch`.
    fn run(&self, patch: usize, from: usize, to: usize) -> Self::Value;

    /// Σ over contributions j of what j sees at `x + s·coeff[j]` in `layout`.
    fn at(&self, layout: &Layout, x: f64, s: f64) -> Self::Value {
        let coeff = self.coeff();
        let m = coeff.len();
        let at = |i: usize| x + s * coeff[i];
        let (mut k, mut base) = layout.locate(at(0));
        let mut right = base + layout.edges[k + 1];
        if at(m - 1) < right {
            return self.total(layout.patches[k]);
        }
        let mut out = Self::Value::default();
        let mut j = 0;
        loop {
            // Runs are short where regions are narrow: gallop from j, then bisect.
            // Contribution j is the region's own, so every step makes progress.
            let (mut lo, mut step) = (j + 1, 1);
            let hi = loop {
                let probe = lo + step - 1;
                if probe >= m {
                    break m;
                }
                if at(probe) >= right {
                    break probe;
                }
                lo = probe + 1;
                step *= 2;
            };
            let next = lo + coeff[lo..hi].partition_point(|&a| x + s * a < right);
            out += self.run(layout.patches[k], j, next);
            if next == m {
                return out;
            }
            j = next;
            (k, base) = layout.advance(k, base, at(j));
            right = base + layout.edges[k + 1];
        }
    }
}

/// The truth's runs: per palette entry, prefix sums of CMF·D65·ρ over the
/// wavelengths in order of the medium's dispersion u(λ).
pub(crate) struct SpectralRuns {
    coeff: Vec<f64>,
    stride: usize,
    prefix: Vec<Xyz>,
    totals: Vec<Xyz>,
}

impl SpectralRuns {
    /// The runs of `palette` seen through `medium` (u at 380, 381, …, 780 nm).
    pub(crate) fn new(palette: &[Patch], observer: &Observer, medium: &[f64]) -> SpectralRuns {
        let (order, coeff) = sorted(medium);
        let stride = order.len() + 1;
        let mut prefix = Vec::with_capacity(palette.len() * stride);
        let mut totals = Vec::with_capacity(palette.len());
        for patch in palette {
            let mut acc = Xyz::default();
            prefix.push(acc);
            for &i in &order {
                acc += observer.weights[i] * patch.reflectance[i];
                prefix.push(acc);
            }
            // Summed in wavelength order, so an undispersed pixel is bit for
            // bit the patch's colour.
            totals.push(observer.xyz(&patch.reflectance));
        }
        SpectralRuns {
            coeff,
            stride,
            prefix,
            totals,
        }
    }
}

impl Runs for SpectralRuns {
    type Value = Xyz;

    fn coeff(&self) -> &[f64] {
        &self.coeff
    }

    fn total(&self, patch: usize) -> Xyz {
        self.totals[patch]
    }

    fn run(&self, patch: usize, from: usize, to: usize) -> Xyz {
        self.prefix[patch * self.stride + to] - self.prefix[patch * self.stride + from]
    }
}

/// The shader model's runs: prefix sums of the frame-weighted K_n in offset
/// order, applied to each palette entry's colour.
pub(crate) struct ShaderRuns {
    coeff: Vec<f64>,
    prefix: Vec<Mat3>,
    colours: Vec<Rgb>,
    totals: Vec<Rgb>,
}

impl ShaderRuns {
    /// The frame average of `frames` (not empty) over palette entries of
    /// `colours` (in the tables' working space).
    pub(crate) fn new(colours: Vec<Rgb>, frames: &[Table]) -> ShaderRuns {
        let weight = 1.0 / frames.len() as f64;
        let samples: Vec<(f64, Mat3)> = frames
            .iter()
            .flat_map(|t| t.samples.iter().map(|s| (s.offset, s.matrix)))
            .collect();
        let offsets: Vec<f64> = samples.iter().map(|s| s.0).collect();
        let (order, coeff) = sorted(&offsets);
        let mut prefix = Vec::with_capacity(order.len() + 1);
        let mut acc = Mat3::ZERO;
        prefix.push(acc);
        for &i in &order {
            acc += samples[i].1 * weight;
            prefix.push(acc);
        }
        // Undispersed pixels are summed frame by frame, as a shader would.
        let totals = colours
            .iter()
            .map(|&c| {
                frames
                    .iter()
                    .map(|table| table.combine(&vec![c; table.samples.len()]) * weight)
                    .sum()
            })
            .collect();
        ShaderRuns {
            coeff,
            prefix,
            colours,
            totals,
        }
    }
}

impl Runs for ShaderRuns {
    type Value = Rgb;

    fn coeff(&self) -> &[f64] {
        &self.coeff
    }

    fn total(&self, patch: usize) -> Rgb {
        self.totals[patch]
    }

    fn run(&self, patch: usize, from: usize, to: usize) -> Rgb {
        Rgb((self.prefix[to] - self.prefix[from]).apply(self.colours[patch].0))
    }
}

/// Indices of `values` sorted ascending, and the sorted values.
fn sorted(values: &[f64]) -> (Vec<usize>, Vec<f64>) {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let sorted = order.iter().map(|&i| values[i]).collect();
    (order, sorted)
}
