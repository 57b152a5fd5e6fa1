//! The typed fields the flags write: each row of [`FLAGS`](super::FLAGS)
//! has a [`Value`](super::values::Value) that writes one field of [`Args`]
//! when the flag is given or defaulted, as each of ripgrep's flags updates
//! its low-level arguments. The requests read these fields, never a flag by
//! its name.

use super::vocabulary::{Flag, ReportFormat};
use crate::colour::basis::Basis;
use crate::colour::observer::Cmf;
use crate::colour::working_space::ColourSpace;
use crate::config::ReferenceLine;
use crate::emit::Format;
use crate::emit::buffer::Layout;
use crate::interleave::Pattern;
#[cfg(feature = "judge")]
use crate::judge::{Rectify, SceneSet, compare::Encoding, preview::SceneKind};
use crate::methods::MethodKind;
use crate::optics::dispersion::DispersionModel;
use crate::optics::materials::Material;
use crate::sampling::Mode;
use std::ffi::OsString;
use std::path::PathBuf;

/// What the flags of one command asked for, a field per setting. A field
/// whose flag has a default holds that default until the flag is given; the
/// starting values of [`Args::default`] are what a scope without the flag
/// reads (an options object's `layout`, the constants).
#[derive(Debug, Clone)]
pub(super) struct Args {
    // The constants.
    pub(super) samples: usize,
    pub(super) mode: Mode,
    pub(super) min_nm: f64,
    pub(super) max_nm: f64,
    pub(super) dispersion: DispersionModel,
    /// The last of `--cmf`, `--lut` and `--analytic` given.
    pub(super) cmf: Option<Cmf>,
    pub(super) method: MethodKind,
    pub(super) material: Option<&'static Material>,
    pub(super) basis: Option<Basis>,
    pub(super) colour_space: ColourSpace,
    pub(super) primaries: Option<[[f64; 2]; 3]>,
    pub(super) white: Option<[f64; 2]>,
    pub(super) frames: usize,
    pub(super) correct: bool,
    pub(super) reference_line: ReferenceLine,
    // The table's.
    pub(super) list_materials: bool,
    pub(super) format: Format,
    /// Every command's `--output`.
    pub(super) output: Option<PathBuf>,
    pub(super) debug: bool,
    pub(super) snippet: bool,
    pub(super) layout: Layout,
    pub(super) data: Option<PathBuf>,
    // The judge's.
    /// `eval --format` and `compare --format`.
    pub(super) report: ReportFormat,
    pub(super) medium: &'static Material,
    #[cfg(feature = "judge")]
    pub(super) scene: SceneSet,
    pub(super) patch_px: usize,
    pub(super) phase: f64,
    pub(super) taa: bool,
    pub(super) alpha: f64,
    #[cfg(feature = "judge")]
    pub(super) rectify: Rectify,
    pub(super) gamma: f64,
    pub(super) jitter: bool,
    pub(super) ior_jitter: f64,
    pub(super) interleave: Pattern,
    #[cfg(feature = "judge")]
    pub(super) plot_size: (u32, u32),
    #[cfg(feature = "judge")]
    pub(super) spread_px: f64,
    /// `None`: the scene's own size.
    #[cfg(feature = "judge")]
    pub(super) preview_size: Option<(usize, usize)>,
    #[cfg(feature = "judge")]
    pub(super) preview_scene: SceneKind,
    pub(super) compare: Option<String>,
    pub(super) mask: Option<PathBuf>,
    #[cfg(feature = "judge")]
    pub(super) encoding: Encoding,
    /// `compare --colour-space`: the images' space.
    pub(super) images_space: ColourSpace,
    /// The flags given, each at its last occurrence, in the order given.
    given: Vec<Occurrence>,
}

impl Default for Args {
    fn default() -> Self {
        Args {
            samples: 4,
            mode: Mode::Fraunhofer,
            min_nm: 420.0,
            max_nm: 680.0,
            dispersion: DispersionModel::Cauchy,
            cmf: None,
            method: MethodKind::Diagonal,
            material: None,
            basis: None,
            colour_space: ColourSpace::Srgb,
            primaries: None,
            white: None,
            frames: 1,
            correct: true,
            reference_line: ReferenceLine::SodiumD,
            list_materials: false,
            format: Format::Text,
            output: None,
            debug: false,
            snippet: false,
            // An options object has no --layout: its tables are constants.
            layout: Layout::Constants,
            data: None,
            report: ReportFormat::Text,
            medium: Material::all()
                .first()
                .expect("the catalogue has materials"),
            #[cfg(feature = "judge")]
            scene: SceneSet::Judging,
            patch_px: 32,
            phase: 0.5,
            taa: false,
            alpha: 0.1,
            #[cfg(feature = "judge")]
            rectify: Rectify::Variance,
            gamma: 1.0,
            jitter: false,
            ior_jitter: 0.0,
            interleave: Pattern::DEFAULT,
            #[cfg(feature = "judge")]
            plot_size: (1600, 1200),
            #[cfg(feature = "judge")]
            spread_px: 32.0,
            #[cfg(feature = "judge")]
            preview_size: None,
            #[cfg(feature = "judge")]
            preview_scene: SceneKind::Glass,
            compare: None,
            mask: None,
            #[cfg(feature = "judge")]
            encoding: Encoding::Srgb,
            images_space: ColourSpace::Srgb,
            given: Vec::new(),
        }
    }
}

/// One flag as a parser read it, at its last occurrence.
#[derive(Debug, Clone)]
pub(super) struct Occurrence {
    pub(super) flag: &'static Flag,
    /// `None` for a switch.
    pub(super) value: Option<OsString>,
    /// Its index among the arguments.
    pub(super) position: usize,
}

impl Args {
    /// What `flags` write: each one's default, then each flag `given`, in
    /// the order given (so that the last of `--lut`, `--analytic` and
    /// `--cmf` wins, as on the command line).
    pub(super) fn bind<'a>(
        flags: impl IntoIterator<Item = &'a &'static Flag>,
        mut given: Vec<Occurrence>,
    ) -> Args {
        let mut args = Args::default();
        for flag in flags {
            if let (Some(default), Some(value)) = (flag.default, flag.parser) {
                value.write(&mut args, Some(default.as_ref()));
            }
        }
        given.sort_by_key(|o| o.position);
        for o in &given {
            if let Some(value) = o.flag.parser {
                value.write(&mut args, o.value.as_deref());
            }
        }
        args.given = given;
        args
    }

    /// `flag`'s occurrence, if it was given (not left to its default).
    pub(super) fn given(&self, flag: &Flag) -> Option<&Occurrence> {
        self.given.iter().find(|o| std::ptr::eq(o.flag, flag))
    }
}
