//! The page's address: settings in the query, named as the command line's long
//! flags without their dashes (`?n=8&method=spectral&format=wgsl&snippet`).
//!
//! A value the command line would refuse is refused here with the line
//! `specgen` prints after `specgen: `; a library error is described by the same
//! function the command line uses. The scene's own settings (`background`,
//! `spread`, `medium`, `ior`, `abbe`, `gltf-dispersion`) and the page's
//! (`backend`, `verify`) are read here too.

use specgen::emit::{EmitOptions, Format};
use specgen::flags::{parse_count, parse_frames, parse_material, parse_spread, parse_wavelength};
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
const FLAGS: [(&str, &str, Option<&str>); 17] = [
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
    for (key, value) in &pairs {
        let key = match key.as_str() {
            "samples" => "n",
            k => k,
        };
        let known = FLAGS
            .iter()
            .map(|f| f.0)
            .chain(PAGE_KEYS)
            .find(|&k| k == key)
            .ok_or_else(|| format!("unknown setting '{key}' in the address"))?;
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
    if let Some(v) = get("basis") {
        config.basis = named(&Basis::ALL, Basis::name, "basis", v)?;
    }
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

    let mut flags = Vec::new();
    for (key, flag, value_name) in FLAGS {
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
    })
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
                    .ok_or_else(|| format!("the address has a malformed escape in '{s}'"))?;
                out.push(hex);
                i += 2;
            }
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8(out).map_err(|_| format!("the address is not UTF-8 in '{s}'"))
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
        "invalid value '{value}' for '--{key} <{}>': {why}",
        value_name(key)
    )
}

/// One of `all` by its command-line name, refused as clap refuses a value
/// outside its possible values.
fn named<T: Copy>(all: &[T], name: fn(T) -> &'static str, key: &str, v: &str) -> Result<T, String> {
    all.iter().copied().find(|&t| name(t) == v).ok_or_else(|| {
        let allowed: Vec<&str> = all.iter().map(|&t| name(t)).collect();
        format!(
            "invalid value '{v}' for '--{key} <{}>' (allowed: {})",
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
            "invalid value '{v}' for {key} (allowed: {})",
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
            "unexpected value '{v}' for '--{key}' found; no more were expected"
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
            _ => Err(format!("invalid value '{v}' for {key}: expected {allowed}")),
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
            parse("bogus=1").unwrap_err(),
            "unknown setting 'bogus' in the address"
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
