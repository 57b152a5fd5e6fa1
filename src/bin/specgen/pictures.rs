//! `specgen plot` and `specgen preview`: check the flags, draw, write the file.

use crate::cli::{CompareArgs, PlotArgs, PreviewArgs};
use clap::{ArgMatches, CommandFactory, FromArgMatches};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use specgen::error::PictureError;
use specgen::judge::plot::{self, PlotFormat};
use specgen::judge::preview::{self, PreviewOptions, SceneKind};
use std::io::Write;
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
    crate::output::check_writable(output)?;
    let config = args
        .generation
        .config(matches)
        .map_err(|e| crate::message::describe(&e))?;
    let size = (args.size.0 as u32, args.size.1 as u32);
    let bytes = plot::plot(&config, format, size).map_err(|e| describe(&e, ""))?;
    crate::output::write_atomically(output, &bytes)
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
    crate::output::check_writable(output)?;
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
    let bar = ProgressBar::with_draw_target(
        Some(preview::work_rows(&picture, &configs)),
        ProgressDrawTarget::hidden(),
    );
    bar.set_style(
        ProgressStyle::with_template("specgen preview {bar:40} {percent:>3}% {elapsed}")
            .expect("the template is valid"),
    );
    let start = Instant::now();
    let shown = AtomicBool::new(false);
    let progress = |rows: u64| {
        bar.inc(rows);
        if !shown.load(Ordering::Relaxed)
            && start.elapsed() > PROGRESS_AFTER
            && !shown.swap(true, Ordering::Relaxed)
        {
            // indicatif draws nothing where stderr is not a terminal.
            bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    };
    let result = preview::compute(&configs, &options, &progress);
    bar.finish_and_clear();
    let result = result.map_err(|e| describe(&e, ""))?;
    let png = result.png().map_err(|e| describe(&e, ""))?;
    crate::output::write_atomically(output, &png)?;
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
    let mut stdout = std::io::stdout().lock();
    // The picture is written; a closed pipe only loses the summary.
    let _ = stdout
        .write_all(summary.as_bytes())
        .and_then(|()| stdout.flush());
    Ok(())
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

/// The configuration `--compare FLAGS` describes.
fn compare_config(flags: &str) -> Result<specgen::Config, String> {
    let words =
        split_words(flags).ok_or_else(|| "invalid --compare: a quote is not closed".to_string())?;
    let matches = CompareArgs::command()
        .try_get_matches_from(words)
        .map_err(|e| format!("invalid --compare: {}", crate::message::one_line(&e)))?;
    let args = CompareArgs::from_arg_matches(&matches)
        .map_err(|e| format!("invalid --compare: {}", crate::message::one_line(&e)))?;
    args.generation
        .config(&matches)
        .map_err(|e| crate::message::describe(&e))
}

/// Words separated by white space, with '…' and "…" quoting (for material
/// names such as 'fused quartz'); `None` when a quote is left open.
fn split_words(s: &str) -> Option<Vec<String>> {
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

/// A picture error as one line naming the flag at fault.
fn describe(e: &PictureError, prefix: &str) -> String {
    match e {
        PictureError::Config(e) => format!("{prefix}{}", crate::message::describe(e)),
        PictureError::Spread { .. } => format!("invalid --spread: {e}"),
        PictureError::Size { .. } => format!("invalid --size: {e}"),
        PictureError::Drawing(_) => format!("cannot draw: {e}"),
    }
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
