//! How the `specgen` command line names and parses each setting.
//!
//! Library errors describe what is wrong with a [`Config`](crate::Config); a front
//! end that takes command-line flags (the binary, the web playground, whose URL
//! query uses the same names) points at the flag at fault with [`describe`], and
//! reads flag values with the `parse_*` functions, so a refused setting reads
//! the same wherever it is shown.

use crate::colour::working_space::ColourSpace;
use crate::config::{MAX_FRAMES, MAX_SAMPLES, MAX_WAVELENGTH_NM, MIN_SAMPLES, MIN_WAVELENGTH_NM};
use crate::error::{Error, Setting};
use crate::optics::materials::{self, Material};

/// The long flag that sets `setting`.
pub fn flag(setting: Setting) -> &'static str {
    match setting {
        Setting::Samples => "--n",
        Setting::Mode => "--mode",
        Setting::Min => "--min",
        Setting::Max => "--max",
        Setting::Cmf => "--cmf",
        Setting::Material => "--material",
        Setting::Frames => "--frames",
        Setting::ColourSpace => "--colour-space",
        Setting::Primaries => "--primaries",
        Setting::White => "--white",
    }
}

/// `e` as one line naming the flags at fault and, where a flag is the way out,
/// which one.
pub fn describe(e: &Error) -> String {
    let flags = match e {
        Error::EmptyRange { .. } | Error::NoResponse { .. } | Error::NotFinite { .. } => {
            "--min/--max".to_string()
        }
        Error::MaterialRange { material, .. } => format!("--min/--max for --material {material}"),
        Error::RangeOutsideTable { table, .. } => format!("--min/--max for --cmf {table}"),
        Error::FraunhoferCount { .. } => "--n for --mode fraunhofer".to_string(),
        _ => flag(e.setting()).to_string(),
    };
    let hint: &str = match e {
        Error::UnknownMaterial { .. } => " (see --list-materials)",
        Error::NoResponse { .. } => " (--no-correct)",
        Error::FramesNeedSpectral { .. } => " (--method spectral)",
        Error::UnknownColourSpace { .. } => &space_names(),
        Error::InvalidPrimaries {
            setting: Setting::White,
            ..
        } => " (x,y inside the primaries' triangle, e.g. 0.3127,0.3290 for D65)",
        Error::InvalidPrimaries { .. } => {
            " (xr,yr,xg,yg,xb,yb: six finite numbers, three non-collinear points)"
        }
        _ => "",
    };
    format!("invalid {flags}: {e}{hint}")
}

/// ` (allowed: …)` listing every name `--colour-space` takes.
fn space_names() -> String {
    let names: Vec<&str> = ColourSpace::NAMED
        .iter()
        .map(|s| s.name())
        .chain(ColourSpace::ALIASES.iter().map(|a| a.0))
        .collect();
    format!(
        " (allowed: {}; or --primaries for others)",
        names.join(", ")
    )
}

// The value parsers of the command line, with its wording: `Err` is what
// follows "invalid value 'V' for 'FLAG': ".

/// `--n`: an integer from [`MIN_SAMPLES`] to [`MAX_SAMPLES`].
pub fn parse_count(s: &str) -> Result<usize, String> {
    let allowed = format!("expected an integer from {MIN_SAMPLES} to {MAX_SAMPLES}");
    match s.parse::<i64>() {
        Ok(n) if (MIN_SAMPLES as i64..=MAX_SAMPLES as i64).contains(&n) => Ok(n as usize),
        _ => Err(allowed),
    }
}

/// `--frames`: an integer from 1 to [`MAX_FRAMES`].
pub fn parse_frames(s: &str) -> Result<usize, String> {
    match s.parse::<i64>() {
        Ok(m) if (1..=MAX_FRAMES as i64).contains(&m) => Ok(m as usize),
        _ => Err(format!("expected an integer from 1 to {MAX_FRAMES}")),
    }
}

/// `--material`, `--medium`: a catalogued material, by name or alias.
pub fn parse_material(s: &str) -> Result<&'static Material, String> {
    match materials::lookup(s) {
        Some(m) => Ok(m),
        None => {
            let names: Vec<&str> = materials::all().iter().map(|m| m.name).collect();
            Err(format!("unknown material (allowed: {})", names.join(", ")))
        }
    }
}

/// `--min`, `--max`: nanometres from [`MIN_WAVELENGTH_NM`] to [`MAX_WAVELENGTH_NM`].
pub fn parse_wavelength(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (MIN_WAVELENGTH_NM..=MAX_WAVELENGTH_NM).contains(&v) => Ok(v),
        _ => Err(format!(
            "expected a number of nanometres from {MIN_WAVELENGTH_NM} to {MAX_WAVELENGTH_NM}"
        )),
    }
}

/// `--colour-space`: a named working space or an alias.
pub fn parse_colour_space(s: &str) -> Result<ColourSpace, String> {
    ColourSpace::from_name(s).map_err(|_| format!("unknown colour space{}", space_names()))
}

/// `--spread`: pixels from 0 to the preview's largest spread.
#[cfg(feature = "judge")]
pub fn parse_spread(s: &str) -> Result<f64, String> {
    use crate::judge::preview::MAX_SPREAD_PX;
    match s.parse::<f64>() {
        Ok(v) if (0.0..=MAX_SPREAD_PX).contains(&v) => Ok(v),
        _ => Err(format!(
            "expected a number of pixels from 0 to {MAX_SPREAD_PX}"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_flag_and_the_way_out() {
        let e = Error::UnknownMaterial {
            name: "glas".into(),
        };
        assert_eq!(
            describe(&e),
            "invalid --material: unknown material 'glas' (see --list-materials)"
        );
        let e = Error::FraunhoferCount { got: 5 };
        assert_eq!(
            describe(&e),
            "invalid --n for --mode fraunhofer: the Fraunhofer lines come in sets of 3 (F, D, C) or 4 (F, e, D, C), got 5"
        );
        let e = Error::FramesNeedSpectral { frames: 4 };
        assert!(describe(&e).starts_with("invalid --frames: 4 frames need the spectral method"));
        assert!(describe(&e).ends_with(" (--method spectral)"));
    }
}
