//! `specgen compare`: read both images (and the mask), score, write the heat
//! map, then the scores.

use crate::output::{Output, plain};
use specgen::Choice;
use specgen::cli::{CompareRequest, ReportFormat, quoted};
use specgen::judge::compare::{self, CompareError, Comparison, Counting, Encoding, FloatImage};
use specgen::judge::plot::PlotFormat;
use std::path::Path;

/// `specgen compare`.
pub(crate) fn compare(request: &CompareRequest) -> Result<(), String> {
    // The heat map's file is checked before any work, as every -o is.
    let heat_map = match &request.output {
        Some(path) if PlotFormat::of_path(path) != Some(PlotFormat::Png) => {
            return Err(format!(
                "invalid --output '{}': unknown extension (allowed: .png)",
                path.display()
            ));
        }
        Some(path) => Some(Output::open(Some(path))?),
        None => None,
    };
    let encoding = request.encoding;
    let truth = image("TRUTH", &request.truth, encoding)?;
    let approx = image("APPROX", &request.approx, encoding)?;
    let mask = match &request.mask {
        Some(path) => Some(image("--mask", path, encoding)?),
        None => None,
    };
    let comparison = compare::compare(&truth, &approx, mask.as_ref(), &request.colour_space)
        .map_err(|e| refusal(&e, request))?;
    if let Some(output) = &heat_map {
        let png = comparison.png().map_err(|e| format!("cannot draw: {e}"))?;
        output.write_bytes(&png)?;
    }
    let report = match request.format {
        ReportFormat::Json => json(request, &comparison),
        ReportFormat::Text => text(request, &comparison),
    };
    // The heat map is written; the scores must be too (a closed pipe aside).
    Output::open(None)?.write_bytes(report.as_bytes())
}

/// The image at `path`, named `what` in messages.
fn image(what: &str, path: &Path, encoding: Encoding) -> Result<FloatImage, String> {
    let shown = quoted(&path.to_string_lossy());
    let bytes =
        std::fs::read(path).map_err(|e| format!("cannot read {what} '{shown}': {}", plain(&e)))?;
    compare::read(&bytes, encoding).map_err(|e| format!("invalid {what} '{shown}': {e}"))
}

/// A comparison's refusal, naming the input at fault.
fn refusal(e: &CompareError, request: &CompareRequest) -> String {
    let shown = |path: &Path| quoted(&path.to_string_lossy());
    match (e, &request.mask) {
        (CompareError::Sizes { .. }, _) => {
            format!("invalid APPROX '{}': {e}", shown(&request.approx))
        }
        (CompareError::MaskSize { .. } | CompareError::Empty { .. }, Some(mask)) => {
            format!("invalid --mask '{}': {e}", shown(mask))
        }
        (_, _) => format!("nothing to compare: {e}; give --mask FILE to say which pixels count"),
    }
}

/// What decided the counted pixels, in the report's words.
fn counting(request: &CompareRequest, comparison: &Comparison) -> String {
    match comparison.counting {
        Counting::All => "every pixel".into(),
        Counting::Alpha => "alpha above 0".into(),
        Counting::Mask => format!(
            "--mask {}",
            request.mask.as_deref().unwrap_or(Path::new("")).display()
        ),
    }
}

fn text(request: &CompareRequest, c: &Comparison) -> String {
    let mut out = format!(
        "{} vs {}: {}x{} px, {} counted ({}), colour space {}\n",
        request.truth.display(),
        request.approx.display(),
        c.size.0,
        c.size.1,
        c.count,
        counting(request, c),
        request.colour_space.name()
    );
    out.push_str(&format!(
        "CIEDE2000 mean {:.6} p99 {:.6} max {:.6}\n",
        c.stats.mean, c.stats.p99, c.stats.max
    ));
    if let Some(output) = &request.output {
        out.push_str(&format!(
            "{}: the ΔE heat map, 0 to {}\n",
            output.display(),
            c.scale()
        ));
    }
    out
}

fn json(request: &CompareRequest, c: &Comparison) -> String {
    let path = |p: &Path| p.to_string_lossy().into_owned();
    let value = serde_json::json!({
        "truth": path(&request.truth),
        "approx": path(&request.approx),
        "mask": request.mask.as_deref().map(path),
        "width": c.size.0,
        "height": c.size.1,
        "pixels": c.delta_e.len(),
        "counted": c.count,
        "counted_by": c.counting,
        "encoding": request.encoding.name(),
        "colour_space": request.colour_space,
        "ciede2000": c.stats,
        "heat_map": request.output.as_deref().map(|o| serde_json::json!({
            "file": path(o),
            "scale": c.scale(),
        })),
    });
    let mut text = serde_json::to_string_pretty(&value).expect("a comparison always serialises");
    text.push('\n');
    text
}
