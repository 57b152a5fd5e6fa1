//! How the `specgen` command line names each setting.
//!
//! Library errors describe what is wrong with a [`Config`](crate::Config); a front
//! end that takes command-line flags (the binary, the web playground, whose URL
//! query uses the same names) points at the flag at fault with [`describe`], so
//! a refused setting reads the same wherever it is shown.

use crate::error::{Error, Setting};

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
    use crate::colour::working_space::ColourSpace;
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
