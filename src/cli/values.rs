//! The value parsers of the command line, with its wording: `Err` is what
//! follows "invalid value 'V' for 'FLAG': ". Each flag's [`Value`] says how
//! its value is read and which field of [`Args`] it writes; the typed
//! functions below turn a value into what that field holds. Nothing here needs clap: the options parser
//! ([`super::pairs`]) and the command line's (`command.rs`) both read them.

use super::args::Args;
use crate::Choice;
use crate::colour::working_space::ColourSpace;
use crate::config::{MAX_FRAMES, MAX_SAMPLES, MAX_WAVELENGTH_NM, MIN_SAMPLES, MIN_WAVELENGTH_NM};
use crate::optics::materials::Material;
use std::ffi::OsStr;
use std::path::PathBuf;

/// How a flag is read, and the typed field of [`Args`] it writes.
#[derive(Debug, Clone, Copy)]
pub(super) enum Value {
    /// No value: what it sets when given.
    Switch(fn(&mut Args)),
    /// Exactly one of these names; a refusal lists them. `set` writes the
    /// one given (one it admitted).
    Names {
        names: fn() -> Vec<&'static str>,
        set: fn(&mut Args, &str),
    },
    /// Whatever `set` admits, which it writes; its `Err` is the refusal's
    /// reason. `names` (aliases and any case aside) are what a control
    /// offers; `--help` leaves them to the flag's text (the catalogue is long;
    /// `--list-materials` prints it).
    Checked {
        set: fn(&mut Args, &str) -> Result<(), String>,
        names: Option<fn() -> Vec<&'static str>>,
    },
    /// A path to write.
    File(fn(&mut Args, PathBuf)),
    /// Any text, read later by its own parser (`preview --compare`).
    Text(fn(&mut Args, &str)),
}

impl Value {
    /// Written by `set`, offering no names.
    pub(super) const fn checked(set: fn(&mut Args, &str) -> Result<(), String>) -> Value {
        Value::Checked { set, names: None }
    }

    /// The names a control offers, if the value is one of a list.
    pub(super) fn names(self) -> Option<Vec<&'static str>> {
        match self {
            Value::Names { names, .. }
            | Value::Checked {
                names: Some(names), ..
            } => Some(names()),
            Value::Checked { names: None, .. }
            | Value::Switch(_)
            | Value::File(_)
            | Value::Text(_) => None,
        }
    }

    /// `value` (admitted by [`Value::admits`]; none for a switch) written
    /// into its field of `args`.
    pub(super) fn write(self, args: &mut Args, value: Option<&OsStr>) {
        let text = || {
            value
                .and_then(OsStr::to_str)
                .expect("the parsers admit a value of UTF-8 only where it is not a path")
        };
        match self {
            Value::Switch(set) => set(args),
            Value::Names { set, .. } | Value::Text(set) => set(args, text()),
            Value::Checked { set, .. } => {
                let s = text();
                set(args, s).unwrap_or_else(|e| panic!("admitted '{s}': {e}"))
            }
            Value::File(set) => set(args, value.expect("a file flag has a value").into()),
        }
    }

    /// Whether `value` is one this value takes; `Err`: the reason it is not
    /// (empty when there is none to give), a list of the names for
    /// [`Value::Names`].
    pub(super) fn admits(self, value: &str) -> Result<(), String> {
        match self {
            Value::Names { names, .. } => {
                let names = names();
                if names.contains(&value) {
                    return Ok(());
                }
                // As clap lists them: a name that is empty or has white space in quotes.
                let listed: Vec<String> = names
                    .iter()
                    .map(|n| {
                        if n.is_empty() || n.contains(char::is_whitespace) {
                            format!("{n:?}")
                        } else {
                            n.to_string()
                        }
                    })
                    .collect();
                Err(format!(" (allowed: {})", listed.join(", ")))
            }
            Value::Checked { set, .. } => {
                set(&mut Args::default(), value).map_err(|e| format!(": {e}"))
            }
            // clap's path parser refuses only an empty path, without a reason.
            Value::File(_) if value.is_empty() => Err(String::new()),
            Value::Switch(_) | Value::File(_) | Value::Text(_) => Ok(()),
        }
    }
}

/// The names of `T`, for [`Value::Names`].
pub(super) fn names<T: Choice>() -> Vec<&'static str> {
    T::ALL.iter().map(|&v| v.name()).collect()
}

/// The value of `T` spelt `s`, which a [`Value::Names`] of `T` admitted.
pub(super) fn named<T: Choice>(s: &str) -> T {
    T::from_name(s).expect("the parser admitted only known names")
}

/// `--n`: an integer from [`MIN_SAMPLES`] to [`MAX_SAMPLES`].
pub(super) fn count(s: &str) -> Result<usize, String> {
    integer(s, MIN_SAMPLES, MAX_SAMPLES)
}

/// `--frames`: an integer from 1 to [`MAX_FRAMES`].
pub(super) fn frames(s: &str) -> Result<usize, String> {
    integer(s, 1, MAX_FRAMES)
}

/// `--patch`: an integer from 4 to 4096 pixels.
pub(super) fn patch(s: &str) -> Result<usize, String> {
    integer(s, 4, 4096)
}

fn integer(s: &str, min: usize, max: usize) -> Result<usize, String> {
    match s.parse::<i64>() {
        Ok(n) if (min as i64..=max as i64).contains(&n) => Ok(n as usize),
        _ => Err(format!("expected an integer from {min} to {max}")),
    }
}

/// `--material`, `--medium`: a catalogued material, by name or alias.
pub(super) fn material(s: &str) -> Result<&'static Material, String> {
    Material::find(s).ok().ok_or_else(|| {
        let names: Vec<&str> = Material::all().iter().map(|m| m.name).collect();
        format!("unknown material (allowed: {})", names.join(", "))
    })
}

/// The names of the catalogue, for a [`Value::Checked`] of [`material`].
pub(super) const CATALOGUE: Option<fn() -> Vec<&'static str>> = Some(material_names);

/// `--min`, `--max`: nanometres from [`MIN_WAVELENGTH_NM`] to [`MAX_WAVELENGTH_NM`].
pub(super) fn wavelength(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (MIN_WAVELENGTH_NM..=MAX_WAVELENGTH_NM).contains(&v) => Ok(v),
        _ => Err(format!(
            "expected a number of nanometres from {MIN_WAVELENGTH_NM} to {MAX_WAVELENGTH_NM}"
        )),
    }
}

/// `--colour-space`: a named working space or an alias.
pub(super) fn colour_space(s: &str) -> Result<ColourSpace, String> {
    ColourSpace::from_name(s).map_err(|_| format!("unknown colour space{}", space_names()))
}

/// ` (allowed: …)` listing every name `--colour-space` takes.
pub(super) fn space_names() -> String {
    format!(
        " (allowed: {}; or --primaries for others)",
        every_space_name()
    )
}

/// Every name and alias of a named working space, comma-separated.
fn every_space_name() -> String {
    let names: Vec<&str> = ColourSpace::NAMED
        .iter()
        .map(|s| s.name())
        .chain(ColourSpace::ALIASES.iter().map(|a| a.0))
        .collect();
    names.join(", ")
}

/// `--spread`: pixels from 0 to the preview's largest spread.
#[cfg(feature = "judge")]
pub(super) fn spread(s: &str) -> Result<f64, String> {
    use crate::judge::preview::MAX_SPREAD_PX;
    match s.parse::<f64>() {
        Ok(v) if (0.0..=MAX_SPREAD_PX).contains(&v) => Ok(v),
        _ => Err(format!(
            "expected a number of pixels from 0 to {MAX_SPREAD_PX}"
        )),
    }
}

/// `--phase`: a fraction of a pixel in [0, 1).
pub(super) fn phase(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.0..1.0).contains(&v) => Ok(v),
        _ => Err("expected a fraction of a pixel from 0 up to (not including) 1".to_string()),
    }
}

/// `eval --alpha`: the current frame's weight in (0, 1].
pub(super) fn alpha(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v > 0.0 && v <= 1.0 => Ok(v),
        _ => Err("expected a weight above 0, at most 1".to_string()),
    }
}

/// `eval --gamma`: standard deviations from 0.25 to 8.
pub(super) fn gamma(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.25..=8.0).contains(&v) => Ok(v),
        _ => Err("expected a number of standard deviations from 0.25 to 8".to_string()),
    }
}

/// `eval --ior-jitter`: a fraction of n_F − n_C from 0 to 2.
pub(super) fn ior_jitter(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.0..=2.0).contains(&v) => Ok(v),
        _ => Err("expected a multiple of n_F - n_C from 0 to 2".to_string()),
    }
}

/// `--primaries`: xr,yr,xg,yg,xb,yb.
pub(super) fn primaries(s: &str) -> Result<[[f64; 2]; 3], String> {
    let v = numbers(s, 6, "xr,yr,xg,yg,xb,yb")?;
    Ok([[v[0], v[1]], [v[2], v[3]], [v[4], v[5]]])
}

/// `--white`: x,y.
pub(super) fn white(s: &str) -> Result<[f64; 2], String> {
    let v = numbers(s, 2, "x,y")?;
    Ok([v[0], v[1]])
}

/// `count` comma-separated finite numbers.
fn numbers(s: &str, count: usize, what: &str) -> Result<Vec<f64>, String> {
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

/// `preview --size`: WIDTHxHEIGHT within the preview's sides.
#[cfg(feature = "judge")]
pub(super) fn preview_size(s: &str) -> Result<(usize, usize), String> {
    use crate::judge::preview::{MAX_SIDE, MIN_SIDE};
    sides(s, MIN_SIDE, MAX_SIDE)
}

/// `plot --size`: WIDTHxHEIGHT within the figure's sides.
#[cfg(feature = "judge")]
pub(super) fn plot_size(s: &str) -> Result<(u32, u32), String> {
    use crate::judge::plot::{MAX_SIDE, MIN_SIDE};
    let (w, h) = sides(s, MIN_SIDE as usize, MAX_SIDE as usize)?;
    Ok((w as u32, h as u32))
}

#[cfg(feature = "judge")]
fn sides(s: &str, min: usize, max: usize) -> Result<(usize, usize), String> {
    let side = |v: &str| v.parse::<usize>().ok().filter(|v| (min..=max).contains(v));
    s.split_once(['x', 'X'])
        .and_then(|(w, h)| Some((side(w)?, side(h)?)))
        .ok_or_else(|| format!("expected WIDTHxHEIGHT, each an integer from {min} to {max}"))
}

/// The catalogue's names, for a control.
fn material_names() -> Vec<&'static str> {
    Material::all().iter().map(|m| m.name).collect()
}

/// The named working spaces, for a control.
pub(super) fn space_list() -> Vec<&'static str> {
    ColourSpace::NAMED.iter().map(|s| s.name()).collect()
}

/// `compare --colour-space`: a named working space or an alias (the images
/// say nothing of custom primaries, so there is no `--primaries` here).
pub(super) fn named_colour_space(s: &str) -> Result<ColourSpace, String> {
    ColourSpace::from_name(s)
        .map_err(|_| format!("unknown colour space (allowed: {})", every_space_name()))
}
