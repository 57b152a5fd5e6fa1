//! `specgen compare TRUTH APPROX`: the two images, which the flag table does
//! not describe (they are positional), and the request.

use super::command::bind;
use super::vocabulary::{ReportFormat, Scope};
use crate::colour::working_space::ColourSpace;
use crate::judge::compare::Encoding;
use clap::{Arg, ArgMatches, Command};
use std::path::PathBuf;

/// `specgen compare`'s images and options.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareRequest {
    /// The reference render.
    pub truth: PathBuf,
    /// The render scored against it.
    pub approx: PathBuf,
    /// The pixels to count (`None`: alpha, where the images have it).
    pub mask: Option<PathBuf>,
    /// How PNG codes become linear values.
    pub encoding: Encoding,
    /// The working space both images' linear RGB is in.
    pub colour_space: ColourSpace,
    /// How the scores are written.
    pub format: ReportFormat,
    /// Where the ΔE heat map goes (a .png), if anywhere.
    pub output: Option<PathBuf>,
}

/// `cmd` with TRUTH and APPROX, before its flags in `--help`.
pub(super) fn images(cmd: Command) -> Command {
    let image = |key: &'static str, name: &'static str, help: &'static str| {
        Arg::new(key)
            .value_name(name)
            .help(help)
            .required(true)
            .value_parser(clap::value_parser!(PathBuf))
    };
    cmd.arg(image(
        "truth",
        "TRUTH",
        "The reference render: OpenEXR, PFM or 8/16-bit PNG, linear RGB of --colour-space",
    ))
    .arg(image(
        "approx",
        "APPROX",
        "The render scored against it, the same size, in any of the same formats",
    ))
}

/// The request of `specgen compare`'s matches.
pub(super) fn request(m: &ArgMatches) -> CompareRequest {
    let image = |key: &str| {
        let path = m.get_raw(key).and_then(|mut v| v.next_back());
        PathBuf::from(path.expect("the images are required"))
    };
    let a = bind(m, Scope::CompareImages);
    CompareRequest {
        truth: image("truth"),
        approx: image("approx"),
        mask: a.mask,
        encoding: a.encoding,
        colour_space: a.images_space,
        format: a.report,
        output: a.output,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{Request, Stop, parse};

    fn compare(args: &[&str]) -> Result<CompareRequest, Stop> {
        let argv = ["specgen", "compare"].iter().chain(args);
        match parse(argv) {
            Ok(Request::Compare(request)) => Ok(request),
            Ok(other) => panic!("{args:?}: {other:?}"),
            Err(stop) => Err(stop),
        }
    }

    #[test]
    fn the_defaults_are_the_librarys() {
        let request = compare(&["t.exr", "a.pfm"]).unwrap();
        assert_eq!(
            request,
            CompareRequest {
                truth: "t.exr".into(),
                approx: "a.pfm".into(),
                mask: None,
                encoding: Encoding::default(),
                colour_space: ColourSpace::default(),
                format: ReportFormat::Text,
                output: None,
            }
        );
        assert_eq!(request.encoding, Encoding::Srgb);
        assert_eq!(request.colour_space, ColourSpace::Srgb);
    }

    #[test]
    fn every_flag_is_read_and_the_last_of_one_wins() {
        let request = compare(&[
            "t.png",
            "a.png",
            "--mask",
            "m.png",
            "--encoding",
            "linear",
            "--colour-space",
            "ap1",
            "-f",
            "json",
            "-o",
            "heat.png",
            "--encoding",
            "srgb",
        ])
        .unwrap();
        assert_eq!(request.mask, Some("m.png".into()));
        assert_eq!(request.encoding, Encoding::Srgb);
        assert_eq!(request.colour_space, ColourSpace::AcesCg);
        assert_eq!(request.format, ReportFormat::Json);
        assert_eq!(request.output, Some("heat.png".into()));
    }

    #[test]
    fn images_are_required_and_generation_flags_are_not_taken() {
        let refused = |args: &[&str]| match compare(args) {
            Err(Stop::Refused(line)) => line,
            other => panic!("{args:?}: {other:?}"),
        };
        assert!(refused(&["t.exr"]).contains("<APPROX>"));
        assert!(refused(&[]).contains("<TRUTH>"));
        assert!(refused(&["t.exr", "a.exr", "b.exr"]).contains("unexpected argument 'b.exr'"));
        for flag in ["-n", "--method", "--primaries", "--medium"] {
            assert!(
                refused(&["t.exr", "a.exr", flag, "8"]).contains(&format!("'{flag}'")),
                "{flag}"
            );
        }
        assert_eq!(
            refused(&["t", "a", "--colour-space", "xyz"]),
            "invalid value 'xyz' for '--colour-space <NAME>': unknown colour space (allowed: \
             srgb, display-p3, rec2020, acescg, aces2065-1, rec709, p3-d65, ap1)"
        );
    }
}
