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
    }
}

/// `e` as one line naming the flags at fault and, where a flag is the way out,
/// which one.
pub fn describe(e: &Error) -> String {
    let flags = match e {
        Error::EmptyRange { .. } | Error::NoResponse { .. } => "--min/--max".to_string(),
        Error::RangeOutsideTable { table, .. } => format!("--min/--max for --cmf {table}"),
        Error::FraunhoferCount { .. } => "--n for --mode fraunhofer".to_string(),
        _ => flag(e.setting()).to_string(),
    };
    let hint = match e {
        Error::UnknownMaterial { .. } => " (see --list-materials)",
        Error::NoResponse { .. } => " (--no-correct)",
        Error::FramesNeedSpectral { .. } => " (--method spectral)",
        _ => "",
    };
    format!("invalid {flags}: {e}{hint}")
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
