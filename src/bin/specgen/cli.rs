//! Command-line flags: every flag is declared and documented here, once.

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{
    ArgMatches, Args, CommandFactory, FromArgMatches, Parser, Subcommand, parser::ValueSource,
};
use specgen::colour::basis::Basis;
use specgen::colour::working_space::{ColourSpace, D65_XY, Primaries};
use specgen::emit::Format;
use specgen::flags::{
    parse_colour_space, parse_count, parse_frames, parse_material, parse_spread, parse_wavelength,
};
use specgen::judge::eval::SceneSet;
use specgen::{Cmf, Config, DispersionModel, Material, Method, Mode, ReferenceLine};
use std::path::PathBuf;

/// The section `--mode`'s help points at, in every command's `--help`.
macro_rules! choosing_a_mode {
    () => {
        "\
Choosing a mode:
  fraunhofer  (default) F, e, D, C lines (n = 4) or F, D, C (n = 3), unit weights.
              A wide, reliable colour spread: the strongest visible 'rainbow' for
              artistic control. --min/--max do not apply.
  gaussian    Gauss-Legendre quadrature over --min..--max: the most accurate
              integration of smooth spectra, so colours stay right when the
              dispersion is subtle. Any n from 3.
  linear      Evenly spaced samples from --min to --max, both ends included.

Wavelengths (--min, --max) are accepted from 1 to 100000 nm; a material's formula
only over its published range joined with 380-780 nm (see --list-materials -f json).
"
    };
}

/// After the flags of `specgen eval`, `plot` and `preview`.
const SUBCOMMAND_LONG_HELP: &str = concat!(
    choosing_a_mode!(),
    "
Errors exit with status 2 and one line on stderr; nothing is written to stdout
or to --output."
);

const AFTER_LONG_HELP: &str = concat!(
    choosing_a_mode!(),
    "
The shader consumes the output as:
  ior_n  = ior + ((ior - 1) / V) * offsets[n]      (glTF: (ior - 1) * dispersion / 20)
  colour = max(K0 * s0 + K1 * s1 + ... , 0)         s_n: background through ior_n

Errors exit with status 2 and one line on stderr; nothing is written to stdout
or to --output."
);

/// Generates the per-wavelength matrices K_n and IOR offsets a real-time shader
/// needs to render dispersion in an RGB pipeline.
#[derive(Debug, Parser)]
#[command(name = "specgen", version, after_long_help = AFTER_LONG_HELP, args_override_self = true,
          args_conflicts_with_subcommands = true, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,

    #[command(flatten)]
    pub generation: GenerationArgs,

    /// List the catalogued materials (for --material) with their n_d, V_d and
    /// sources, then exit.
    #[arg(long)]
    pub list_materials: bool,

    /// Output format: text (rows, human-readable), glsl or cpp (constants to paste,
    /// matrices listed by columns as GLSL's mat3 constructor takes them), json (every
    /// setting and full-precision numbers, for tools), wgsl, hlsl (matrices by rows,
    /// apply with mul(K[n], s)), msl (Metal) or rust (K[n][row][column]): f32
    /// constants to paste, with the sample wavelengths and usage in comments.
    #[arg(short = 'f', long, value_name = "FORMAT", default_value = "text",
          value_parser = named(&Format::ALL, Format::name))]
    pub format: Format,

    /// Write the output to FILE instead of standard output (atomically: the file is
    /// replaced only once everything succeeded).
    #[arg(short = 'o', long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    /// Also print Σ W_n and Σ K_n before the constants (as comments in glsl/cpp;
    /// json always carries both).
    #[arg(short = 'd', long)]
    pub debug: bool,

    /// Also write helper functions beside the constants (glsl, wgsl, hlsl, msl,
    /// rust, cpp): the IOR of sample n from a base IOR and an Abbe number or glTF's
    /// dispersion, and the combination of the N fetched samples, clamped at 0.
    #[arg(long)]
    pub snippet: bool,
}

/// The flags that determine the numbers.
#[derive(Debug, Args)]
pub struct GenerationArgs {
    /// Number of wavelength samples N (an integer from 3 to 1024; fraunhofer takes 3 or 4).
    #[arg(short = 'n', long = "n", visible_alias = "samples", value_name = "INT",
          default_value_t = 4, allow_hyphen_values = true, value_parser = parse_count)]
    pub n: usize,

    /// Sample placement: fraunhofer, gaussian or linear (see "Choosing a mode" in --help).
    #[arg(short = 'm', long, value_name = "MODE", default_value = "fraunhofer",
          value_parser = named(&Mode::ALL, Mode::name))]
    pub mode: Mode,

    /// Shortest wavelength in nm (gaussian and linear).
    #[arg(short = 's', long, value_name = "NM", default_value_t = 420.0,
          allow_hyphen_values = true, value_parser = parse_wavelength)]
    pub min: f64,

    /// Longest wavelength in nm (gaussian and linear).
    #[arg(short = 'e', long, value_name = "NM", default_value_t = 680.0,
          allow_hyphen_values = true, value_parser = parse_wavelength)]
    pub max: f64,

    /// IOR offset model: cauchy (n = A + B/λ², closest to real glass) or linear
    /// (n = A + Bλ).
    #[arg(short = 'p', long, value_name = "MODEL", default_value = "cauchy",
          value_parser = named(&DispersionModel::ALL, DispersionModel::name))]
    pub dispersion: DispersionModel,

    /// Colour matching functions: wyman (the analytic fit of CIE 1931; the default
    /// for --method diagonal, as the reference tool), cie1931-5nm (the CIE 1931 2°
    /// table at 5 nm, 380-780 nm), or the CIE's 1 nm tables cie1931 (the default for
    /// --method spectral: sRGB and the evaluation are defined on it), cie1964 (10°),
    /// cie2015-2 and cie2015-10 (CIE 170-2 cone-fundamental observers).
    #[arg(long, value_name = "NAME", value_parser = named(&Cmf::ALL, Cmf::name))]
    pub cmf: Option<Cmf>,

    /// Same as --cmf cie1931-5nm: the tabulated CIE 1931 observer (range must lie
    /// within 380-780 nm).
    #[arg(short = 'l', long)]
    pub lut: bool,

    /// Same as --cmf wyman: the analytic fit (default). The last of --lut, --analytic
    /// and --cmf wins.
    #[arg(short = 'a', long)]
    pub analytic: bool,

    /// How the matrices are built: diagonal (the specification's, as the reference
    /// tool does) or spectral (bins that partition 380-780 nm, each integrating the
    /// observer's response to an sRGB-upsampled spectrum: converges to a spectral
    /// render as N grows; places its own samples, so --mode, --min and --max do
    /// not apply).
    #[arg(long, value_name = "METHOD", default_value = "diagonal",
          value_parser = named(&Method::ALL, Method::name))]
    pub method: Method,

    /// Take the offsets from a catalogued material's measured dispersion instead of
    /// --dispersion (case-insensitive; see --list-materials).
    #[arg(long, value_name = "NAME", value_parser = parse_material)]
    pub material: Option<&'static Material>,

    /// Spectral-upsampling basis of --method spectral: mallett2019 (Mallett &
    /// Yuksel 2019, smooth and within [0, 1]; built for sRGB and converted into
    /// other spaces), fitted (least squares on the training reflectances; about
    /// as accurate, less physical) or gamut (three smooth bands fitted to the
    /// working space's primaries). Default: the most accurate in the space
    /// (see docs/colour-spaces.md).
    #[arg(long, value_name = "BASIS", value_parser = named(&Basis::ALL, Basis::name))]
    pub basis: Option<Basis>,

    /// The linear working colour space the matrices act on: srgb (alias rec709;
    /// the default), display-p3 (alias p3-d65), rec2020, acescg (alias ap1) or
    /// aces2065-1. The ACES spaces take D65 content through a Bradford
    /// adaptation. See docs/colour-spaces.md for which engine renders in which.
    #[arg(long, value_name = "NAME", conflicts_with = "primaries", value_parser = parse_colour_space)]
    pub colour_space: Option<ColourSpace>,

    /// A custom working space instead of --colour-space: the red, green and blue
    /// primaries as CIE 1931 xy chromaticities, xr,yr,xg,yg,xb,yb.
    #[arg(long, value_name = "xr,yr,xg,yg,xb,yb", allow_hyphen_values = true,
          value_parser = parse_primaries)]
    pub primaries: Option<[[f64; 2]; 3]>,

    /// The white point of --primaries, x,y (default D65, 0.3127,0.3290); a white
    /// other than D65 takes D65 content through a Bradford adaptation.
    #[arg(long, value_name = "x,y", requires = "primaries", allow_hyphen_values = true,
          value_parser = parse_white)]
    pub white: Option<[f64; 2]>,

    /// Number of per-frame sample sets M for temporal accumulation (1 to 1024; more
    /// than 1 needs --method spectral). Index the arrays with frame % M.
    #[arg(long, value_name = "M", default_value_t = 1, allow_hyphen_values = true,
          value_parser = parse_frames)]
    pub frames: usize,

    /// Keep the raw weights instead of normalising Σ K_n to the identity.
    #[arg(short = 'c', long = "no-correct")]
    pub no_correct: bool,

    /// Reference lines for the base IOR and Abbe number: D (sodium 589.3 nm with F
    /// 486.1, C 656.3; the reference tool's) or d (helium 587.56 nm with F 486.13,
    /// C 656.27; glTF KHR_materials_dispersion's).
    #[arg(long, value_name = "LINE", default_value = "D",
          value_parser = named(&[ReferenceLine::SodiumD, ReferenceLine::HeliumD], ReferenceLine::name))]
    pub reference_line: ReferenceLine,
}

/// How `eval` writes its report.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReportFormat {
    /// A table for people.
    Text,
    /// One JSON object with the configuration and every figure.
    Json,
}

impl ReportFormat {
    /// Every report format, in the order `--help` lists them.
    pub const ALL: [ReportFormat; 2] = [ReportFormat::Text, ReportFormat::Json];

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ReportFormat::Text => "text",
            ReportFormat::Json => "json",
        }
    }
}

impl GenerationArgs {
    /// The library configuration these flags describe. `matches` tells which of
    /// the observer flags came last.
    pub fn config(&self, matches: &ArgMatches) -> Result<Config, specgen::Error> {
        let space = self.colour_space()?;
        Ok(Config {
            samples: self.n,
            mode: self.mode,
            min_nm: self.min,
            max_nm: self.max,
            dispersion: self.dispersion,
            cmf: self.chosen_cmf(matches),
            correct: !self.no_correct,
            reference_line: self.reference_line,
            method: self.method,
            material: self.material,
            frames: self.frames,
            basis: self.basis.unwrap_or(Basis::default_for(&space)),
            colour_space: space,
        })
    }

    /// The working space of --colour-space or --primaries/--white (validated).
    pub fn colour_space(&self) -> Result<ColourSpace, specgen::Error> {
        let space = match self.primaries {
            Some(rgb) => ColourSpace::Custom(Primaries {
                rgb,
                white: self.white.unwrap_or(D65_XY),
            }),
            None => self.colour_space.unwrap_or_default(),
        };
        space.validate()?;
        Ok(space)
    }

    fn chosen_cmf(&self, matches: &ArgMatches) -> Cmf {
        let last = |id: &str| {
            if matches.value_source(id) == Some(ValueSource::CommandLine) {
                matches.indices_of(id).and_then(|i| i.max())
            } else {
                None
            }
        };
        let candidates = [
            (last("lut"), Cmf::Cie1931Table5nm),
            (last("analytic"), Cmf::Wyman),
            (last("cmf"), self.cmf.unwrap_or(Cmf::Wyman)),
        ];
        candidates
            .iter()
            .filter_map(|(index, cmf)| index.map(|i| (i, *cmf)))
            .max_by_key(|(i, _)| *i)
            .map_or(self.method.default_cmf(), |(_, cmf)| cmf)
    }
}

/// A parser accepting exactly the names of `all`.
fn named<T>(all: &'static [T], name: fn(T) -> &'static str) -> impl TypedValueParser<Value = T>
where
    T: Copy + Send + Sync + 'static,
{
    PossibleValuesParser::new(all.iter().map(|&v| name(v))).map(move |s| {
        *all.iter()
            .find(|&&v| name(v) == s)
            .expect("the parser admitted only known names")
    })
}

/// `count` comma-separated finite numbers.
fn parse_numbers(s: &str, count: usize, what: &str) -> Result<Vec<f64>, String> {
    let values: Option<Vec<f64>> = s
        .split(',')
        .map(|v| v.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect();
    match values {
        Some(v) if v.len() == count => Ok(v),
        _ => Err(format!(
            "expected {what}: {count} finite numbers separated by commas"
        )),
    }
}

fn parse_primaries(s: &str) -> Result<[[f64; 2]; 3], String> {
    let v = parse_numbers(s, 6, "xr,yr,xg,yg,xb,yb")?;
    Ok([[v[0], v[1]], [v[2], v[3]], [v[4], v[5]]])
}

fn parse_white(s: &str) -> Result<[f64; 2], String> {
    let v = parse_numbers(s, 2, "x,y")?;
    Ok([v[0], v[1]])
}

fn parse_patch(s: &str) -> Result<usize, String> {
    match s.parse::<i64>() {
        Ok(v) if (4..=4096).contains(&v) => Ok(v as usize),
        _ => Err("expected an integer from 4 to 4096".to_string()),
    }
}

fn parse_phase(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.0..1.0).contains(&v) => Ok(v),
        _ => Err("expected a fraction of a pixel from 0 up to (not including) 1".to_string()),
    }
}

/// Subcommands; without one, specgen prints the constants.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Score a configuration against a dense spectral render of measured
    /// reflectance spectra seen through glass (mean, p99 and max CIEDE2000 at F-C
    /// spreads of 2, 8 and 32 px), beside the diagonal method's best mode at the
    /// same N.
    Eval(EvalArgs),
    /// Draw one figure of a configuration: the matching functions (and the
    /// spectral method's upsampling basis), the sample wavelengths with their bins
    /// or weights, the IOR offsets against wavelength and every K_n as a 3x3
    /// heat-map.
    Plot(PlotArgs),
    /// Render a dispersive scene through glass three ways: the dense spectral
    /// truth (1 nm), this configuration's N-sample approximation and their
    /// per-pixel CIEDE2000, with its mean in the caption and on standard output.
    Preview(PreviewArgs),
}

/// Flags of `specgen eval`.
#[derive(Debug, Args)]
#[command(args_override_self = true, after_long_help = SUBCOMMAND_LONG_HELP)]
pub struct EvalArgs {
    #[command(flatten)]
    pub generation: GenerationArgs,

    /// Report format: text (a table) or json.
    #[arg(short = 'f', long, value_name = "FORMAT", default_value = "text",
          value_parser = named(&ReportFormat::ALL, ReportFormat::name))]
    pub format: ReportFormat,

    /// The medium the scene is seen through (a catalogued material).
    #[arg(long, value_name = "NAME", default_value = "N-BK7", value_parser = parse_material)]
    pub medium: &'static Material,

    /// Which spectra the scene shows: judging (Ohta's ColorChecker and Luo's
    /// memory colours, held out from fitting), training (CIE 224 CES and
    /// CIE 13.3 TCS, what the spectral method's placement was fitted on) or
    /// wide-gamut (Gaussian LEDs and laser lines clipped into Rec.2020, mostly
    /// outside sRGB; held out from fitting).
    #[arg(long, value_name = "SET", default_value = "judging",
          value_parser = named(&SceneSet::ALL, SceneSet::name))]
    pub scene: SceneSet,

    /// Width of each patch of the scene in pixels (4 to 4096).
    #[arg(long, value_name = "PX", default_value_t = specgen::judge::eval::DEFAULT_PATCH_PX,
          allow_hyphen_values = true, value_parser = parse_patch)]
    pub patch: usize,

    /// Where in each pixel the scene is sampled, a fraction from 0 up to (not
    /// including) 1 (0.5: the pixel centre, as the benchmark defines it); other values show how much a score
    /// owes to where edges fall between pixel centres.
    #[arg(long, value_name = "FRACTION", default_value_t = 0.5, allow_hyphen_values = true,
          value_parser = parse_phase)]
    pub phase: f64,

    /// Write the report to FILE instead of standard output.
    #[arg(short = 'o', long, value_name = "FILE")]
    pub output: Option<std::path::PathBuf>,
}

/// Flags of `specgen plot`.
#[derive(Debug, Args)]
#[command(args_override_self = true, after_long_help = SUBCOMMAND_LONG_HELP)]
pub struct PlotArgs {
    #[command(flatten)]
    pub generation: GenerationArgs,

    /// Write the figure to FILE, a .png or .svg (atomically; required).
    #[arg(short = 'o', long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    /// Figure size in pixels, WIDTHxHEIGHT (each 64 to 8192).
    #[arg(long, value_name = "WxH", default_value = "1600x1200", allow_hyphen_values = true,
          value_parser = parse_plot_size)]
    pub size: (usize, usize),
}

/// Flags of `specgen preview`.
#[derive(Debug, Args)]
#[command(args_override_self = true, after_long_help = SUBCOMMAND_LONG_HELP)]
pub struct PreviewArgs {
    #[command(flatten)]
    pub generation: GenerationArgs,

    /// Write the picture to FILE, a .png (atomically; required).
    #[arg(short = 'o', long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    /// F-C spread in pixels, 0 to 4096: how far apart the F and C lines land. The
    /// glass scene grows it from 0 at the left edge to this at the right; the eval
    /// scene uses it throughout.
    #[arg(long, value_name = "PX", default_value_t = specgen::judge::preview::DEFAULT_SPREAD_PX,
          allow_hyphen_values = true, value_parser = parse_spread)]
    pub spread: f64,

    /// Size of each panel in pixels, WIDTHxHEIGHT (each 16 to 8192; default
    /// 1920x1080). The eval scene is one pixel per column of its strip, so it
    /// takes only the height (default 64).
    #[arg(long, value_name = "WxH", allow_hyphen_values = true, value_parser = parse_size)]
    pub size: Option<(usize, usize)>,

    /// What the scene shows: glass (measured reflectances, white bars on black
    /// and a checkerboard) or eval (exactly the strip specgen eval scores).
    #[arg(long, value_name = "NAME", default_value = "glass",
          value_parser = named(&specgen::judge::preview::SceneKind::ALL, specgen::judge::preview::SceneKind::name))]
    pub scene: specgen::judge::preview::SceneKind,

    /// The medium the scene is seen through (a catalogued material).
    #[arg(long, value_name = "NAME", default_value = "N-BK7", value_parser = parse_material)]
    pub medium: &'static Material,

    /// Also render a second configuration, given as generation flags in one
    /// argument (e.g. --compare '-n 8 --method spectral'), with its own ΔE panel.
    #[arg(long, value_name = "FLAGS", allow_hyphen_values = true)]
    pub compare: Option<String>,
}

/// The generation flags of `specgen preview --compare`, parsed on their own.
#[derive(Debug, Parser)]
#[command(
    name = "--compare",
    no_binary_name = true,
    args_override_self = true,
    disable_help_flag = true,
    disable_version_flag = true
)]
pub struct CompareArgs {
    #[command(flatten)]
    pub generation: GenerationArgs,
}

fn parse_size(s: &str) -> Result<(usize, usize), String> {
    use specgen::judge::preview::{MAX_SIDE, MIN_SIDE};
    parse_sides(s, MIN_SIDE, MAX_SIDE)
}

fn parse_plot_size(s: &str) -> Result<(usize, usize), String> {
    use specgen::judge::plot::{MAX_SIDE, MIN_SIDE};
    parse_sides(s, MIN_SIDE as usize, MAX_SIDE as usize)
}

fn parse_sides(s: &str, min: usize, max: usize) -> Result<(usize, usize), String> {
    let side = |v: &str| v.parse::<usize>().ok().filter(|v| (min..=max).contains(v));
    s.split_once(['x', 'X'])
        .and_then(|(w, h)| Some((side(w)?, side(h)?)))
        .ok_or_else(|| format!("expected WIDTHxHEIGHT, each an integer from {min} to {max}"))
}

/// The configuration `--compare FLAGS` describes.
pub fn compare_config(flags: &str) -> Result<specgen::Config, String> {
    let words =
        split_words(flags).ok_or_else(|| "invalid --compare: a quote is not closed".to_string())?;
    let matches = CompareArgs::command()
        .try_get_matches_from(words)
        .map_err(|e| format!("invalid --compare: {}", super::message::one_line(&e)))?;
    let args = CompareArgs::from_arg_matches(&matches)
        .map_err(|e| format!("invalid --compare: {}", super::message::one_line(&e)))?;
    args.generation
        .config(&matches)
        .map_err(|e| super::message::describe(&e))
}

/// Words separated by white space, with '…' and "…" quoting (for material
/// names such as 'fused quartz'); `None` when a quote is left open.
pub fn split_words(s: &str) -> Option<Vec<String>> {
    let mut words = Vec::new();
    let mut word: Option<String> = None;
    let mut quote: Option<char> = None;
    for c in s.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.get_or_insert_with(String::new).push(c),
            (None, '\'' | '"') => {
                quote = Some(c);
                word.get_or_insert_with(String::new);
            }
            (None, c) if c.is_whitespace() => words.extend(word.take()),
            (None, c) => word.get_or_insert_with(String::new).push(c),
        }
    }
    if quote.is_some() {
        return None;
    }
    words.extend(word);
    Some(words)
}

#[cfg(test)]
mod tests {
    use super::split_words;

    #[test]
    fn words_split_on_space_and_keep_quoted_names() {
        assert_eq!(
            split_words(" -n 8  --material 'fused quartz' --x \"\"").unwrap(),
            ["-n", "8", "--material", "fused quartz", "--x", ""]
        );
        assert_eq!(split_words("-n 'open"), None);
        assert!(split_words("   ").unwrap().is_empty());
    }
}
