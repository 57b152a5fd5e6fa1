//! The page's address: settings in the query, named as the command line's long
//! flags without their dashes (`?n=8&method=spectral&format=wgsl&snippet`).
//!
//! The flags are an options object read by the command line's own parser
//! (`specgen::cli::options`), so a value the command line would refuse is
//! refused here with the line `specgen` prints after `specgen: `. The scene's
//! own settings (`background`, `spread`, `medium`, `ior`, `abbe`,
//! `gltf-dispersion`), how frames are accumulated (`alpha`, `gamma`, read by
//! `specgen eval --taa`'s own parsers, and `box`) and the page's (`backend`,
//! `verify`) are read here, and
//! [`controls`] describes every key for the page's controls. Any other key
//! is ignored ([`ignored`]).

use serde::Serialize;
use specgen::Choice;
use specgen::Material;
use specgen::cli::{self, Kind, Scope};
use specgen::emit::{EmitOptions, Format};
use specgen::judge::preview::MAX_SPREAD_PX;
use specgen::judge::{Rectify, TaaOptions};
use specgen::{Config, MethodKind};

/// Which background the glass stands in front of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Background {
    /// `specgen preview`'s glass scene: measured reflectances, white bars on
    /// black, a checkerboard.
    Glass,
    /// The strip `specgen eval` scores (held-out reflectances).
    Judging,
    /// The strip of the training reflectances.
    Training,
}

impl Background {
    /// Every background, as the page lists them.
    pub const ALL: [Background; 3] = [Background::Glass, Background::Judging, Background::Training];

    /// The name in the address.
    pub fn name(self) -> &'static str {
        match self {
            Background::Glass => "glass",
            Background::Judging => "judging",
            Background::Training => "training",
        }
    }
}

/// Which graphics interface draws the live render.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Backend {
    /// WebGPU where the browser has it, WebGL2 otherwise.
    Auto,
    /// WebGPU only.
    WebGpu,
    /// WebGL2 only.
    WebGl2,
}

impl Backend {
    /// Every choice.
    pub const ALL: [Backend; 3] = [Backend::Auto, Backend::WebGpu, Backend::WebGl2];

    /// The name in the address.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Auto => "auto",
            Backend::WebGpu => "webgpu",
            Backend::WebGl2 => "webgl2",
        }
    }
}

/// The scene the glass is seen in.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// What is behind the glass.
    pub background: Background,
    /// F–C spread inside the prism, pixels.
    pub spread_px: f64,
    /// The medium the spectral truth refracts through (catalogue name).
    pub medium: &'static str,
    /// Base IOR the shader is given; the medium's at the reference line if unset.
    pub ior: Option<f64>,
    /// Abbe number the shader is given; the medium's if unset.
    pub abbe: Option<f64>,
    /// glTF `dispersion` (20/V) instead of the Abbe number: the shader then
    /// calls the glTF helper.
    pub gltf_dispersion: Option<f64>,
}

/// Default F–C spread inside the prism, pixels.
pub const DEFAULT_SPREAD_PX: f64 = 16.0;

impl Default for Scene {
    fn default() -> Self {
        Scene {
            background: Background::Glass,
            spread_px: DEFAULT_SPREAD_PX,
            medium: "N-BK7",
            ior: None,
            abbe: None,
            gltf_dispersion: None,
        }
    }
}

/// How the live render accumulates the frames of a sequence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Accumulate {
    /// An engine's TAA ([`specgen::judge::TaaOptions`]): each pixel draws its own set
    /// of the library's interleave tile, and an exponential history with
    /// weight α is clipped toward its 3×3 neighbourhood's mean into μ ± γσ in
    /// YCoCg.
    Taa(TaaOptions),
    /// A running box average of frames 0 … M − 1, the whole screen drawing
    /// one set per frame (progressive refinement of a still image).
    Box,
}

impl Accumulate {
    /// The name in the page's summary.
    pub fn name(self) -> &'static str {
        match self {
            Accumulate::Taa(_) => "taa",
            Accumulate::Box => "box",
        }
    }
}

impl Default for Accumulate {
    /// TAA with `specgen eval --taa`'s defaults (variance clipping, α and γ
    /// the command line's).
    fn default() -> Self {
        Accumulate::Taa(TaaOptions::default())
    }
}

/// The engine-model flags of `specgen eval` the page takes as its own keys:
/// labels, help, defaults and the reading of a value are the command line's.
pub const TAA_KEYS: [&str; 2] = ["alpha", "gamma"];

/// Everything the address says.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// The generation settings, as the command line would build them.
    pub config: Config,
    /// The code panel's format.
    pub format: Format,
    /// `--debug` and `--snippet`.
    pub options: EmitOptions,
    /// The scene.
    pub scene: Scene,
    /// Which interface draws.
    pub backend: Backend,
    /// Whether to check the GPU against the CPU model after drawing.
    pub verify: bool,
    /// How several frames are accumulated.
    pub accumulate: Accumulate,
    /// The command-line flags that give the same constants, in `--help` order.
    pub flags: Vec<String>,
}

impl Settings {
    /// `specgen` with [`Settings::flags`], quoted for a POSIX shell.
    pub fn command_line(&self) -> String {
        std::iter::once("specgen".to_string())
            .chain(self.flags.iter().map(|f| shell_quote(f)))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// One of the scene's or the page's own keys: what [`controls`] describes
/// and [`parse`] reads besides the command line's flags.
struct PageKey {
    key: &'static str,
    label: &'static str,
    kind: Kind,
    choices: fn() -> Option<Vec<String>>,
    default: Option<&'static str>,
    help: &'static str,
    group: &'static str,
}

/// The scene's keys, then the page's.
const PAGE_KEYS: [PageKey; 9] = [
    PageKey {
        key: "background",
        label: "Background",
        kind: Kind::Choice,
        choices: || Some(names(&Background::ALL, Background::name)),
        default: Some("glass"),
        help: "What the glass stands in front of: glass (specgen preview's scene), judging or \
               training (the strips specgen eval scores).",
        group: "scene",
    },
    PageKey {
        key: "spread",
        label: "F-C spread (px)",
        kind: Kind::Number,
        choices: || None,
        default: Some("16"),
        help: "How far apart the F and C lines land inside the prism, pixels (0 to 4096).",
        group: "scene",
    },
    PageKey {
        key: "medium",
        label: "Medium",
        kind: Kind::Choice,
        choices: || Some(Material::all().iter().map(|m| m.name.to_string()).collect()),
        default: None,
        help: "The catalogued material the spectral truth refracts through (default: the \
               material, else N-BK7).",
        group: "scene",
    },
    PageKey {
        key: "ior",
        label: "IOR",
        kind: Kind::Number,
        choices: || None,
        default: None,
        help: "The base IOR the shader is given (1 to 4; default the medium's at the reference \
               line).",
        group: "scene",
    },
    PageKey {
        key: "abbe",
        label: "Abbe number",
        kind: Kind::Number,
        choices: || None,
        default: None,
        help: "The Abbe number the shader is given (1 to 1000; default the medium's).",
        group: "scene",
    },
    PageKey {
        key: "gltf-dispersion",
        label: "glTF dispersion",
        kind: Kind::Number,
        choices: || None,
        default: None,
        help: "glTF's dispersion (20/V, 0.001 to 20) instead of the Abbe number: the shader then \
               calls the glTF helper.",
        group: "scene",
    },
    PageKey {
        key: "box",
        label: "Box average",
        kind: Kind::Switch,
        choices: || None,
        default: None,
        help: "Accumulate the frames as a running box average of frames 0 to M-1, the whole \
               screen drawing one set per frame, instead of an engine's TAA (each pixel its own \
               set of the interleave tile, an exponential history with variance clipping).",
        group: "frames",
    },
    PageKey {
        key: "backend",
        label: "Graphics",
        kind: Kind::Choice,
        choices: || Some(names(&Backend::ALL, Backend::name)),
        default: Some("auto"),
        help: "Which interface draws: auto (WebGPU where the browser has it, WebGL2 otherwise), \
               webgpu or webgl2.",
        group: "page",
    },
    PageKey {
        key: "verify",
        label: "Verify",
        kind: Kind::Switch,
        choices: || None,
        default: None,
        help: "Check the GPU against the library's CPU model of the shader after each render.",
        group: "page",
    },
];

fn names<T: Copy>(all: &[T], name: fn(T) -> &'static str) -> Vec<String> {
    all.iter().map(|&v| name(v).to_string()).collect()
}

/// What a control of the page is: `Playground.flags()`'s entries.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Control {
    /// The key in the address.
    pub key: &'static str,
    /// The command line's flag (`--n`); `None` for the scene's and the page's keys.
    pub flag: Option<String>,
    /// A few words naming it.
    pub label: &'static str,
    /// `int`, `number`, `choice`, `switch` or `text`.
    pub kind: &'static str,
    /// The names a choice takes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub choices: Option<Vec<String>>,
    /// Its value when left out of the address, if it has one of its own.
    pub default: Option<&'static str>,
    /// One or two sentences.
    pub help: &'static str,
    /// The methods that read it; `None`: every method.
    pub methods: Option<Vec<&'static str>>,
    /// Where docs/ explains it.
    pub doc: &'static str,
    /// `constants`, `output`, `scene` or `page`.
    pub group: &'static str,
}

/// Every control, in `specgen --help` order, then the scene's keys, then the page's.
pub fn controls() -> Vec<Control> {
    let flags = cli::flags(Scope::Options).map(|f| Control {
        key: f.key,
        flag: Some(f.long()),
        label: f.label,
        kind: f.kind.name(),
        choices: f.choices(),
        default: f.default,
        help: f.help,
        methods: f.only.map(|only| vec![only.method.name()]),
        doc: f.doc,
        group: f.group.name(),
    });
    let page = PAGE_KEYS.iter().map(|k| Control {
        key: k.key,
        flag: None,
        label: k.label,
        kind: k.kind.name(),
        choices: (k.choices)(),
        default: k.default,
        help: k.help,
        methods: None,
        doc: match k.group {
            "scene" => "playground.md#the-scene",
            "frames" => "playground.md#accumulating-frames",
            _ => "playground.md#contract-links-and-automation",
        },
        group: k.group,
    });
    let taa = TAA_KEYS.iter().map(|&key| {
        let f = cli::flag(Scope::Eval, key).expect("an eval flag");
        Control {
            key: f.key,
            flag: None,
            label: f.label,
            kind: f.kind.name(),
            choices: f.choices(),
            default: f.default,
            help: f.help,
            methods: Some(vec![MethodKind::Spectral.name()]),
            doc: "playground.md#accumulating-frames",
            group: "frames",
        }
    });
    let mut all: Vec<Control> = flags.chain(page).collect();
    // The accumulation's controls together, before the page's own.
    let at = all.iter().position(|c| c.key == "box").expect("listed");
    all.splice(at..at, taa);
    all
}

/// The keys of the settings that `method` does not read: its controls are
/// off, and the address and the command line leave them out.
pub fn inactive(method: MethodKind) -> Vec<&'static str> {
    cli::flags(Scope::Options)
        .filter(|f| !f.applies_to(method))
        .map(|f| f.key)
        .collect()
}

/// The keys that `settings` do not read: [`inactive`]'s, then the
/// accumulation's with a single frame (`box` too) or a box average (α, γ).
pub fn inactive_in(settings: &Settings) -> Vec<&'static str> {
    let mut keys = inactive(settings.config.method.kind());
    if settings.config.method.frames() == 1 {
        keys.extend(TAA_KEYS);
        keys.push("box");
    } else if settings.accumulate == Accumulate::Box {
        keys.extend(TAA_KEYS);
    }
    keys
}

/// The keys of `query` that are neither a flag nor one of the page's (a
/// tracker's `fbclid`, `utm_source`): ignored, each listed once in the order
/// they appear. A malformed query has none.
pub fn ignored(query: &str) -> Vec<String> {
    let mut ignored: Vec<String> = Vec::new();
    for (key, _) in pairs(query).unwrap_or_default() {
        if known(&key).is_none() && !ignored.contains(&key) {
            ignored.push(key);
        }
    }
    ignored
}

/// Whether `key` is a flag (`Some(true)`) or one of the page's keys (`Some(false)`).
fn known(key: &str) -> Option<bool> {
    if cli::flag(Scope::Options, key).is_some() {
        Some(true)
    } else {
        (PAGE_KEYS.iter().any(|k| k.key == key) || TAA_KEYS.contains(&key)).then_some(false)
    }
}

/// Read a query string (with or without its leading `?`). The flags are read
/// by the command line's own parser; the error is one line: the command
/// line's message for a flag, or a like one for the page's own settings.
/// Keys that are neither are ignored ([`ignored`]).
pub fn parse(query: &str) -> Result<Settings, String> {
    let pairs = pairs(query)?;
    let mut flags = Vec::new();
    // The last occurrence of a page key wins, as a flag's does.
    let mut page: Vec<(&str, &str)> = Vec::new();
    for (key, value) in &pairs {
        match known(key) {
            Some(true) => flags.push((key.as_str(), value.as_str())),
            Some(false) => {
                page.retain(|(k, _)| k != key);
                page.push((key.as_str(), value.as_str()));
            }
            None => {}
        }
    }
    let get = |key: &str| page.iter().find(|(k, _)| *k == key).map(|(_, v)| *v);
    let request = cli::options(flags)?;
    let config = request.config;

    let mut scene = Scene::default();
    if let Some(v) = get("background") {
        scene.background = named_page(&Background::ALL, Background::name, "background", v)?;
    }
    if let Some(v) = get("spread") {
        let allowed = format!("a number of pixels from 0 to {MAX_SPREAD_PX}");
        let spread = number(Some(v), "spread", &allowed, |x| {
            (0.0..=MAX_SPREAD_PX).contains(&x)
        })?;
        scene.spread_px = spread.expect("a value was given");
    }
    scene.medium = match (get("medium"), config.material) {
        (Some(v), _) => {
            Material::find(v)
                .ok()
                .ok_or_else(|| {
                    format!(
                        "invalid value '{}' for medium: unknown material (allowed: {})",
                        cli::quoted(v),
                        names_of_materials()
                    )
                })?
                .name
        }
        (None, Some(m)) => m.name,
        (None, None) => Scene::default().medium,
    };
    scene.ior = number(get("ior"), "ior", "a number from 1 to 4", |v| {
        (1.0..=4.0).contains(&v)
    })?;
    scene.abbe = number(get("abbe"), "abbe", "a number from 1 to 1000", |v| {
        (1.0..=1000.0).contains(&v)
    })?;
    scene.gltf_dispersion = number(
        get("gltf-dispersion"),
        "gltf-dispersion",
        "a number from 0.001 to 20",
        |v| (0.001..=20.0).contains(&v),
    )?;
    let backend = match get("backend") {
        Some(v) => named_page(&Backend::ALL, Backend::name, "backend", v)?,
        None => Backend::Auto,
    };
    let verify = switch(get("verify"), "verify")?;
    // α and γ are read (and refused) even when a box average or a single
    // frame leaves them unused, as the command line reads every value given.
    let taa = TaaOptions {
        alpha: cli::number(Scope::Eval, "alpha", get("alpha"))?,
        gamma: cli::number(Scope::Eval, "gamma", get("gamma"))?,
        rectify: Rectify::Variance,
        ..TaaOptions::default()
    };
    let accumulate = if switch(get("box"), "box")? {
        Accumulate::Box
    } else {
        Accumulate::Taa(taa)
    };
    Ok(Settings {
        config,
        format: request.format,
        options: request.options,
        scene,
        backend,
        verify,
        accumulate,
        flags: request.args,
    })
}

/// A page switch: present (`""`, `1`, `true`) or not (absent, `0`, `false`).
fn switch(value: Option<&str>, key: &str) -> Result<bool, String> {
    match value {
        None | Some("0" | "false") => Ok(false),
        Some("" | "1" | "true") => Ok(true),
        Some(v) => Err(format!(
            "unexpected value '{}' for {key}; it takes none",
            cli::quoted(v)
        )),
    }
}

fn names_of_materials() -> String {
    let names: Vec<&str> = Material::all().iter().map(|m| m.name).collect();
    names.join(", ")
}

/// `key=value` pairs, percent-decoded, `+` read as a space.
fn pairs(query: &str) -> Result<Vec<(String, String)>, String> {
    let query = query.strip_prefix('?').unwrap_or(query);
    query
        .split('&')
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (k, v) = p.split_once('=').unwrap_or((p, ""));
            Ok((decode(k)?, decode(v)?))
        })
        .collect()
}

fn decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' => {
                let hex = s
                    .get(i + 1..i + 3)
                    .and_then(|h| u8::from_str_radix(h, 16).ok())
                    .ok_or_else(|| {
                        format!("the address has a malformed escape in '{}'", cli::quoted(s))
                    })?;
                out.push(hex);
                i += 2;
            }
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8(out).map_err(|_| format!("the address is not UTF-8 in '{}'", cli::quoted(s)))
}

/// One of `all` by name, for the page's own settings.
fn named_page<T: Copy>(
    all: &[T],
    name: fn(T) -> &'static str,
    key: &str,
    v: &str,
) -> Result<T, String> {
    all.iter().copied().find(|&t| name(t) == v).ok_or_else(|| {
        let allowed: Vec<&str> = all.iter().map(|&t| name(t)).collect();
        format!(
            "invalid value '{}' for {key} (allowed: {})",
            cli::quoted(v),
            allowed.join(", ")
        )
    })
}

/// An optional page number within `ok`.
fn number(
    value: Option<&str>,
    key: &str,
    allowed: &str,
    ok: impl Fn(f64) -> bool,
) -> Result<Option<f64>, String> {
    match value {
        None => Ok(None),
        Some(v) => match v.parse::<f64>() {
            Ok(x) if x.is_finite() && ok(x) => Ok(Some(x)),
            _ => Err(format!(
                "invalid value '{}' for {key}: expected {allowed}",
                cli::quoted(v)
            )),
        },
    }
}

/// `s` as one word of a POSIX shell command.
fn shell_quote(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+".contains(c));
    if plain {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use specgen::{Cmf, Method};

    #[test]
    fn defaults_are_the_command_lines() {
        let s = parse("").unwrap();
        assert_eq!(s.config, Config::default());
        assert_eq!(s.format, Format::Text);
        assert_eq!(s.options, EmitOptions::default());
        assert_eq!(s.command_line(), "specgen");
        assert_eq!(s.scene, Scene::default());
    }

    #[test]
    fn a_shared_link_reads_as_its_flags() {
        let s = parse("?n=8&method=spectral&material=bk7&frames=4&format=wgsl&snippet").unwrap();
        assert_eq!(s.config.samples, 8);
        let Method::Spectral(spectral) = s.config.method else {
            panic!("{:?}", s.config.method)
        };
        assert_eq!(spectral.frames, 4);
        assert_eq!(
            s.config.cmf(),
            Cmf::Cie1931,
            "the spectral method's default observer"
        );
        assert_eq!(s.config.material.map(|m| m.name), Some("N-BK7"));
        assert_eq!(s.format, Format::Wgsl);
        assert!(s.options.snippet && !s.options.debug);
        assert_eq!(
            s.command_line(),
            "specgen --n 8 --method spectral --material N-BK7 --frames 4 --format wgsl --snippet"
        );
        assert_eq!(s.scene.medium, "N-BK7");
    }

    #[test]
    fn the_last_observer_flag_wins() {
        assert_eq!(
            parse("cmf=cie1964&lut").unwrap().config.cmf(),
            Cmf::Cie1931Table5nm
        );
        assert_eq!(parse("lut&cmf=cie1964").unwrap().config.cmf(), Cmf::Cie1964);
        assert_eq!(parse("lut&analytic").unwrap().config.cmf(), Cmf::Wyman);
        assert_eq!(parse("analytic&lut=0").unwrap().config.cmf(), Cmf::Wyman);
        let s = parse("lut&cmf=cie1964&lut").unwrap();
        assert_eq!(s.config.cmf(), Cmf::Cie1931Table5nm);
        assert_eq!(s.command_line(), "specgen --cmf cie1931-5nm");
    }

    #[test]
    fn refusals_speak_as_the_command_line() {
        assert_eq!(
            parse("n=0").unwrap_err(),
            "invalid value '0' for '--n <INT>': expected an integer from 3 to 1024"
        );
        assert_eq!(
            parse("method=prism").unwrap_err(),
            "invalid value 'prism' for '--method <METHOD>' (allowed: diagonal, spectral)"
        );
        assert_eq!(
            parse("method=spectral&frames=0").unwrap_err(),
            "invalid value '0' for '--frames <M>': expected an integer from 1 to 1024"
        );
        assert!(parse("material=unobtainium").unwrap_err().starts_with(
            "invalid value 'unobtainium' for '--material <NAME>': unknown material (allowed: N-BK7,"
        ));
        assert_eq!(
            parse("snippet=yes").unwrap_err(),
            "unexpected value 'yes' for '--snippet' found; no more were expected"
        );
        assert_eq!(
            parse("backend=vulkan").unwrap_err(),
            "invalid value 'vulkan' for backend (allowed: auto, webgpu, webgl2)"
        );
        assert_eq!(
            parse("ior=0.5").unwrap_err(),
            "invalid value '0.5' for ior: expected a number from 1 to 4"
        );
        // What the command line refuses for the method, the address does too.
        assert_eq!(
            parse("method=spectral&no-correct").unwrap_err(),
            "invalid --no-correct for --method spectral: the spectral method's matrices always \
             sum to the identity (--no-correct applies to --method diagonal only)"
        );
        assert!(
            parse("basis=fitted")
                .unwrap_err()
                .starts_with("invalid --basis for --method diagonal: ")
        );
    }

    #[test]
    fn echoed_values_are_cut_as_the_command_line_cuts_them() {
        let long = "9".repeat(60);
        let e = parse(&format!("n={long}")).unwrap_err();
        assert_eq!(
            e,
            format!(
                "invalid value '{}…' for '--n <INT>': expected an integer from 3 to 1024",
                "9".repeat(40)
            )
        );
        let e = parse(&format!("backend=%0A{long}")).unwrap_err();
        assert!(e.starts_with("invalid value '\\n999"), "{e}");
        assert!(!e.contains('\n') && e.contains('…'), "{e}");
    }

    #[test]
    fn unknown_keys_are_ignored_and_listed_once() {
        let s = parse("fbclid=abc&n=8&utm_source=x&fbclid=def").unwrap();
        assert_eq!(s.config.samples, 8);
        assert_eq!(
            ignored("fbclid=abc&n=8&utm_source=x&fbclid=def"),
            ["fbclid", "utm_source"]
        );
        assert!(ignored("n=8&spread=4&verify").is_empty());
        // The command line's other flags are not the page's.
        assert_eq!(
            ignored("output=x.txt&list-materials"),
            ["output", "list-materials"]
        );
    }

    #[test]
    fn the_working_space_flags_are_read() {
        let s = parse("colour-space=display-p3&method=spectral").unwrap();
        assert_eq!(s.config.colour_space.name(), "display-p3");
        assert_eq!(
            s.command_line(),
            "specgen --method spectral --colour-space display-p3"
        );
        let s = parse("primaries=0.68,0.32,0.265,0.69,0.15,0.06&white=0.3127,0.329").unwrap();
        assert!(!s.config.colour_space.is_srgb());
        assert_eq!(
            parse("white=0.3,0.3").unwrap_err(),
            "the following required arguments were not provided: --primaries <xr,yr,xg,yg,xb,yb>"
        );
    }

    #[test]
    fn inactive_keys_are_the_other_methods() {
        assert_eq!(inactive(MethodKind::Diagonal), ["basis", "frames"]);
        assert_eq!(
            inactive(MethodKind::Spectral),
            ["mode", "min", "max", "no-correct"]
        );
    }

    #[test]
    fn controls_describe_every_key_in_help_order() {
        let controls = controls();
        let keys: Vec<&str> = controls.iter().map(|c| c.key).collect();
        assert_eq!(
            keys,
            [
                "n",
                "mode",
                "min",
                "max",
                "dispersion",
                "cmf",
                "lut",
                "analytic",
                "method",
                "material",
                "basis",
                "colour-space",
                "primaries",
                "white",
                "frames",
                "no-correct",
                "reference-line",
                "format",
                "debug",
                "snippet",
                "background",
                "spread",
                "medium",
                "ior",
                "abbe",
                "gltf-dispersion",
                "alpha",
                "gamma",
                "box",
                "backend",
                "verify",
            ]
        );
        let json = serde_json::to_value(&controls).unwrap();
        assert_eq!(
            json[0],
            serde_json::json!({
                "key": "n", "flag": "--n", "label": "N", "kind": "int", "default": "4",
                "help": "Number of wavelength samples N (an integer from 3 to 1024; fraunhofer takes 3 or 4).",
                "methods": null, "doc": "cli.md#generation-flags", "group": "constants",
            })
        );
        let mode = &json[1];
        assert_eq!(
            mode["choices"],
            serde_json::json!(["fraunhofer", "gaussian", "linear"])
        );
        assert_eq!(mode["methods"], serde_json::json!(["diagonal"]));
        let material = controls.iter().find(|c| c.key == "material").unwrap();
        assert!(
            material
                .choices
                .as_ref()
                .unwrap()
                .contains(&"N-BK7".to_string())
        );
        let space = controls.iter().find(|c| c.key == "colour-space").unwrap();
        assert_eq!(space.choices.as_ref().unwrap()[0], "srgb");
        for c in &controls {
            assert_eq!(c.choices.is_some(), c.kind == "choice", "{}", c.key);
            assert!(!c.label.is_empty() && !c.help.is_empty(), "{}", c.key);
            let page = matches!(c.group, "scene" | "frames" | "page");
            assert_eq!(c.flag.is_none(), page, "{}", c.key);
            // Every default is a value the key accepts.
            if let Some(default) = c.default {
                let method = c.methods.as_ref().map_or("diagonal", |m| m[0]);
                let query = format!("method={method}&{}={default}", c.key);
                assert!(parse(&query).is_ok(), "{query}");
            }
        }
    }

    #[test]
    fn frames_accumulate_with_the_engine_model_unless_box_is_set() {
        let s = parse("method=spectral&frames=4").unwrap();
        assert_eq!(s.accumulate, Accumulate::Taa(TaaOptions::default()));
        assert!(inactive_in(&s).iter().all(|k| !TAA_KEYS.contains(k)));
        let s = parse("method=spectral&frames=4&alpha=0.25&gamma=2").unwrap();
        let Accumulate::Taa(taa) = s.accumulate else {
            panic!("{:?}", s.accumulate)
        };
        assert_eq!(
            (taa.alpha, taa.gamma, taa.rectify),
            (0.25, 2.0, Rectify::Variance)
        );
        assert_eq!(
            s.command_line(),
            "specgen --method spectral --frames 4",
            "the page's own keys"
        );
        let s = parse("method=spectral&frames=4&box").unwrap();
        assert_eq!(s.accumulate, Accumulate::Box);
        assert!(inactive_in(&s).ends_with(&["alpha", "gamma"]));
        // One frame: nothing to accumulate.
        let s = parse("method=spectral").unwrap();
        assert!(inactive_in(&s).ends_with(&["alpha", "gamma", "box"]));
        // Refused in the command line's words (`specgen eval --taa --alpha 0`).
        assert_eq!(
            parse("method=spectral&frames=4&alpha=0").unwrap_err(),
            "invalid value '0' for '--alpha <WEIGHT>': expected a weight above 0, at most 1"
        );
        assert_eq!(
            parse("gamma=9").unwrap_err(),
            "invalid value '9' for '--gamma <SIGMAS>': expected a number of standard \
             deviations from 0.25 to 8"
        );
        assert_eq!(
            parse("box=yes").unwrap_err(),
            "unexpected value 'yes' for box; it takes none"
        );
        // The controls are the command line's words and defaults.
        let alpha = controls().into_iter().find(|c| c.key == "alpha").unwrap();
        let flag = cli::flag(Scope::Eval, "alpha").unwrap();
        assert_eq!(
            (alpha.label, alpha.help, alpha.default),
            (flag.label, flag.help, flag.default)
        );
        assert!(ignored("alpha=0.5&gamma=1&box").is_empty());
    }

    #[test]
    fn values_are_decoded_and_quoted_back() {
        let s = parse("material=fused%20quartz&medium=water&mode=linear&min=400.5").unwrap();
        assert_eq!(s.config.material.map(|m| m.name), Some("fused-silica"));
        assert_eq!(s.scene.medium, "water");
        let Method::Diagonal(diagonal) = s.config.method else {
            panic!("{:?}", s.config.method)
        };
        assert_eq!(diagonal.range.min_nm, 400.5);
        assert_eq!(shell_quote("fused quartz"), "'fused quartz'");
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
        assert!(parse("n=%zz").is_err());
    }
}
