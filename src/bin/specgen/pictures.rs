//! `specgen plot` and `specgen preview`: check the flags, draw, write the file.

use crate::output::Output;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use specgen::PictureError;
use specgen::cli::{PlotRequest, PreviewRequest};
use specgen::judge::plot::{self, PlotFormat};
use specgen::judge::preview;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// A bar appears only once the work has taken this long.
const PROGRESS_AFTER: Duration = Duration::from_millis(400);

/// `specgen plot`.
pub(crate) fn plot(request: &PlotRequest) -> Result<(), String> {
    let output = required_output(request.output.as_deref(), "a .png or .svg")?;
    let format = PlotFormat::of_path(output).ok_or_else(|| {
        format!(
            "invalid --output '{}': unknown extension (allowed: .png, .svg)",
            output.display()
        )
    })?;
    let destination = Output::open(Some(output))?;
    let bytes = plot::plot(&request.config, format, request.size).map_err(|e| describe(&e, ""))?;
    destination.write_bytes(&bytes)
}

/// A progress bar on stderr, drawn only where stderr is a terminal and only
/// once the work has taken [`PROGRESS_AFTER`].
pub(crate) struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: AtomicBool,
}

impl Progress {
    /// A hidden bar for `total` units of work, labelled `label`.
    pub(crate) fn new(label: &str, total: u64) -> Progress {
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
    pub(crate) fn inc(&self, units: u64) {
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
    pub(crate) fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// `specgen preview`.
pub(crate) fn preview(request: &PreviewRequest) -> Result<(), String> {
    let output = required_output(request.output.as_deref(), "a .png")?;
    if PlotFormat::of_path(output) != Some(PlotFormat::Png) {
        return Err(format!(
            "invalid --output '{}': unknown extension (allowed: .png)",
            output.display()
        ));
    }
    let destination = Output::open(Some(output))?;
    let configs: Vec<_> = std::iter::once(&request.config)
        .chain(&request.compare)
        .cloned()
        .collect();
    let options = &request.options;
    // Validate every configuration before the costly part.
    for (i, config) in configs.iter().enumerate() {
        specgen::generate_frames(config)
            .map_err(|e| describe(&e.into(), if i == 0 { "" } else { "invalid --compare: " }))?;
    }
    let picture = preview::Picture::of_kind(options.scene, options.size, options.spread_px)
        .map_err(|e| describe(&e, ""))?;
    let bar = Progress::new("specgen preview", preview::work_rows(&picture, &configs));
    let result = preview::compute(&configs, options, &|rows| bar.inc(rows));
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
            specgen::judge::describe(&a.config)
        ));
    }
    // The picture is written; the summary must be too (a closed pipe aside).
    Output::open(None)?.write_bytes(summary.as_bytes())
}

/// The picture has nowhere else to go: `-o` is required.
fn required_output<'a>(output: Option<&'a Path>, what: &str) -> Result<&'a Path, String> {
    output.ok_or_else(|| format!("missing --output FILE ({what})"))
}

/// A picture error as one line naming the flag at fault.
fn describe(e: &PictureError, prefix: &str) -> String {
    match e {
        PictureError::Config(e) => format!("{prefix}{}", specgen::cli::describe(e)),
        PictureError::Spread { .. } => format!("invalid --spread: {e}"),
        PictureError::Size { .. } => format!("invalid --size: {e}"),
        PictureError::Drawing(_) => format!("cannot draw: {e}"),
    }
}
