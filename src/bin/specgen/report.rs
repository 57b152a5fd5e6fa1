//! Text the command line prints besides the constants: the eval report and the
//! material catalogue.

use specgen::Choice;
use specgen::Material;
use specgen::cli::{EvalRequest, ReportFormat};
use specgen::judge::Stats;
use specgen::judge::eval::{self, Report};
use specgen::judge::{FILAMENT_IOR_JITTER, Rectify, Settled};
use specgen::{Config, Error};

/// Run `specgen eval` and render the report in the requested format.
pub(crate) fn eval(request: &EvalRequest) -> Result<String, Error> {
    let (config, options) = (&request.config, &request.options);
    let bar = crate::pictures::Progress::new("specgen eval", eval::work_units(config, options));
    let report = eval::report_with_progress(config, options, &|units| bar.inc(units));
    bar.finish();
    let report = report?;
    Ok(if request.format == ReportFormat::Json {
        let value = serde_json::json!({ "config": config, "report": report });
        let mut text = serde_json::to_string_pretty(&value).expect("a report always serialises");
        text.push('\n');
        text
    } else {
        render(config, &report)
    })
}

fn render(config: &Config, report: &Report) -> String {
    let mut out = format!(
        "scene: {} ({} patches of {} px), medium: {}, N = {}, method: {}{}{}\n",
        report.scene,
        report.patches,
        report.patch_px,
        report.medium,
        config.samples,
        config.method.name(),
        config
            .basis()
            .map_or(String::new(), |basis| format!(", basis: {}", basis.name())),
        if config.method.frames() > 1 {
            format!(", {}-frame average", config.method.frames())
        } else {
            String::new()
        },
    );
    out.push_str(&format!("{}\n", config.colour_space.describe()));
    out.push_str("CIEDE2000       this config              diagonal, best mode\n");
    out.push_str("spread    mean     p99     max      mean     p99     max  mode\n");
    for row in &report.rows {
        let (c, d) = (row.config, row.diagonal_best);
        out.push_str(&format!(
            "{:>4} px {:>7.3} {:>7.3} {:>7.3}   {:>7.3} {:>7.3} {:>7.3}  {}\n",
            row.spread_px, c.mean, c.p99, c.max, d.mean, d.p99, d.max, row.diagonal_best_mode
        ));
    }
    out.push_str(&format!(
        "per-nanometre limit of the {} basis (one matrix per nm: what N or M tends to)\n",
        eval::limit_basis(config).name()
    ));
    stats_block(&mut out, report, |row| Some(row.limit));
    if let Some(first) = report.rows.first().filter(|r| !r.convergence.is_empty()) {
        out.push_str("convergence: mean of the M-frame average (each its own --frames M)\n");
        out.push_str("spread");
        for point in &first.convergence {
            out.push_str(&format!(" {:>7}", point.frames));
        }
        out.push('\n');
        for row in &report.rows {
            out.push_str(&format!("{:>4} px", row.spread_px));
            for point in &row.convergence {
                out.push_str(&format!(" {:>7.3}", point.stats.mean));
            }
            out.push('\n');
        }
        out.push_str(&format!(
            "flicker: each of the {} frames against their average, mean over the frames\n",
            config.method.frames()
        ));
        stats_block(&mut out, report, |row| row.flicker);
    }
    if let Some(taa) = report.taa {
        taa_block(&mut out, report, &taa);
    }
    out
}

/// The engine model's figures beside the box average and the single table.
fn taa_block(out: &mut String, report: &Report, taa: &eval::Taa) {
    let o = taa.options;
    let rectify = match o.rectify {
        Rectify::Variance => format!("variance clip (gamma {})", o.gamma),
        other => other.name().to_string(),
    };
    out.push_str(&format!(
        "through an engine's TAA: alpha {}, {rectify} in YCoCg, {}, sets per pixel: {}; \
         {} frames to settle, then each pixel averaged over one period ({} frames; {} for \
         the single table)\n",
        o.alpha,
        match (o.jitter, o.ior_jitter) {
            (false, 0.0) => "no jitter".to_string(),
            (true, 0.0) => "Halton(2,3) jitter".to_string(),
            (false, j) => format!("IOR jitter {j}"),
            (true, j) => format!("Halton(2,3) jitter, IOR jitter {j}"),
        },
        taa.interleave.name(),
        o.warmup,
        report
            .rows
            .first()
            .and_then(|r| r.taa)
            .map_or(0, |t| t.sets.window),
        o.window(1),
    ));
    for (what, pick) in [
        (
            "CIEDE2000",
            (|s: &Settled| s.error) as fn(&Settled) -> Stats,
        ),
        ("flicker (consecutive outputs)", |s: &Settled| s.flicker),
    ] {
        out.push_str(&format!(
            "{what:<15} this config (TAA)       single table (TAA)       single, IOR jitter {}{}\n",
            FILAMENT_IOR_JITTER,
            if what == "CIEDE2000" {
                "   box average"
            } else {
                ""
            }
        ));
        out.push_str(
            "spread    mean     p99     max      mean     p99     max      mean     p99     max",
        );
        out.push_str(if what == "CIEDE2000" {
            "      mean     p99     max\n"
        } else {
            "\n"
        });
        for row in &report.rows {
            let Some(t) = row.taa else { continue };
            out.push_str(&format!("{:>4} px", row.spread_px));
            for (i, s) in [pick(&t.sets), pick(&t.single), pick(&t.filament)]
                .into_iter()
                .enumerate()
            {
                let gap = if i == 0 { " " } else { "   " };
                out.push_str(&format!(
                    "{gap}{:>7.3} {:>7.3} {:>7.3}",
                    s.mean, s.p99, s.max
                ));
            }
            if what == "CIEDE2000" {
                let c = row.config;
                out.push_str(&format!("   {:>7.3} {:>7.3} {:>7.3}", c.mean, c.p99, c.max));
            }
            out.push('\n');
        }
    }
}

/// The catalogue as JSON: an array of every material with what a renderer
/// needs of it (helium d lines, as glTF defines them) and where the formula
/// holds.
pub(crate) fn materials_json() -> String {
    let d = specgen::ReferenceLine::HeliumD.lines();
    let list: Vec<serde_json::Value> = Material::all()
        .iter()
        .map(|m| {
            let (lo, hi) = m.accepted_nm();
            serde_json::json!({
                "name": m.name,
                "aliases": m.aliases,
                "n_d": m.reference_index(&d),
                "v_d": m.abbe(&d),
                "gltf_dispersion": m.gltf_dispersion(),
                "valid_nm": [m.valid_nm.0, m.valid_nm.1],
                "accepted_nm": [lo, hi],
                "source": m.source,
            })
        })
        .collect();
    let mut text = serde_json::to_string_pretty(&list).expect("the catalogue serialises");
    text.push('\n');
    text
}

/// A mean / p99 / max table, one line per spread.
fn stats_block(out: &mut String, report: &Report, pick: impl Fn(&eval::Row) -> Option<Stats>) {
    out.push_str("spread    mean     p99     max\n");
    for row in &report.rows {
        if let Some(s) = pick(row) {
            out.push_str(&format!(
                "{:>4} px {:>7.3} {:>7.3} {:>7.3}\n",
                row.spread_px, s.mean, s.p99, s.max
            ));
        }
    }
}

/// The catalogue, one material a line.
pub(crate) fn materials() -> String {
    let d = specgen::ReferenceLine::HeliumD.lines();
    let mut out = String::from("name            n_d      V_d    aliases / source\n");
    for m in Material::all() {
        out.push_str(&format!(
            "{:<14} {:.5} {:>6.2}  {}{}\n",
            m.name,
            m.reference_index(&d),
            m.abbe(&d),
            if m.aliases.is_empty() {
                String::new()
            } else {
                format!("({}) ", m.aliases.join(", "))
            },
            m.source
        ));
    }
    out
}
