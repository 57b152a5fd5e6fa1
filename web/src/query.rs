//! The page's address: settings in the query, named as the command line's long
//! flags without their dashes (`?n=8&method=spectral&format=wgsl&snippet`).
//!
//! A value the command line would refuse is refused here with the line
//! `specgen` prints after `specgen: `; a library error is described by the same
//! function the command line uses. The scene's own settings (`background`,
//! `spread`, `medium`, `ior`, `abbe`, `gltf-dispersion`) and the page's
//! (`backend`, `verify`) are read here too.

use specgen::colour::working_space::{ColourSpace, D65_XY, Primaries};
use specgen::emit::{EmitOptions, Format};
use specgen::flags::{
    parse_colour_space, parse_count, parse_frames, parse_material, parse_spread, parse_wavelength,
};
use specgen::{Basis, Cmf, Config, DispersionModel, Method, Mode, ReferenceLine};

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
    /// The command-line flags that give the same constants, in `--help` order.
    pub flags: Vec<String>,
    /// Keys of the address that are neither a flag nor a page key, in the
    /// order they came, each once: links pick up tracking keys (`fbclid`,
    /// `utm_source`) that must not stop the page.
    pub ignored: Vec<String>,
    /// Keys the method does not read: the page disables their controls and
    /// they stay off the command line.
    pub inactive: Vec<&'static str>,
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

/// The generation and output flags, in the order `specgen --help` lists them:
/// (address key, flag, value name; `None` for a switch).
const FLAGS: [(&str, &str, Option<&str>); 20] = [
    ("n", "--n", Some("INT")),
    ("mode", "--mode", Some("MODE")),
    ("min", "--min", Some("NM")),
    ("max", "--max", Some("NM")),
    ("dispersion", "--dispersion", Some("MODEL")),
    ("cmf", "--cmf", Some("NAME")),
    ("lut", "--lut", None),
    ("analytic", "--analytic", None),
    ("method", "--method", Some("METHOD")),
    ("material", "--material", Some("NAME")),
    ("basis", "--basis", Some("BASIS")),
    ("colour-space", "--colour-space", Some("NAME")),
    ("primaries", "--primaries", Some("xr,yr,xg,yg,xb,yb")),
    ("white", "--white", Some("x,y")),
    ("frames", "--frames", Some("M")),
    ("no-correct", "--no-correct", None),
    ("reference-line", "--reference-line", Some("LINE")),
    ("format", "--format", Some("FORMAT")),
    ("debug", "--debug", None),
    ("snippet", "--snippet", None),
];

/// The scene's and the page's keys.
const PAGE_KEYS: [&str; 8] = [
    "background",
    "spread",
    "medium",
    "ior",
    "abbe",
    "gltf-dispersion",
    "backend",
    "verify",
];

/// Read a query string (with or without its leading `?`). The error is one
/// line: the command line's message for a flag, or a like one for the page's
/// own settings.
pub fn parse(query: &str) -> Result<Settings, String> {
    let pairs = pairs(query)?;
    // The last occurrence of a key wins, as on the command line; the observer
    // flags --cmf, --lut and --analytic also compete by position.
    let mut values: Vec<(&str, String)> = Vec::new();
    let mut cmf_order: Vec<&str> = Vec::new();
    let ignored = unknown_keys(query);
    for (key, value) in &pairs {
        let Some(known) = known_key(key) else {
            continue;
        };
        if matches!(known, "cmf" | "lut" | "analytic") {
            cmf_order.retain(|&k| k != known);
            cmf_order.push(known);
        }
        values.retain(|(k, _)| *k != known);
        values.push((known, value.clone()));
    }
    let get = |key: &str| {
        values
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, v)| v.as_str())
    };

    let mut config = Config::default();
    if let Some(v) = get("n") {
        config.samples = parse_count(v).map_err(|e| invalid("n", v, &e))?;
    }
    if let Some(v) = get("mode") {
        config.mode = named(&Mode::ALL, Mode::name, "mode", v)?;
    }
    if let Some(v) = get("min") {
        config.min_nm = parse_wavelength(v).map_err(|e| invalid("min", v, &e))?;
    }
    if let Some(v) = get("max") {
        config.max_nm = parse_wavelength(v).map_err(|e| invalid("max", v, &e))?;
    }
    if let Some(v) = get("dispersion") {
        config.dispersion = named(
            &DispersionModel::ALL,
            DispersionModel::name,
            "dispersion",
            v,
        )?;
    }
    let cmf = match get("cmf") {
        Some(v) => Some(named(&Cmf::ALL, Cmf::name, "cmf", v)?),
        None => None,
    };
    let lut = switch("lut", get("lut"))?;
    let analytic = switch("analytic", get("analytic"))?;
    if let Some(v) = get("method") {
        config.method = named(&Method::ALL, Method::name, "method", v)?;
    }
    if let Some(v) = get("material") {
        config.material = Some(parse_material(v).map_err(|e| invalid("material", v, &e))?);
    }
    let basis = match get("basis") {
        Some(v) => Some(named(&Basis::ALL, Basis::name, "basis", v)?),
        None => None,
    };
    config.colour_space = colour_space(get("colour-space"), get("primaries"), get("white"))?;
    config.basis = basis.unwrap_or(Basis::default_for(&config.colour_space));
    if let Some(v) = get("frames") {
        config.frames = parse_frames(v).map_err(|e| invalid("frames", v, &e))?;
    }
    config.correct = !switch("no-correct", get("no-correct"))?;
    if let Some(v) = get("reference-line") {
        let lines = [ReferenceLine::SodiumD, ReferenceLine::HeliumD];
        config.reference_line = named(&lines, ReferenceLine::name, "reference-line", v)?;
    }
    let format = match get("format") {
        Some(v) => named(&Format::ALL, Format::name, "format", v)?,
        None => Format::Text,
    };
    let options = EmitOptions {
        debug: switch("debug", get("debug"))?,
        snippet: switch("snippet", get("snippet"))?,
    };
    // The last of --lut, --analytic and --cmf that was switched on wins.
    let chosen = cmf_order.iter().rev().find_map(|&k| match k {
        "cmf" => cmf,
        "lut" if lut => Some(Cmf::Cie1931Table5nm),
        "analytic" if analytic => Some(Cmf::Wyman),
        _ => None,
    });
    config.cmf = chosen.unwrap_or(config.method.default_cmf());

    let mut scene = Scene::default();
    if let Some(v) = get("background") {
        scene.background = named_page(&Background::ALL, Background::name, "background", v)?;
    }
    if let Some(v) = get("spread") {
        scene.spread_px = parse_spread(v).map_err(|e| invalid("spread", v, &e))?;
    }
    scene.medium = match (get("medium"), config.material) {
        (Some(v), _) => {
            parse_material(v)
                .map_err(|e| invalid("medium", v, &e))?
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
    let verify = switch("verify", get("verify"))?;

    let inactive = inactive_keys(config.method);
    // What the method does not read takes its default, so that the code panel
    // is what the command line without those flags prints.
    let defaults = Config::default();
    for &key in &inactive {
        match key {
            "mode" => config.mode = defaults.mode,
            "min" => config.min_nm = defaults.min_nm,
            "max" => config.max_nm = defaults.max_nm,
            "no-correct" => config.correct = defaults.correct,
            "basis" => config.basis = Basis::default_for(&config.colour_space),
            _ => {}
        }
    }
    let mut flags = Vec::new();
    for (key, flag, value_name) in FLAGS {
        if inactive.contains(&key) {
            continue;
        }
        match (key, value_name) {
            ("cmf" | "lut" | "analytic", _) => {
                // One flag says which observer won.
                if key == "cmf" && chosen.is_some() {
                    flags.push("--cmf".to_string());
                    flags.push(config.cmf.name().to_string());
                }
            }
            ("material", _) => {
                if let Some(m) = config.material {
                    flags.push(flag.to_string());
                    flags.push(m.name.to_string());
                }
            }
            (_, Some(_)) => {
                if let Some(v) = get(key) {
                    flags.push(flag.to_string());
                    flags.push(v.to_string());
                }
            }
            (_, None) => {
                if switch(key, get(key))? {
                    flags.push(flag.to_string());
                }
            }
        }
    }
    Ok(Settings {
        config,
        format,
        options,
        scene,
        backend,
        verify,
        flags,
        ignored,
        inactive,
    })
}

/// The working space of `colour-space`, or of `primaries` and `white`, with
/// the command line's refusals for the combinations it refuses.
fn colour_space(
    name: Option<&str>,
    primaries: Option<&str>,
    white: Option<&str>,
) -> Result<ColourSpace, String> {
    let numbers = |key: &str, v: &str, count: usize| -> Result<Vec<f64>, String> {
        let parsed: Option<Vec<f64>> = v
            .split(',')
            .map(|x| x.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        parsed.filter(|p| p.len() == count).ok_or_else(|| {
            let why = format!(
                "expected {}: {count} finite numbers separated by commas",
                value_name(key)
            );
            invalid(key, v, &why)
        })
    };
    match (name, primaries, white) {
        (Some(_), Some(_), _) => Err(format!(
            "the argument '--colour-space <{}>' cannot be used with '--primaries <{}>'",
            value_name("colour-space"),
            value_name("primaries")
        )),
        (_, None, Some(_)) => Err(format!(
            "the following required arguments were not provided: --primaries <{}>",
            value_name("primaries")
        )),
        (Some(v), None, None) => parse_colour_space(v).map_err(|e| invalid("colour-space", v, &e)),
        (None, Some(p), w) => {
            let p = numbers("primaries", p, 6)?;
            let white = match w {
                Some(w) => {
                    let w = numbers("white", w, 2)?;
                    [w[0], w[1]]
                }
                None => D65_XY,
            };
            Ok(ColourSpace::Custom(Primaries {
                rgb: [[p[0], p[1]], [p[2], p[3]], [p[4], p[5]]],
                white,
            }))
        }
        (None, None, _) => Ok(ColourSpace::default()),
    }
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
                        format!("the address has a malformed escape in '{}'", quoted(s))
                    })?;
                out.push(hex);
                i += 2;
            }
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8(out).map_err(|_| format!("the address is not UTF-8 in '{}'", quoted(s)))
}

/// The value name of a flag, as clap writes it in `'--flag <NAME>'`.
fn value_name(key: &str) -> &'static str {
    FLAGS
        .iter()
        .find(|f| f.0 == key)
        .and_then(|f| f.2)
        .unwrap_or(match key {
            "spread" => "PX",
            "medium" => "NAME",
            _ => "VALUE",
        })
}

/// clap's refusal of a value its parser rejected.
fn invalid(key: &str, value: &str, why: &str) -> String {
    format!(
        "invalid value '{}' for '--{key} <{}>': {why}",
        quoted(value),
        value_name(key)
    )
}

/// One of `all` by its command-line name, refused as clap refuses a value
/// outside its possible values.
fn named<T: Copy>(all: &[T], name: fn(T) -> &'static str, key: &str, v: &str) -> Result<T, String> {
    all.iter().copied().find(|&t| name(t) == v).ok_or_else(|| {
        let allowed: Vec<&str> = all.iter().map(|&t| name(t)).collect();
        format!(
            "invalid value '{}' for '--{key} <{}>' (allowed: {})",
            quoted(v),
            value_name(key),
            allowed.join(", ")
        )
    })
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
            quoted(v),
            allowed.join(", ")
        )
    })
}

/// A switch: present (with no value, `1` or `true`) or not (`0`, `false`).
fn switch(key: &str, value: Option<&str>) -> Result<bool, String> {
    match value {
        None | Some("0" | "false") => Ok(false),
        Some("" | "1" | "true") => Ok(true),
        Some(v) => Err(format!(
            "unexpected value '{}' for '--{key}' found; no more were expected",
            quoted(v)
        )),
    }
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
                quoted(v)
            )),
        },
    }
}

// ---- The page's contract (notes shared with the page, docs/playground.md):
// ignored keys, inactive keys, cut values and the controls' description.

/// Longest part of a value a message quotes, in characters, as the command line.
const QUOTED_CHARS: usize = 40;

/// `value` as a message quotes it: control characters escaped, cut short
/// when long (the command line's rule).
pub fn quoted(value: &str) -> String {
    let escaped: String = value.escape_debug().collect();
    if escaped.chars().count() <= QUOTED_CHARS {
        return escaped;
    }
    let head: String = escaped.chars().take(QUOTED_CHARS).collect();
    format!("{head}…")
}

/// The key of a flag or of the page, `samples` read as `n`.
fn known_key(key: &str) -> Option<&'static str> {
    let key = if key == "samples" { "n" } else { key };
    FLAGS
        .iter()
        .map(|f| f.0)
        .chain(PAGE_KEYS)
        .find(|&k| k == key)
}

/// The keys of `query` that are neither a flag nor a page key, in the order
/// they came, each once (an address that does not decode has none).
pub fn unknown_keys(query: &str) -> Vec<String> {
    let mut unknown: Vec<String> = Vec::new();
    for (key, _) in pairs(query).unwrap_or_default() {
        if known_key(&key).is_none() && !unknown.contains(&key) {
            unknown.push(key);
        }
    }
    unknown
}

/// The keys `method` does not read.
pub fn inactive_keys(method: Method) -> Vec<&'static str> {
    match method {
        Method::Spectral => vec!["mode", "min", "max", "no-correct"],
        Method::Diagonal => vec!["basis", "frames"],
    }
}

/// One control of the page, as [`controls_json`] describes it.
struct Control {
    key: &'static str,
    label: &'static str,
    kind: &'static str,
    default: Option<&'static str>,
    help: &'static str,
    methods: Option<&'static [&'static str]>,
    doc: &'static str,
    group: &'static str,
}

const fn control(
    key: &'static str,
    label: &'static str,
    kind: &'static str,
    default: Option<&'static str>,
    help: &'static str,
    doc: &'static str,
    group: &'static str,
) -> Control {
    Control {
        key,
        label,
        kind,
        default,
        help,
        methods: None,
        doc,
        group,
    }
}

const DIAGONAL: Option<&[&str]> = Some(&["diagonal"]);
const SPECTRAL: Option<&[&str]> = Some(&["spectral"]);

/// Every control, in `--help` order, then the scene's and the page's. The
/// observer's aliases `lut` and `analytic` are read from the address but
/// have no control of their own: `cmf` names every observer.
const CONTROLS: [Control; 26] = [
    control(
        "n",
        "N",
        "int",
        Some("4"),
        "Number of wavelength samples N, from 3 to 1024 (fraunhofer takes 3 or 4).",
        "cli.md#generation-flags",
        "constants",
    ),
    Control {
        methods: DIAGONAL,
        ..control(
            "mode",
            "mode",
            "choice",
            Some("fraunhofer"),
            "Sample placement: Fraunhofer lines, Gauss-Legendre over min..max, or evenly spaced.",
            "cli.md#choosing-a-mode",
            "constants",
        )
    },
    Control {
        methods: DIAGONAL,
        ..control(
            "min",
            "min (nm)",
            "number",
            Some("420"),
            "Shortest wavelength, nm (gaussian and linear).",
            "cli.md#choosing-a-mode",
            "constants",
        )
    },
    Control {
        methods: DIAGONAL,
        ..control(
            "max",
            "max (nm)",
            "number",
            Some("680"),
            "Longest wavelength, nm (gaussian and linear).",
            "cli.md#choosing-a-mode",
            "constants",
        )
    },
    control(
        "dispersion",
        "dispersion",
        "choice",
        Some("cauchy"),
        "IOR offset model: cauchy (n = A + B/λ², closest to real glass) or linear.",
        "cli.md#generation-flags",
        "constants",
    ),
    control(
        "cmf",
        "observer (cmf)",
        "choice",
        None,
        "Colour matching functions; the default follows the method (wyman for diagonal, cie1931 for spectral).",
        "cli.md#generation-flags",
        "constants",
    ),
    control(
        "method",
        "method",
        "choice",
        Some("diagonal"),
        "diagonal: the specification's matrices; spectral: bins over 380–780 nm that converge to a spectral render.",
        "spectral.md#the-spectral-method---method-spectral",
        "constants",
    ),
    control(
        "material",
        "material",
        "choice",
        None,
        "Offsets from a catalogued material's measured dispersion instead of the dispersion model.",
        "cli.md#reference-lines-and-materials",
        "constants",
    ),
    Control {
        methods: SPECTRAL,
        ..control(
            "basis",
            "basis",
            "choice",
            Some("mallett2019"),
            "Spectral upsampling basis of the spectral method.",
            "colour-spaces.md#the-matrices",
            "constants",
        )
    },
    control(
        "colour-space",
        "colour space",
        "choice",
        Some("srgb"),
        "The linear working space the matrices act on.",
        "colour-spaces.md#picking-the-flag",
        "constants",
    ),
    control(
        "primaries",
        "primaries",
        "text",
        None,
        "A custom working space instead: xr,yr,xg,yg,xb,yb (CIE 1931 xy).",
        "colour-spaces.md#picking-the-flag",
        "constants",
    ),
    control(
        "white",
        "white",
        "text",
        None,
        "The white point of the primaries, x,y (default D65, 0.3127,0.3290).",
        "colour-spaces.md#picking-the-flag",
        "constants",
    ),
    Control {
        methods: SPECTRAL,
        ..control(
            "frames",
            "frames",
            "int",
            Some("1"),
            "Per-frame sample sets M for temporal accumulation (1 to 1024; more than 1 needs spectral).",
            "spectral.md#temporal-sample-sets---frames-m",
            "constants",
        )
    },
    Control {
        methods: DIAGONAL,
        ..control(
            "no-correct",
            "no-correct",
            "switch",
            None,
            "Keep the raw weights instead of normalising Σ K_n to the identity.",
            "cli.md#generation-flags",
            "constants",
        )
    },
    control(
        "reference-line",
        "reference line",
        "choice",
        Some("D"),
        "Lines of the base IOR and Abbe number: D (sodium, the reference tool's) or d (helium, glTF's).",
        "cli.md#reference-lines-and-materials",
        "constants",
    ),
    control(
        "format",
        "format",
        "choice",
        Some("text"),
        "The code panel's output format.",
        "shaders.md#output-formats-and-shader-languages",
        "output",
    ),
    control(
        "debug",
        "debug",
        "switch",
        None,
        "Also print Σ W_n and Σ K_n before the constants.",
        "cli.md#output--o",
        "output",
    ),
    control(
        "snippet",
        "snippet",
        "switch",
        None,
        "Also write the helper functions beside the constants.",
        "shaders.md#helper-functions---snippet",
        "output",
    ),
    control(
        "background",
        "background",
        "choice",
        Some("glass"),
        "What the prism stands in front of: preview's glass scene or eval's strips.",
        "playground.md#the-scene",
        "scene",
    ),
    control(
        "spread",
        "F–C spread (px)",
        "number",
        Some("16"),
        "How far apart the F and C lines land inside the prism, pixels.",
        "playground.md#the-scene",
        "scene",
    ),
    control(
        "medium",
        "medium of the truth",
        "choice",
        None,
        "The material the truth refracts through (default: the material, else N-BK7).",
        "playground.md#the-scene",
        "scene",
    ),
    control(
        "ior",
        "base IOR",
        "number",
        None,
        "The base IOR the shader is given (default: the medium's at the reference line).",
        "playground.md#the-scene",
        "scene",
    ),
    control(
        "abbe",
        "Abbe number",
        "number",
        None,
        "The Abbe number the shader is given (default: the medium's).",
        "playground.md#the-scene",
        "scene",
    ),
    control(
        "gltf-dispersion",
        "or glTF dispersion",
        "number",
        None,
        "glTF KHR_materials_dispersion's 20/V instead of the Abbe number: the shader calls the glTF helper.",
        "playground.md#the-scene",
        "scene",
    ),
    control(
        "backend",
        "graphics",
        "choice",
        Some("auto"),
        "Which graphics interface draws the live render.",
        "playground.md#contract-links-and-automation",
        "page",
    ),
    control(
        "verify",
        "verify",
        "switch",
        None,
        "Check the GPU against the CPU model after each render.",
        "playground.md#contract-links-and-automation",
        "page",
    ),
];

/// The choices of a `choice` control.
fn choices_of(key: &str) -> Vec<&'static str> {
    use specgen::emit::Format;
    let catalogue = || {
        specgen::optics::materials::all()
            .iter()
            .map(|m| m.name)
            .collect()
    };
    match key {
        "mode" => Mode::ALL.iter().map(|v| v.name()).collect(),
        "dispersion" => DispersionModel::ALL.iter().map(|v| v.name()).collect(),
        "cmf" => Cmf::ALL.iter().map(|v| v.name()).collect(),
        "method" => Method::ALL.iter().map(|v| v.name()).collect(),
        "basis" => Basis::ALL.iter().map(|v| v.name()).collect(),
        "colour-space" => ColourSpace::NAMED.iter().map(|v| v.name()).collect(),
        "reference-line" => vec![ReferenceLine::SodiumD.name(), ReferenceLine::HeliumD.name()],
        "format" => Format::ALL.iter().map(|v| v.name()).collect(),
        "background" => Background::ALL.iter().map(|v| v.name()).collect(),
        "backend" => Backend::ALL.iter().map(|v| v.name()).collect(),
        "material" | "medium" => catalogue(),
        _ => Vec::new(),
    }
}

/// Every control the page shows, JSON (see `Playground::flags`).
pub fn controls_json() -> String {
    let list: Vec<serde_json::Value> = CONTROLS
        .iter()
        .map(|c| {
            let flag = FLAGS.iter().find(|f| f.0 == c.key).map(|f| f.1);
            let mut v = serde_json::json!({
                "key": c.key,
                "flag": flag,
                "label": c.label,
                "kind": c.kind,
                "default": c.default,
                "help": c.help,
                "methods": c.methods,
                "doc": c.doc,
                "group": c.group,
            });
            if c.kind == "choice" {
                v["choices"] = serde_json::Value::from(choices_of(c.key));
            }
            v
        })
        .collect();
    serde_json::Value::from(list).to_string()
}

// ---- End of the page's contract.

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
        assert_eq!(s.config.method, Method::Spectral);
        assert_eq!(
            s.config.cmf,
            Cmf::Cie1931,
            "the spectral method's default observer"
        );
        assert_eq!(s.config.material.map(|m| m.name), Some("N-BK7"));
        assert_eq!(s.config.frames, 4);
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
            parse("cmf=cie1964&lut").unwrap().config.cmf,
            Cmf::Cie1931Table5nm
        );
        assert_eq!(parse("lut&cmf=cie1964").unwrap().config.cmf, Cmf::Cie1964);
        assert_eq!(parse("lut&analytic").unwrap().config.cmf, Cmf::Wyman);
        assert_eq!(parse("analytic&lut=0").unwrap().config.cmf, Cmf::Wyman);
        let s = parse("lut&cmf=cie1964&lut").unwrap();
        assert_eq!(s.config.cmf, Cmf::Cie1931Table5nm);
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
            parse("frames=0").unwrap_err(),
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
    }

    #[test]
    fn unknown_keys_are_listed_once_and_otherwise_ignored() {
        let s = parse("fbclid=abc&n=8&utm_source=x&fbclid=def").unwrap();
        assert_eq!(s.ignored, ["fbclid", "utm_source"]);
        assert_eq!(s.config.samples, 8);
        assert_eq!(s.command_line(), "specgen --n 8");
        assert!(parse("n=8").unwrap().ignored.is_empty());
    }

    #[test]
    fn echoed_values_are_cut_as_the_command_line_cuts_them() {
        let long = "9".repeat(100_000);
        let e = parse(&format!("n={long}")).unwrap_err();
        assert_eq!(
            e,
            format!(
                "invalid value '{}…' for '--n <INT>': expected an integer from 3 to 1024",
                "9".repeat(40)
            )
        );
        let e = parse("method=a%0Ab").unwrap_err();
        assert!(e.starts_with("invalid value 'a\\nb' for '--method"), "{e}");
    }

    #[test]
    fn what_a_method_does_not_read_stays_off_the_command_line() {
        let s = parse("method=spectral&mode=gaussian&min=400&max=700&no-correct").unwrap();
        assert_eq!(s.inactive, ["mode", "min", "max", "no-correct"]);
        assert_eq!(s.command_line(), "specgen --method spectral");
        assert_eq!(s.config, parse("method=spectral").unwrap().config);
        let d = parse("basis=fitted&frames=1").unwrap();
        assert_eq!(d.inactive, ["basis", "frames"]);
        assert_eq!(d.command_line(), "specgen");
        assert_eq!(d.config, Config::default());
    }

    #[test]
    fn colour_spaces_read_as_the_command_line() {
        let s = parse("colour-space=display-p3").unwrap();
        assert_eq!(s.config.colour_space, ColourSpace::DisplayP3);
        assert_eq!(s.command_line(), "specgen --colour-space display-p3");
        let c = parse("primaries=0.64,0.33,0.3,0.6,0.15,0.06&white=0.3127,0.329").unwrap();
        assert!(matches!(c.config.colour_space, ColourSpace::Custom(_)));
        assert_eq!(
            parse("colour-space=srgb&primaries=0.64,0.33,0.3,0.6,0.15,0.06").unwrap_err(),
            "the argument '--colour-space <NAME>' cannot be used with '--primaries <xr,yr,xg,yg,xb,yb>'"
        );
        assert!(parse("white=0.3,0.3").is_err());
        assert!(
            parse("primaries=1,2,3")
                .unwrap_err()
                .contains("6 finite numbers")
        );
        assert!(
            parse("colour-space=cmyk").unwrap_err().starts_with(
                "invalid value 'cmyk' for '--colour-space <NAME>': unknown colour space"
            )
        );
    }

    #[test]
    fn every_control_is_described() {
        let v: serde_json::Value = serde_json::from_str(&controls_json()).unwrap();
        let list = v.as_array().unwrap();
        assert_eq!(list.len(), CONTROLS.len());
        for c in list {
            let key = c["key"].as_str().unwrap();
            if c["kind"] == "choice" {
                let choices = c["choices"].as_array().unwrap();
                assert!(!choices.is_empty(), "{key}");
                if let Some(d) = c["default"].as_str() {
                    assert!(choices.iter().any(|x| x == d), "{key}: default {d}");
                }
            }
            let is_flag = FLAGS.iter().any(|f| f.0 == key);
            assert_eq!(c["flag"].is_null(), !is_flag, "{key}");
            assert!(is_flag || PAGE_KEYS.contains(&key), "{key}");
            // The default is what the address leaves out: it parses to the defaults.
            if let Some(d) = c["default"].as_str() {
                assert_eq!(
                    parse(&format!("{key}={d}")).unwrap().config,
                    Config::default(),
                    "{key}"
                );
            }
        }
    }

    #[test]
    fn values_are_decoded_and_quoted_back() {
        let s = parse("material=fused%20quartz&medium=water&min=400.5").unwrap();
        assert_eq!(s.config.material.map(|m| m.name), Some("fused-silica"));
        assert_eq!(s.scene.medium, "water");
        assert_eq!(s.config.min_nm, 400.5);
        assert_eq!(shell_quote("fused quartz"), "'fused quartz'");
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
        assert!(parse("n=%zz").is_err());
    }
}
