//! What the page draws: a thin glass prism in front of a background, seen
//! straight on, and the inputs both renderers share.
//!
//! Seen through a thin prism, light of index n is deflected by (n − 1)·A, so
//! the background point a pixel sees moves along the row by `power·(n − 1)`
//! pixels, `power` being the prism's angle times its distance from the
//! background. The geometry is rasterised once here into a *view*: per pixel,
//! where its undeflected ray meets the background (`entry`, pixels along its
//! row) and the prism's `power` there (0 outside the prism). The GPU reads the
//! view as a texture and deflects each sample with the IOR the emitted helper
//! gives it; the CPU truth and approximation read the same numbers, so the two
//! sides of the page see one geometry.
//!
//! With the shader's `ior_n = ior + ((ior − 1)/V)·offset_n`, sample n lands at
//! `entry + power·(ior − 1) + power·((ior − 1)/V)·offset_n`: the truth's
//! position and F–C spread are `entry + power·(ior − 1)` and
//! `power·(ior − 1)/V`. The prism's power is set so that the spread is the
//! scene's `spread` inside it.

use crate::query::{Accumulate, Background, Scene};
use specgen::Material;
use specgen::interleave::Interleave;
use specgen::judge::History;
use specgen::judge::Observer;
use specgen::judge::preview::{self, Picture};
use specgen::judge::{DEFAULT_PATCH_PX, SceneSet};
use specgen::{Rgb, Table};

/// Side of the live render, pixels.
pub const SIZE: usize = 512;
/// Side of the verification bench, pixels.
pub const BENCH_SIZE: usize = 256;

/// The IOR and dispersion the shader is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Optics {
    /// Base IOR at the reference line.
    pub ior: f64,
    /// The Abbe number the spread follows: the one given, or 20 / glTF dispersion.
    pub abbe: f64,
    /// When set, the shader calls the glTF helper with this `dispersion`.
    pub gltf_dispersion: Option<f64>,
}

impl Optics {
    /// The scene's optics: what it sets, the rest from its medium at `config`'s
    /// reference line.
    pub fn of(scene: &Scene, medium: &Material, line: specgen::ReferenceLine) -> Optics {
        let lines = line.lines();
        let ior = scene.ior.unwrap_or_else(|| medium.reference_index(&lines));
        match scene.gltf_dispersion {
            Some(d) => Optics {
                ior,
                abbe: 20.0 / d,
                gltf_dispersion: Some(d),
            },
            None => Optics {
                ior,
                abbe: scene.abbe.unwrap_or_else(|| medium.abbe(&lines)),
                gltf_dispersion: None,
            },
        }
    }

    /// What the emitted helper returns for a sample with normalised `offset`:
    /// `specgen_ior(ior, abbe, n)` or `specgen_ior_gltf(ior, dispersion, n)`.
    pub fn ior_of(&self, offset: f64) -> f64 {
        match self.gltf_dispersion {
            Some(d) => self.ior + (self.ior - 1.0) * (d / 20.0) * offset,
            None => self.ior + (self.ior - 1.0) / self.abbe * offset,
        }
    }
}

/// Where each pixel looks, as the GPU reads it (f32, so both sides use the
/// same numbers).
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// Per pixel: where its undeflected ray meets the background, pixels along its row.
    pub entry: Vec<f32>,
    /// Per pixel: the deflection per unit of (n − 1), pixels; 0 off the glass.
    pub power: Vec<f32>,
}

impl View {
    /// A prism with its apex up, covering the middle of a `width`×`height`
    /// picture, whose power gives an F–C spread of `spread_px` for `optics`.
    pub fn prism(width: usize, height: usize, spread_px: f64, optics: &Optics) -> View {
        let power = (spread_px * optics.abbe / (optics.ior - 1.0)) as f32;
        let (w, h) = (width as f64, height as f64);
        let apex = (0.5 * w, 0.1 * h);
        let (left, right) = ((0.12 * w, 0.88 * h), (0.88 * w, 0.88 * h));
        let mut entry = Vec::with_capacity(width * height);
        let mut powers = Vec::with_capacity(width * height);
        for y in 0..height {
            for x in 0..width {
                let p = (x as f64 + 0.5, y as f64 + 0.5);
                let inside =
                    p.1 <= left.1 && side(apex, left, p) <= 0.0 && side(right, apex, p) <= 0.0;
                entry.push(p.0 as f32);
                powers.push(if inside { power } else { 0.0 });
            }
        }
        View {
            width,
            height,
            entry,
            power: powers,
        }
    }

    /// Entry and power of each pixel, four floats per pixel (two unused), the
    /// texture the shader reads.
    pub fn rgba(&self) -> Vec<f32> {
        self.entry
            .iter()
            .zip(&self.power)
            .flat_map(|(&e, &p)| [e, p, 0.0, 0.0])
            .collect()
    }

    /// The truth's view of pixel (x, y): its position at the reference
    /// line and its F–C spread.
    pub fn truth_at(&self, optics: &Optics, x: usize, y: usize) -> (f64, f64) {
        let i = y * self.width + x;
        let (e, p) = (f64::from(self.entry[i]), f64::from(self.power[i]));
        (
            e + p * (optics.ior - 1.0),
            p * (optics.ior - 1.0) / optics.abbe,
        )
    }
}

/// Which side of the line a → b the point p lies on (negative: left, in
/// picture coordinates with y down).
fn side(a: (f64, f64), b: (f64, f64), p: (f64, f64)) -> f64 {
    (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0)
}

/// The background behind the glass, `height` rows.
pub fn background(kind: Background, height: usize) -> Picture {
    match kind {
        Background::Glass => Picture::glass(SIZE, height, 0.0),
        Background::Judging => Picture::eval(SceneSet::Judging, DEFAULT_PATCH_PX, height, 0.0),
        Background::Training => Picture::eval(SceneSet::Training, DEFAULT_PATCH_PX, height, 0.0),
    }
}

/// The widest texture the page makes: every WebGPU and WebGL2 device takes 4096.
pub const MAX_TEXTURE_WIDTH: usize = 4096;

/// A texture of linear sRGB, RGBA f32 texels.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    /// Width, texels.
    pub width: usize,
    /// Height, texels.
    pub height: usize,
    /// Four floats per texel, the fourth 1.
    pub rgba: Vec<f32>,
}

impl Texture {
    /// One texel per pixel of `picture`, each its region's colour: what the
    /// approximation of `specgen preview` is given. Every region edge of the
    /// scenes lies on a whole pixel, so the texel at ⌊p⌋ is the region at p.
    pub fn of_picture(picture: &Picture, observer: &Observer) -> Texture {
        let image = preview::input(picture, observer);
        Texture {
            width: image.width,
            height: image.height,
            rgba: image
                .pixels
                .iter()
                .flat_map(|c| [c[0] as f32, c[1] as f32, c[2] as f32, 1.0])
                .collect(),
        }
    }

    /// The verification bench's background: smooth colour waves that repeat
    /// across the width, so that linear filtering makes what a sample sees a
    /// smooth function of where it lands.
    pub fn bench(width: usize, height: usize) -> Texture {
        let tau = std::f64::consts::TAU;
        let mut rgba = Vec::with_capacity(width * height * 4);
        for y in 0..height {
            for x in 0..width {
                let (u, v) = (x as f64 / width as f64, y as f64 / height as f64);
                for k in 0..3 {
                    let phase = (k as f64 + 1.0) * u + v * (1.0 + k as f64 * 0.5) + k as f64 / 3.0;
                    rgba.push((0.5 + 0.45 * (tau * phase).sin()) as f32);
                }
                rgba.push(1.0);
            }
        }
        Texture {
            width,
            height,
            rgba,
        }
    }

    /// The texels as the GPU gets them: rows wider than [`MAX_TEXTURE_WIDTH`]
    /// (the eval strips) folded into several texture rows, row y's texel x at
    /// texture row `y·C + x / w` and column `x % w`, w the texture's width and
    /// C = ⌈width / w⌉ (the last piece padded). Returns (w, height·C, texels).
    pub fn folded(&self) -> (usize, usize, Vec<f32>) {
        let w = self.width.min(MAX_TEXTURE_WIDTH);
        let pieces = self.width.div_ceil(w);
        let mut out = vec![0.0; w * self.height * pieces * 4];
        for y in 0..self.height {
            for x in 0..self.width {
                let (row, col) = (y * pieces + x / w, x % w);
                let from = 4 * (y * self.width + x);
                let to = 4 * (row * w + col);
                out[to..to + 4].copy_from_slice(&self.rgba[from..from + 4]);
            }
        }
        (w, self.height * pieces, out)
    }

    /// The texel's RGB (the working space's: what the tables act on); its
    /// fourth float is alpha.
    fn texel(&self, x: i64, y: usize) -> Rgb {
        let x = x.rem_euclid(self.width as i64) as usize;
        let i = 4 * (y * self.width + x);
        Rgb([0, 1, 2].map(|k| f64::from(self.rgba[i + k])))
    }

    /// Row `y` at `p` pixels, as the page's shader fetches it: the texel at
    /// ⌊p⌋ (`linear` false) or the two nearest texel centres mixed, the row
    /// repeating across the width.
    pub fn fetch(&self, p: f64, y: usize, linear: bool) -> Rgb {
        if !linear {
            return self.texel(p.floor() as i64, y);
        }
        let t = p - 0.5;
        let i = t.floor();
        let f = t - i;
        let (a, b) = (self.texel(i as i64, y), self.texel(i as i64 + 1, y));
        a + (b - a) * f
    }
}

/// The first frame's weight left in a TAA history when the live render stops:
/// (1 − α)^K at most this.
pub const SETTLED: f64 = 0.01;

/// How many frames the live render draws of `sets` sets: M for a box average
/// (or a single set); under TAA the K frames after which the first one weighs
/// at most [`SETTLED`], (1 − α)^K ≤ 1 %, at least M and at most the engine
/// model's warm-up (256 frames).
pub fn drawn_frames(accumulate: Accumulate, sets: usize) -> usize {
    match accumulate {
        Accumulate::Taa(options) if sets > 1 => {
            let k = if options.alpha >= 1.0 {
                1
            } else {
                (SETTLED.ln() / (1.0 - options.alpha).ln()).ceil() as usize
            };
            k.clamp(sets, options.warmup.max(sets))
        }
        _ => sets,
    }
}

/// Above this many colours (24 bytes each) the model computes each TAA
/// frame's picture afresh instead of keeping one picture per set.
const CACHE_LIMIT: usize = 1 << 21;

/// The page's shader on the CPU: per pixel, the set it draws, each sample's
/// IOR from the table's offset, the background fetched where it lands, the
/// table's K_n combined over the fetches ([`Table::combine`]) and clamped at
/// 0; then the frames accumulated as the page does. Under TAA (several sets)
/// frame f of [`drawn_frames`] shows pixel (x, y) set `tile.set(f, x, y, M)`,
/// taken into the engine model's [`History`] (the picture wrapped at its
/// edges, as the GPU's resolve pass wraps it); a box average, or one set,
/// averages frames 0 … M − 1 of the whole screen. RGBA f32 per pixel, as the
/// GPU writes its float target.
pub fn shader_model(
    frames: &[Table],
    tile: &Interleave,
    accumulate: Accumulate,
    optics: &Optics,
    view: &View,
    texture: &Texture,
    linear: bool,
) -> Vec<f32> {
    let (width, height) = (view.width, view.height);
    let colour = |table: &Table, i: usize| {
        let (entry, power) = (f64::from(view.entry[i]), f64::from(view.power[i]));
        let seen: Vec<Rgb> = table
            .samples
            .iter()
            .map(|s| {
                let p = entry + power * (optics.ior_of(s.offset) - 1.0);
                texture.fetch(p, i / width, linear)
            })
            .collect();
        Rgb(table.combine(&seen).0.map(|c| c.max(0.0)))
    };
    let sets = frames.len();
    let colours: Vec<Rgb> = match accumulate {
        Accumulate::Taa(options) if sets > 1 => {
            let pixels = width * height;
            let cache: Vec<Vec<Rgb>> = if sets * pixels <= CACHE_LIMIT {
                frames
                    .iter()
                    .map(|t| (0..pixels).map(|i| colour(t, i)).collect())
                    .collect()
            } else {
                Vec::new()
            };
            let mut history = History::new(width, height, options);
            let mut current = vec![Rgb::default(); pixels];
            for f in 0..drawn_frames(accumulate, sets) {
                for (i, c) in current.iter_mut().enumerate() {
                    let set = tile.set(f, i % width, i / width, sets);
                    *c = match cache.get(set) {
                        Some(picture) => picture[i],
                        None => colour(&frames[set], i),
                    };
                }
                history.push(&current);
            }
            history.colours().to_vec()
        }
        _ => {
            let weight = 1.0 / sets as f64;
            (0..width * height)
                .map(|i| frames.iter().map(|t| colour(t, i) * weight).sum())
                .collect()
        }
    };
    // RGBA f32, as the GPU's float target holds it.
    colours
        .iter()
        .flat_map(|&Rgb([r, g, b])| [r as f32, g as f32, b as f32, 1.0])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use specgen::Material;
    use specgen::{Config, ReferenceLine};

    fn optics() -> Optics {
        let bk7 = Material::find("N-BK7").unwrap();
        Optics::of(&Scene::default(), bk7, ReferenceLine::SodiumD)
    }

    #[test]
    fn the_prism_spreads_f_and_c_by_the_scene_spread() {
        let o = optics();
        let view = View::prism(64, 64, 16.0, &o);
        let (x, y) = (32, 40);
        assert!(view.power[y * 64 + x] > 0.0, "the middle is glass");
        assert_eq!(view.power[2 * 64 + 2], 0.0, "a corner is not");
        let (_, spread) = view.truth_at(&o, x, y);
        assert!((spread - 16.0).abs() < 1e-3, "{spread}");
        // Offsets 0 and 1 apart (the F and C lines) land 16 px apart.
        let i = y * 64 + x;
        let land = |offset: f64| {
            f64::from(view.entry[i]) + f64::from(view.power[i]) * (o.ior_of(offset) - 1.0)
        };
        assert!((land(1.0) - land(0.0) - 16.0).abs() < 1e-3);
        assert_eq!(view.truth_at(&o, 2, 2), (2.5, 0.0));
    }

    #[test]
    fn the_gltf_helper_agrees_with_the_abbe_one_at_20_over_v() {
        let abbe = Optics {
            ior: 1.5,
            abbe: 40.0,
            gltf_dispersion: None,
        };
        let gltf = Optics {
            gltf_dispersion: Some(0.5),
            ..abbe
        };
        for offset in [-0.7, 0.0, 0.3, 1.2] {
            assert!((abbe.ior_of(offset) - gltf.ior_of(offset)).abs() < 1e-15);
        }
    }

    #[test]
    fn fetches_repeat_across_the_width_and_interpolate_between_centres() {
        let t = Texture::bench(8, 2);
        assert_eq!(t.fetch(3.2, 1, false), t.texel(3, 1));
        assert_eq!(t.fetch(-0.5, 0, false), t.texel(7, 0));
        assert_eq!(t.fetch(3.5, 0, true), t.texel(3, 0));
        let error = t.fetch(4.0, 0, true) - (t.texel(3, 0) + t.texel(4, 0)) * 0.5;
        assert!(error.0.iter().all(|e| e.abs() < 1e-12), "{error:?}");
        assert_eq!(t.fetch(8.5, 0, true), t.texel(0, 0));
    }

    #[test]
    fn wide_rows_fold_into_texture_rows() {
        let t = Texture::bench(MAX_TEXTURE_WIDTH + 10, 3);
        let (w, h, texels) = t.folded();
        assert_eq!((w, h), (MAX_TEXTURE_WIDTH, 6));
        let at = |row: usize, col: usize| &texels[4 * (row * w + col)..4 * (row * w + col) + 4];
        let logical =
            |x: usize, y: usize| &t.rgba[4 * (y * t.width + x)..4 * (y * t.width + x) + 4];
        assert_eq!(at(2 * 2 + 1, 9), logical(MAX_TEXTURE_WIDTH + 9, 2));
        assert_eq!(at(2 * 2, 7), logical(7, 2));
        assert_eq!(at(1, 10), &[0.0; 4], "padding");
    }

    #[test]
    fn off_the_glass_the_shader_model_returns_the_background() {
        // Σ K_n = I: where every sample sees one colour the output is that colour.
        let frames = specgen::generate_frames(&Config::spectral(8)).unwrap();
        let o = optics();
        let view = View::prism(16, 16, 8.0, &o);
        let tex = Texture::bench(16, 16);
        for accumulate in [Accumulate::Box, Accumulate::default()] {
            let out = shader_model(
                &frames,
                frames.interleave(),
                accumulate,
                &o,
                &view,
                &tex,
                true,
            );
            // The model's RGBA f32 against the texel.
            let c = tex.fetch(0.5, 0, true);
            for (got, want) in out.iter().zip(c.0) {
                assert!((f64::from(*got) - want).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn taa_draws_until_the_first_frame_weighs_a_percent() {
        let taa = |alpha: f64| {
            Accumulate::Taa(specgen::judge::TaaOptions {
                alpha,
                ..Default::default()
            })
        };
        // 0.9^44 = 0.0097, 0.9^43 = 0.0108.
        assert_eq!(drawn_frames(Accumulate::default(), 4), 44);
        assert_eq!(
            drawn_frames(taa(1.0), 4),
            4,
            "at least one pass over the sets"
        );
        assert_eq!(drawn_frames(taa(0.5), 16), 16);
        assert_eq!(
            drawn_frames(taa(0.001), 4),
            256,
            "the engine model's warm-up"
        );
        assert_eq!(drawn_frames(Accumulate::Box, 4), 4);
        assert_eq!(drawn_frames(Accumulate::default(), 1), 1);
    }

    #[test]
    fn the_taa_model_is_the_engine_history_of_per_pixel_sets() {
        // Four sets on the bench: the model is taa::History over the frames
        // whose pixels show the library's tile's sets; it is not the box average.
        let settings = crate::query::parse("n=4&method=spectral&frames=4").unwrap();
        let frames = specgen::generate_frames(&settings.config).unwrap();
        let o = optics();
        let view = View::prism(32, 24, 16.0, &o);
        let tex = Texture::bench(32, 24);
        let tile = frames.interleave();
        assert!(tile.offsets.iter().any(|&o| o != tile.offsets[0]));
        let taa = Accumulate::default();
        let model = shader_model(&frames, tile, taa, &o, &view, &tex, true);
        let pictures: Vec<Vec<f32>> = (0..4)
            .map(|s| shader_model(&frames[s..=s], tile, taa, &o, &view, &tex, true))
            .collect();
        let Accumulate::Taa(options) = taa else {
            unreachable!()
        };
        let mut history = History::new(32, 24, options);
        for f in 0..drawn_frames(taa, 4) {
            let current: Vec<Rgb> = (0..32 * 24)
                .map(|i| {
                    let p = &pictures[tile.set(f, i % 32, i / 32, 4)];
                    Rgb([0, 1, 2].map(|k| f64::from(p[4 * i + k])))
                })
                .collect();
            history.push(&current);
        }
        let mut differs = 0.0f64;
        let boxed = shader_model(&frames, tile, Accumulate::Box, &o, &view, &tex, true);
        for (i, h) in history.colours().iter().enumerate() {
            for (k, &v) in h.0.iter().enumerate() {
                // The single-set pictures were rounded to f32 once.
                assert!((f64::from(model[4 * i + k]) - v).abs() < 1e-6, "pixel {i}");
                differs = differs.max((model[4 * i + k] - boxed[4 * i + k]).abs().into());
            }
        }
        assert!(differs > 1e-3, "TAA is not the box average: {differs}");
        // With α = 1 the history is the last frame alone: frame M − 1, each
        // pixel its own set (what a verification checks exactly).
        let alone = Accumulate::Taa(specgen::judge::TaaOptions {
            alpha: 1.0,
            ..options
        });
        assert_eq!(drawn_frames(alone, 4), 4);
        let frame = shader_model(&frames, tile, alone, &o, &view, &tex, true);
        for i in 0..32 * 24 {
            let p = &pictures[tile.set(3, i % 32, i / 32, 4)];
            assert_eq!(frame[4 * i..4 * i + 3], p[4 * i..4 * i + 3], "pixel {i}");
        }
    }
}
