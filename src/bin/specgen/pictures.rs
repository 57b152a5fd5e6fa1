//! `specgen plot` and `specgen preview`: check the flags, draw, write the file.

use crate::cli::{PlotArgs, PreviewArgs, compare_config};
use crate::output::Output;
use clap::ArgMatches;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use specgen::error::PictureError;
use specgen::judge::plot::{self, PlotFormat};
use specgen::judge::preview::{self, PreviewOptions, SceneKind};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// A bar appears only once the work has taken this long.
const PROGRESS_AFTER: Duration = Duration::from_millis(400);

/// `specgen plot`; `matches` are the whole command line's.
pub fn plot(args: &PlotArgs, matches: &ArgMatches) -> Result<(), String> {
    let matches = own(matches, "plot");
    let output = required_output(args.output.as_deref(), "a .png or .svg")?;
    let format = PlotFormat::of_path(output).ok_or_else(|| {
        format!(
            "invalid --output '{}': unknown extension (allowed: .png, .svg)",
            output.display()
        )
    })?;
    let destination = Output::open(Some(output))?;
    let config = args
        .generation
        .config(matches)
        .map_err(|e| crate::message::describe(&e))?;
    let size = (args.size.0 as u32, args.size.1 as u32);
    let bytes = plot::plot(&config, format, size).map_err(|e| describe(&e, ""))?;
    destination.write_bytes(&bytes)
}

/// A progress bar on stderr, drawn only where stderr is a terminal and only
/// once the work has taken [`PROGRESS_AFTER`].
pub struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: AtomicBool,
}

impl Progress {
    /// A hidden bar for `total` units of work, labelled `label`.
    pub fn new(label: &str, total: u64) -> Progress {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template(&format!(
                "{label} {{bar:40}} {{percent:>3}}% {{elapsed}}"
            ))
            .expect("the template is valid"),
        );
        Progress {
            bar,
            start: Instant::now(),
            shown: AtomicBool::new(false),
        }
    }

    /// `units` more done.
    pub fn inc(&self, units: u64) {
        self.bar.inc(units);
        if !self.shown.load(Ordering::Relaxed)
            && self.start.elapsed() > PROGRESS_AFTER
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            // indicatif draws nothing where stderr is not a terminal.
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    }

    /// Remove the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// `specgen preview`; `matches` are the whole command line's.
pub fn preview(args: &PreviewArgs, matches: &ArgMatches) -> Result<(), String> {
    let matches = own(matches, "preview");
    let output = required_output(args.output.as_deref(), "a .png")?;
    if PlotFormat::of_path(output) != Some(PlotFormat::Png) {
        return Err(format!(
            "invalid --output '{}': unknown extension (allowed: .png)",
            output.display()
        ));
    }
    let destination = Output::open(Some(output))?;
    let mut configs = vec![
        args.generation
            .config(matches)
            .map_err(|e| crate::message::describe(&e))?,
    ];
    if let Some(flags) = &args.compare {
        configs.push(compare_config(flags)?);
    }
    let default_size = match args.scene {
        SceneKind::Glass => preview::DEFAULT_SIZE,
        SceneKind::Eval => (preview::DEFAULT_SIZE.0, preview::EVAL_HEIGHT_PX),
    };
    let options = PreviewOptions {
        scene: args.scene,
        size: args.size.unwrap_or(default_size),
        spread_px: args.spread,
        medium: args.medium,
    };
    // Validate every configuration before the costly part.
    for (i, config) in configs.iter().enumerate() {
        specgen::generate_frames(config)
            .map_err(|e| describe(&e.into(), if i == 0 { "" } else { "invalid --compare: " }))?;
    }
    let picture = preview::Picture::of_kind(options.scene, options.size, options.spread_px)
        .map_err(|e| describe(&e, ""))?;
    let bar = Progress::new("specgen preview", preview::work_rows(&picture, &configs));
    let result = preview::compute(&configs, &options, &|rows| bar.inc(rows));
    bar.finish();
    let result = result.map_err(|e| describe(&e, ""))?;
    let png = result.png().map_err(|e| describe(&e, ""))?;
    destination.write_bytes(&png)?;
    let mut summary = format!(
        "{}: {} panels of {}x{} px, {} through {}\n",
        output.display(),
        1 + 2 * result.approximations.len(),
        result.picture.width,
        result.picture.height,
        result.picture.name,
        result.medium
    );
    for a in &result.approximations {
        summary.push_str(&format!(
            "CIEDE2000 mean {:.6} p99 {:.6} max {:.6}: {}\n",
            a.stats.mean,
            a.stats.p99,
            a.stats.max,
            specgen::judge::caption::describe(&a.config)
        ));
    }
    // The picture is written; the summary must be too (a closed pipe aside).
    Output::open(None)?.write_bytes(summary.as_bytes())
}

/// The picture has nowhere else to go: `-o` is required.
fn required_output<'a>(output: Option<&'a Path>, what: &str) -> Result<&'a Path, String> {
    output.ok_or_else(|| format!("missing --output FILE ({what})"))
}

/// The subcommand's own matches, which the observer flags' order is read from.
fn own<'a>(matches: &'a ArgMatches, name: &str) -> &'a ArgMatches {
    matches
        .subcommand_matches(name)
        .expect("dispatched on this subcommand")
}

/// A picture error as one line naming the flag at fault.
fn describe(e: &PictureError, prefix: &str) -> String {
    match e {
        PictureError::Config(e) => format!("{prefix}{}", crate::message::describe(e)),
        PictureError::Spread { .. } => format!("invalid --spread: {e}"),
        PictureError::Size { .. } => format!("invalid --size: {e}"),
        PictureError::Drawing(_) => format!("cannot draw: {e}"),
    }
}
