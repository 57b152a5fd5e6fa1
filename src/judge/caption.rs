//! Captions: a configuration and a number as short text.

use crate::Choice;
use crate::config::Config;
use crate::methods::Method;
use crate::sampling::Mode;

/// A number with at most three decimals and no trailing zeros.
pub(crate) fn trim(v: f64) -> String {
    let s = format!("{v:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A short description of a configuration for a caption.
pub fn describe(config: &Config) -> String {
    let mut parts = vec![format!("N = {}", config.samples)];
    match config.method {
        Method::Spectral(_) => parts.push("spectral bins".into()),
        Method::Diagonal(d) => parts.push(match d.mode {
            Mode::Fraunhofer => "diagonal, Fraunhofer lines".to_string(),
            mode => format!(
                "diagonal, {} {}-{} nm",
                mode.name(),
                trim(d.range.min_nm),
                trim(d.range.max_nm)
            ),
        }),
    }
    if config.method.frames() > 1 {
        parts.push(format!("{}-frame average", config.method.frames()));
    }
    parts.push(format!("cmf {}", config.cmf().name()));
    parts.push(match config.material {
        Some(m) => format!("offsets of {}", m.name),
        None => format!("{} offsets", config.dispersion.name()),
    });
    if !config.method.corrected() {
        parts.push("uncorrected".into());
    }
    if config.reference_line != crate::ReferenceLine::SodiumD {
        parts.push(format!("reference line {}", config.reference_line.name()));
    }
    if !config.colour_space.is_srgb() {
        parts.push(format!("in {}", config.colour_space.name()));
    }
    parts.join(", ")
}
