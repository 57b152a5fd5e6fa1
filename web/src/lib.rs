//! The specgen playground: the library compiled to WebAssembly for a static
//! page (`web/static/`) that renders dispersion on the GPU with the very WGSL
//! or GLSL specgen emits, beside the spectral truth of `specgen preview`.
//!
//! Everything numeric happens here, in the library's own code: reading the
//! address ([`query`]), building the tables, the code panel (what the command
//! line prints), the plot, the truth, the approximation and their CIEDE2000,
//! the scene's geometry and background ([`scene`]), and the CPU model of the
//! page's shader that a verification compares the GPU with. The page's
//! JavaScript only draws and shows.

pub mod query;
pub mod scene;

use query::{Accumulate, Settings};
use scene::{BENCH_SIZE, Optics, SIZE, Texture, View};
use serde::Serialize;
use specgen::Choice;
use specgen::Frames;
use specgen::Material;
use specgen::cli::describe;
use specgen::emit::buffer::Layout;
use specgen::emit::{EmitOptions, Format, emit_frames};
use specgen::judge::Observer;
use specgen::judge::Stats;
use specgen::judge::TaaOptions;
use specgen::judge::image;
use specgen::judge::medium_offsets;
use specgen::judge::plot::{self, PlotFormat};
use specgen::judge::preview::{self, Image, Picture};
use wasm_bindgen::prelude::*;

/// What the page needs to know after an address was read.
#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct Summary<'a> {
    ok: bool,
    error: Option<String>,
    ignored: Vec<String>,
    inactive: Vec<&'static str>,
    command: String,
    format: &'static str,
    samples: usize,
    frames: usize,
    cmf: &'static str,
    material: Option<&'a str>,
    ior: f64,
    abbe: f64,
    gltf_dispersion: Option<f64>,
    spread_px: f64,
    medium: &'a str,
    background: &'static str,
    backend: &'static str,
    verify: bool,
    size: usize,
    bench_size: usize,
    caption: String,
    /// Matrices in the table, N × frames: what the shader holds as constants.
    matrices: usize,
    /// Whether the code panel shows the buffer form, whose numbers are
    /// [`Playground::table_data`] (the command line's `--data`).
    data: bool,
    /// How the live render accumulates several frames: `taa` or `box`.
    accumulate: &'static str,
    /// The TAA history's weight α and variance box γ (the defaults under `box`).
    alpha: f64,
    gamma: f64,
    /// Frames the live render and the verification draw ([`scene::drawn_frames`]).
    drawn_frames: usize,
    /// The library's interleave tile ([`Playground::tile`]), columns and rows.
    tile_width: usize,
    tile_height: usize,
}

/// The name the command line shown gives the buffer form's data, and the
/// page's download of it.
const DATA_FILE: &str = "specgen-data.bin";

/// The truth is the costly part and depends on the scene alone: kept while
/// only the constants change.
#[derive(Debug, Clone, PartialEq)]
struct TruthKey {
    scene: query::Scene,
    line: specgen::ReferenceLine,
}

/// One page's state: the last settings that built, and what was computed from them.
#[wasm_bindgen]
pub struct Playground {
    settings: Settings,
    frames: Frames,
    optics: Optics,
    picture: Picture,
    background_key: Option<query::Background>,
    view: View,
    observer: Observer,
    truth: Option<(TruthKey, Image)>,
    approximation: Option<Image>,
    delta_e: Vec<f64>,
    stats: Option<Stats>,
    code_cache: Option<String>,
}

impl Default for Playground {
    fn default() -> Self {
        Playground::new()
    }
}

#[wasm_bindgen]
impl Playground {
    /// The default settings, built.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Playground {
        let settings = query::parse("").expect("the defaults parse");
        let frames = specgen::generate_frames(&settings.config).expect("the defaults build");
        let medium = Material::find(settings.scene.medium).expect("catalogued");
        let optics = Optics::of(&settings.scene, medium, settings.config.reference_line);
        let picture = scene::background(settings.scene.background, SIZE);
        let view = View::prism(SIZE, SIZE, settings.scene.spread_px, &optics);
        Playground {
            settings,
            frames,
            optics,
            picture,
            background_key: None,
            view,
            observer: Observer::default(),
            truth: None,
            approximation: None,
            delta_e: Vec::new(),
            stats: None,
            code_cache: None,
        }
    }

    /// Read an address query. On success the state is rebuilt; on a refusal it
    /// is kept as it was. Returns a JSON summary of what the page shows;
    /// `error` is the line the command line prints after `specgen: `,
    /// `ignored` the query's keys that are neither a flag nor the page's, and
    /// `inactive` the keys of the settings the method shown does not read.
    pub fn update(&mut self, query: &str) -> String {
        self.code_cache = None;
        let result = query::parse(query).and_then(|s| {
            page_budget(&s)?;
            let frames = specgen::generate_frames(&s.config).map_err(|e| describe(&e))?;
            Ok((s, frames))
        });
        let error = match result {
            Ok((settings, frames)) => {
                self.apply(settings, frames);
                None
            }
            Err(e) => Some(e),
        };
        self.summary(error, query::ignored(query))
    }

    /// Bytes of the code panel's text (UTF-8).
    #[wasm_bindgen(js_name = codeLen)]
    pub fn code_len(&mut self) -> usize {
        self.cached_code().len()
    }

    /// The code panel's first `max_bytes` bytes, cut at a line end: what the
    /// page shows of a text too long to lay out (the download has it whole).
    #[wasm_bindgen(js_name = codeHead)]
    pub fn code_head(&mut self, max_bytes: usize) -> String {
        let code = self.cached_code();
        if code.len() <= max_bytes {
            return code.clone();
        }
        // A newline is one byte in UTF-8: cutting after one is a char boundary.
        let cut = code.as_bytes()[..max_bytes]
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1);
        code[..cut].to_string()
    }

    /// The code panel's whole text as UTF-8 bytes, for the download.
    #[wasm_bindgen(js_name = codeBytes)]
    pub fn code_bytes(&mut self) -> Vec<u8> {
        self.cached_code().as_bytes().to_vec()
    }

    /// Every control the page shows, JSON: an array in `specgen --help` order,
    /// then the scene's keys, then the page's (see [`query::Control`]).
    pub fn flags() -> String {
        serde_json::to_string(&query::controls()).expect("plain data serialises")
    }

    /// The numbers the page's renderers share with the library, JSON, so that
    /// the page copies none of them: `constantMatrices`, per backend, the most
    /// matrices (N × frames) the library writes as constants in that backend's
    /// format (past it, `--layout auto` writes the buffer form, and so does the
    /// page); `texelsPerRow`, the width of the buffer form's data as a texture;
    /// `maxTextureWidth`, the widest texture the page's scene folds into.
    #[wasm_bindgen(js_name = layoutLimits)]
    pub fn layout_limits() -> String {
        serde_json::json!({
            "constantMatrices": {
                "webgpu": constant_matrices(Format::Wgsl),
                "webgl2": constant_matrices(Format::Glsl),
            },
            "texelsPerRow": specgen::emit::buffer::TEXELS_PER_ROW,
            "maxTextureWidth": scene::MAX_TEXTURE_WIDTH,
        })
        .to_string()
    }

    /// The names each select of the page offers, JSON: `{"method": [...], ...}`
    /// (the choices of [`Playground::flags`], for the selects the page has).
    pub fn choices() -> String {
        const SELECTS: [&str; 10] = [
            "method",
            "mode",
            "dispersion",
            "cmf",
            "basis",
            "reference-line",
            "format",
            "background",
            "material",
            "medium",
        ];
        let lists: serde_json::Map<String, serde_json::Value> = query::controls()
            .into_iter()
            .filter(|c| SELECTS.contains(&c.key))
            .filter_map(|c| Some((c.key.to_string(), c.choices?.into())))
            .collect();
        serde_json::Value::Object(lists).to_string()
    }

    /// The code panel: what `specgen` prints for the current flags (with
    /// `--data`, past the format's limit for constants, the buffer form).
    pub fn code(&self) -> String {
        let options = EmitOptions {
            layout: Layout::Auto,
            ..self.settings.options
        };
        emit_frames(&self.frames, self.settings.format, options)
    }

    /// Whether the command line writes the code panel's format in the buffer
    /// form (`--layout auto` past the format's limit for constants).
    fn code_needs_data(&self) -> bool {
        let matrices = self.frames.len() * self.frames.samples_per_frame();
        Layout::Auto
            .uses_buffer(self.settings.format, matrices)
            .unwrap_or(false)
    }

    /// The constants and helpers the WebGPU renderer compiles (`--format wgsl
    /// --snippet`), or with `buffer` their buffer form (`--layout buffer`),
    /// which reads [`Playground::table_data`] from a storage buffer.
    #[wasm_bindgen(js_name = shaderWgsl)]
    pub fn shader_wgsl(&self, buffer: bool) -> String {
        self.snippet(Format::Wgsl, buffer)
    }

    /// The same for the WebGL2 renderer (`--format glsl --snippet`); the
    /// buffer form reads the data from an RGBA32F texture.
    #[wasm_bindgen(js_name = shaderGlsl)]
    pub fn shader_glsl(&self, buffer: bool) -> String {
        self.snippet(Format::Glsl, buffer)
    }

    /// The table's numbers as the buffer form reads them (`--data`):
    /// little-endian f32, [`specgen::emit::buffer::TEXELS_PER_ROW`] texels of
    /// four floats to a row.
    #[wasm_bindgen(js_name = tableData)]
    pub fn table_data(&self) -> Vec<u8> {
        specgen::emit::buffer::data(&self.frames)
    }

    /// The figure of `specgen plot` for the current settings, as SVG.
    #[wasm_bindgen(js_name = plotSvg)]
    pub fn plot_svg(&self) -> String {
        match plot::plot(&self.settings.config, PlotFormat::Svg, plot::DEFAULT_SIZE) {
            Ok(bytes) => String::from_utf8(bytes).unwrap_or_default(),
            Err(e) => format!("<!-- {e} -->"),
        }
    }

    /// Width of the background's rows, pixels (they repeat across the render).
    #[wasm_bindgen(js_name = backgroundWidth)]
    pub fn background_width(&self) -> usize {
        self.picture.width
    }

    /// The background as RGBA f32 linear sRGB, one texel per pixel, rows
    /// folded as [`Texture::folded`] says; its texture width is
    /// [`Playground::texture_width`] of [`Playground::background_width`].
    pub fn background(&self) -> Vec<f32> {
        self.live_texture().folded().2
    }

    /// The working space → linear sRGB, row by row (9 floats): what the
    /// display pass applies before encoding (the identity for sRGB).
    #[wasm_bindgen(js_name = displayMatrix)]
    pub fn display_matrix(&self) -> Vec<f32> {
        let m = self.settings.config.colour_space.matrices().rgb_to_srgb;
        m.0.iter().flatten().map(|&v| v as f32).collect()
    }

    /// The width of the texture that holds rows `row_width` wide.
    #[wasm_bindgen(js_name = textureWidth)]
    pub fn texture_width(row_width: usize) -> usize {
        row_width.min(scene::MAX_TEXTURE_WIDTH)
    }

    /// The live render's view (entry, power, 0, 0 per pixel).
    pub fn view(&self) -> Vec<f32> {
        self.view.rgba()
    }

    /// The verification bench's background, [`BENCH_SIZE`] square.
    #[wasm_bindgen(js_name = benchBackground)]
    pub fn bench_background(&self) -> Vec<f32> {
        Texture::bench(BENCH_SIZE, BENCH_SIZE).folded().2
    }

    /// The verification bench's view: the same prism at [`BENCH_SIZE`].
    #[wasm_bindgen(js_name = benchView)]
    pub fn bench_view(&self) -> Vec<f32> {
        self.bench().rgba()
    }

    /// The tile of per-pixel set offsets the library emits with the table
    /// ([`Frames::interleave`], the JSON's `interleave`), as RGBA f32 texels
    /// (offset, 0, 0, 1), row-major: what the shader picks each pixel's set by
    /// under TAA.
    pub fn tile(&self) -> Vec<f32> {
        self.frames
            .interleave()
            .offsets
            .iter()
            .flat_map(|&o| [o as f32, 0.0, 0.0, 1.0])
            .collect()
    }

    /// The CPU model of the page's shader on the bench (linear fetches),
    /// accumulated as the live render is, RGBA f32.
    #[wasm_bindgen(js_name = benchModel)]
    pub fn bench_model(&self) -> Vec<f32> {
        let texture = Texture::bench(BENCH_SIZE, BENCH_SIZE);
        self.model(&self.bench(), &texture, true, self.settings.accumulate)
    }

    /// The CPU model of the last of M frames alone under TAA (α = 1: the
    /// history is the current frame), each pixel its own set of the tile: what
    /// a verification checks exactly, RGBA f32. Under a box average, or with
    /// one frame, [`Playground::bench_model`].
    #[wasm_bindgen(js_name = benchFrameModel)]
    pub fn bench_frame_model(&self) -> Vec<f32> {
        let texture = Texture::bench(BENCH_SIZE, BENCH_SIZE);
        let alone = match self.settings.accumulate {
            Accumulate::Taa(options) => Accumulate::Taa(TaaOptions {
                alpha: 1.0,
                ..options
            }),
            Accumulate::Box => Accumulate::Box,
        };
        self.model(&self.bench(), &texture, true, alone)
    }

    /// The CPU model of the page's shader on the live scene (texel fetches),
    /// accumulated as the live render is, RGBA f32.
    #[wasm_bindgen(js_name = liveModel)]
    pub fn live_model(&self) -> Vec<f32> {
        let texture = self.live_texture();
        self.model(&self.view, &texture, false, self.settings.accumulate)
    }

    /// The largest absolute difference between two float images (RGB only).
    #[wasm_bindgen(js_name = maxAbsDiff)]
    pub fn max_abs_diff(a: &[f32], b: &[f32]) -> f64 {
        if a.len() != b.len() {
            return f64::INFINITY;
        }
        a.chunks(4)
            .zip(b.chunks(4))
            .flat_map(|(p, q)| (0..3).map(move |k| (f64::from(p[k]) - f64::from(q[k])).abs()))
            .fold(0.0, f64::max)
    }

    /// The spectral truth of the current scene (kept while the scene and the
    /// reference line stay), then the approximation and its CIEDE2000.
    /// Returns JSON: mean, p99, max ΔE and the heat map's scale; with several
    /// frames also `firstFrameMean`, the mean ΔE of frame 0 alone, which the
    /// average improves on.
    #[wasm_bindgen(js_name = renderCpu)]
    pub fn render_cpu(&mut self) -> String {
        let key = TruthKey {
            scene: self.settings.scene.clone(),
            line: self.settings.config.reference_line,
        };
        let quiet = |_: u64| {};
        let at = |x, y| self.view.truth_at(&self.optics, x, y);
        let view = preview::View {
            width: SIZE,
            at: &at,
        };
        if self.truth.as_ref().map(|t| &t.0) != Some(&key) {
            let medium = Material::find(key.scene.medium).expect("catalogued");
            let u = medium_offsets(medium, &key.line.lines());
            let image = preview::truth_through(&self.picture, &self.observer, &u, &view, &quiet);
            self.truth = Some((key, image));
        }
        let truth = &self.truth.as_ref().expect("just computed").1;
        let approx = preview::approximation_through(
            &self.picture,
            &self.observer,
            &self.frames,
            &view,
            &quiet,
        );
        let space = self.settings.config.colour_space;
        self.delta_e = preview::delta_e_in(truth, &approx, self.observer.white, &space, &quiet);
        let first_frame_mean = (self.frames.len() > 1).then(|| {
            let one = &self.frames[..1];
            let image =
                preview::approximation_through(&self.picture, &self.observer, one, &view, &quiet);
            Stats::of(&preview::delta_e_in(
                truth,
                &image,
                self.observer.white,
                &space,
                &quiet,
            ))
            .mean
        });
        let stats = Stats::of(&self.delta_e);
        self.approximation = Some(approx);
        self.stats = Some(stats);
        serde_json::json!({
            "mean": stats.mean,
            "p99": stats.p99,
            "max": stats.max,
            "scale": self.heat_scale(),
            "firstFrameMean": first_frame_mean,
        })
        .to_string()
    }

    /// The truth as RGBA8 sRGB (after [`Playground::render_cpu`]).
    #[wasm_bindgen(js_name = truthRgba)]
    pub fn truth_rgba(&self) -> Vec<u8> {
        self.truth
            .as_ref()
            .map_or_else(Vec::new, |t| rgba8(&image::xyz_to_srgb8(&t.1)))
    }

    /// The CPU approximation as RGBA8 sRGB (after [`Playground::render_cpu`]).
    #[wasm_bindgen(js_name = approximationRgba)]
    pub fn approximation_rgba(&self) -> Vec<u8> {
        self.approximation.as_ref().map_or_else(Vec::new, |a| {
            rgba8(&image::space_to_srgb8(
                a,
                &self.settings.config.colour_space,
            ))
        })
    }

    /// The heat map's colour bar, `width` texels from 0 (left) to the scale
    /// [`Playground::render_cpu`] reports (right), RGBA8, one row.
    #[wasm_bindgen(js_name = heatBarRgba)]
    pub fn heat_bar_rgba(&self, width: usize) -> Vec<u8> {
        let scale = self.heat_scale();
        let last = width.saturating_sub(1).max(1) as f64;
        let ramp: Vec<f64> = (0..width).map(|i| scale * i as f64 / last).collect();
        rgba8(&image::heat_map(&ramp, scale))
    }

    /// The ΔE heat map as RGBA8, from 0 to the scale [`Playground::render_cpu`] reports.
    #[wasm_bindgen(js_name = heatRgba)]
    pub fn heat_rgba(&self) -> Vec<u8> {
        rgba8(&image::heat_map(&self.delta_e, self.heat_scale()))
    }
}

impl Playground {
    fn model(
        &self,
        view: &View,
        texture: &Texture,
        linear: bool,
        accumulate: Accumulate,
    ) -> Vec<f32> {
        let tile = self.frames.interleave();
        scene::shader_model(
            &self.frames,
            tile,
            accumulate,
            &self.optics,
            view,
            texture,
            linear,
        )
    }

    fn apply(&mut self, settings: Settings, frames: Frames) {
        let medium = Material::find(settings.scene.medium).expect("catalogued");
        self.optics = Optics::of(&settings.scene, medium, settings.config.reference_line);
        if self.background_key != Some(settings.scene.background) {
            self.picture = scene::background(settings.scene.background, SIZE);
            self.background_key = Some(settings.scene.background);
        }
        self.view = View::prism(SIZE, SIZE, settings.scene.spread_px, &self.optics);
        self.settings = settings;
        self.frames = frames;
    }

    /// The background's texels in the working space: what the emitted K_n
    /// act on (an engine brings sRGB textures into its space the same way).
    fn live_texture(&self) -> Texture {
        let mut texture = Texture::of_picture(&self.picture, &self.observer);
        let space = self.settings.config.colour_space;
        if !space.is_srgb() {
            let m = space.matrices().srgb_to_rgb;
            for texel in texture.rgba.chunks_mut(4) {
                let c = m.apply([texel[0], texel[1], texel[2]].map(f64::from));
                // RGB into the first three of the texel's four floats.
                for (t, v) in texel.iter_mut().zip(c) {
                    *t = v as f32;
                }
            }
        }
        texture
    }

    fn bench(&self) -> View {
        View::prism(
            BENCH_SIZE,
            BENCH_SIZE,
            self.settings.scene.spread_px,
            &self.optics,
        )
    }

    fn snippet(&self, format: Format, buffer: bool) -> String {
        let options = EmitOptions {
            debug: false,
            snippet: true,
            layout: if buffer {
                Layout::Buffer
            } else {
                Layout::Constants
            },
        };
        // WGSL and GLSL have a buffer form, and the table is finite.
        emit_frames(&self.frames, format, options)
    }

    /// The heat map's top: twice the mean, rounded up to 1, 2 or 5 × 10^k, as
    /// `specgen preview` scales its own.
    fn heat_scale(&self) -> f64 {
        image::nice_ceiling(2.0 * self.stats.map_or(0.0, |s| s.mean))
    }

    fn cached_code(&mut self) -> &String {
        if self.code_cache.is_none() {
            self.code_cache = Some(self.code());
        }
        self.code_cache.as_ref().expect("just filled")
    }

    fn summary(&self, error: Option<String>, ignored: Vec<String>) -> String {
        let s = &self.settings;
        let taa = match s.accumulate {
            Accumulate::Taa(options) => options,
            Accumulate::Box => TaaOptions::default(),
        };
        let summary = Summary {
            ok: error.is_none(),
            error,
            ignored,
            inactive: query::inactive_in(s),
            command: if self.code_needs_data() {
                format!("{} --data {DATA_FILE}", s.command_line())
            } else {
                s.command_line()
            },
            format: s.format.name(),
            samples: s.config.samples,
            frames: s.config.method.frames(),
            cmf: s.config.cmf().name(),
            material: s.config.material.map(|m| m.name),
            ior: self.optics.ior,
            abbe: self.optics.abbe,
            gltf_dispersion: self.optics.gltf_dispersion,
            spread_px: s.scene.spread_px,
            medium: s.scene.medium,
            background: s.scene.background.name(),
            backend: s.backend.name(),
            verify: s.verify,
            size: SIZE,
            bench_size: BENCH_SIZE,
            caption: specgen::judge::describe(&s.config),
            matrices: s.config.samples * s.config.method.frames(),
            data: self.code_needs_data(),
            accumulate: s.accumulate.name(),
            alpha: taa.alpha,
            gamma: taa.gamma,
            drawn_frames: scene::drawn_frames(s.accumulate, self.frames.len()),
            tile_width: self.frames.interleave().width,
            tile_height: self.frames.interleave().height,
        };
        serde_json::to_string(&summary).expect("plain data serialises")
    }
}

/// The most matrices (N × frames) the page builds: about a second of
/// WebAssembly on a laptop core (0.5–0.8 s natively on this project's CI
/// machine), and a code panel of about 2 MB. Larger tables (the command line
/// takes up to 1024 × 1024, 25 s and 142 MB there) would hold the tab for a
/// minute; the page refuses them before any work and names the command.
pub const PAGE_MAX_MATRICES: usize = 16_384;

/// The largest table `format`'s constants are written for, as the library
/// states it ([`specgen::emit::buffer::constant_limit`]); 0 for a format with
/// no limit the page knows.
fn constant_matrices(format: Format) -> usize {
    specgen::emit::buffer::constant_limit(format).map_or(0, |limit| limit.matrices)
}

/// `settings` within what a browser tab builds without freezing.
fn page_budget(settings: &Settings) -> Result<(), String> {
    let (n, m) = (settings.config.samples, settings.config.method.frames());
    if n * m <= PAGE_MAX_MATRICES {
        return Ok(());
    }
    Err(format!(
        "the page builds at most {PAGE_MAX_MATRICES} matrices (N × frames) in a browser tab; {n} × {m} = {} would hold it for too long: run `{}` instead",
        n * m,
        settings.command_line()
    ))
}

fn rgba8(rgb: &[[u8; 3]]) -> Vec<u8> {
    rgb.iter().flat_map(|p| [p[0], p[1], p[2], 255]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_layout_limits_are_the_librarys() {
        let limits: serde_json::Value = serde_json::from_str(&Playground::layout_limits()).unwrap();
        // The compilers' limits measured in Chromium 156 (specgen::emit::buffer).
        assert_eq!(limits["constantMatrices"]["webgpu"], 1365);
        assert_eq!(limits["constantMatrices"]["webgl2"], 1820);
        assert_eq!(limits["texelsPerRow"], 2048);
        assert_eq!(limits["maxTextureWidth"], 4096);
        assert!(!Layout::Auto.uses_buffer(Format::Wgsl, 1365).unwrap());
        assert!(Layout::Auto.uses_buffer(Format::Wgsl, 1366).unwrap());
    }

    #[test]
    fn a_refused_address_keeps_the_last_good_state() {
        let mut p = Playground::new();
        let ok: serde_json::Value = serde_json::from_str(&p.update("n=8&mode=gaussian")).unwrap();
        assert_eq!(ok["ok"], true);
        let code = p.code();
        let bad: serde_json::Value =
            serde_json::from_str(&p.update("mode=fraunhofer&n=5")).unwrap();
        assert_eq!(bad["ok"], false);
        assert_eq!(
            bad["error"],
            "invalid --n for --mode fraunhofer: the Fraunhofer lines come in sets of 3 (F, D, C) or 4 (F, e, D, C), got 5"
        );
        assert_eq!(bad["samples"], 8, "the last good settings");
        assert_eq!(p.code(), code);
    }

    #[test]
    fn the_summary_lists_ignored_and_inactive_keys() {
        let mut p = Playground::new();
        let s: serde_json::Value =
            serde_json::from_str(&p.update("fbclid=x&method=spectral&utm_source=y&fbclid=z"))
                .unwrap();
        assert_eq!(s["ok"], true);
        assert_eq!(s["ignored"], serde_json::json!(["fbclid", "utm_source"]));
        assert_eq!(
            s["inactive"],
            serde_json::json!(["mode", "min", "max", "no-correct", "alpha", "gamma", "box"]),
            "one frame: nothing to accumulate"
        );
        let taa: serde_json::Value =
            serde_json::from_str(&p.update("method=spectral&frames=4&alpha=0.2")).unwrap();
        assert_eq!(
            (&taa["accumulate"], &taa["alpha"], &taa["gamma"]),
            (&"taa".into(), &0.2.into(), &1.0.into())
        );
        assert_eq!(taa["drawnFrames"], 21, "0.8^21 < 1 % < 0.8^20");
        assert_eq!(
            (&taa["tileWidth"], &taa["tileHeight"]),
            (&4.into(), &2.into()),
            "(x + 6y) mod 4"
        );
        assert_eq!(p.tile().len(), 4 * 2 * 4);
        let boxed: serde_json::Value =
            serde_json::from_str(&p.update("method=spectral&frames=4&box")).unwrap();
        assert_eq!(
            (&boxed["accumulate"], &boxed["drawnFrames"]),
            (&"box".into(), &4.into())
        );
        let bad: serde_json::Value =
            serde_json::from_str(&p.update("method=spectral&min=400")).unwrap();
        assert_eq!(bad["ok"], false);
        assert_eq!(
            bad["error"],
            "invalid --min for --method spectral: the spectral method places its own bins \
             over 380-780 nm (--min applies to --method diagonal only)"
        );
        assert_eq!(bad["ignored"], serde_json::json!([]));
        let flags: serde_json::Value = serde_json::from_str(&Playground::flags()).unwrap();
        let keys: Vec<&str> = flags
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["key"].as_str().unwrap())
            .collect();
        for key in ["colour-space", "primaries", "white", "background", "verify"] {
            assert!(keys.contains(&key), "{key}");
        }
        let choices: serde_json::Value = serde_json::from_str(&Playground::choices()).unwrap();
        assert_eq!(
            choices["method"],
            serde_json::json!(["diagonal", "spectral"])
        );
        assert!(choices["medium"].as_array().unwrap().len() > 5);
    }

    #[test]
    fn the_cpu_render_scores_the_prism() {
        let mut p = Playground::new();
        p.update("n=4");
        let fraunhofer: serde_json::Value = serde_json::from_str(&p.render_cpu()).unwrap();
        p.update("n=32&method=spectral");
        let spectral: serde_json::Value = serde_json::from_str(&p.render_cpu()).unwrap();
        let (f, s) = (
            fraunhofer["mean"].as_f64().unwrap(),
            spectral["mean"].as_f64().unwrap(),
        );
        assert!(f > 0.0 && s > 0.0, "{f} {s}");
        assert!(
            s < f,
            "32 spectral bins beat 4 Fraunhofer lines: {s} vs {f}"
        );
        assert_eq!(p.truth_rgba().len(), SIZE * SIZE * 4);
        assert_eq!(p.heat_rgba().len(), SIZE * SIZE * 4);
        // The eval strips are wider than the render: their rows repeat.
        for background in ["judging", "training"] {
            p.update(&format!("background={background}"));
            assert_ne!(p.background_width(), SIZE);
            let stats: serde_json::Value = serde_json::from_str(&p.render_cpu()).unwrap();
            assert!(stats["mean"].as_f64().unwrap() > 0.0, "{background}");
            assert_eq!(p.truth_rgba().len(), SIZE * SIZE * 4);
        }
    }

    #[test]
    fn the_live_model_is_the_library_approximation_where_nothing_is_clamped() {
        // The texel fetches of the page's shader are the library's regions.
        // In another working space both read the background in that space.
        for query in [
            "n=8&method=spectral",
            "n=8&method=spectral&colour-space=display-p3",
        ] {
            let mut p = Playground::new();
            p.update(query);
            p.render_cpu();
            let model = p.model(&p.view, &p.live_texture(), false, Accumulate::Box);
            let approx = p.approximation.as_ref().unwrap();
            let mut compared = 0;
            for (i, a) in approx.pixels.iter().enumerate() {
                if a.iter().all(|&v| v > 1e-6) {
                    for k in 0..3 {
                        let d = (f64::from(model[4 * i + k]) - a[k]).abs();
                        assert!(d < 1e-5, "{query}: pixel {i}: {d}");
                    }
                    compared += 1;
                }
            }
            assert!(compared > SIZE * SIZE / 2, "{query}: {compared}");
        }
    }
}
