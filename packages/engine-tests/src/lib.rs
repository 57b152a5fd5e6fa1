//! The engine integrations' tests (tests/three.rs, tests/babylon.rs,
//! tests/playcanvas.rs: one binary each, so that their browsers run one
//! after another) and what two of them share: what the engine measurement pages (specgen-babylon's and
//! specgen-playcanvas's example/measure.js) report in `#status`, read back:
//! `results`, one entry per configuration with `all` and `byColumn` stats.

use serde_json::Value;

/// The table of docs/engines.md from the page's JSON.
pub fn figures_table(r: &Value) -> String {
    let mut table = String::from(
        "| configuration | mean ΔE d=0.5 | d=1 | d=2 | d=5 | all: mean | p99 | max | GPU time vs stock |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in r["results"].as_array().unwrap() {
        let col = |d: &str| c["byColumn"][d]["mean"].as_f64().unwrap();
        table += &format!(
            "| {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.2}x |\n",
            c["name"].as_str().unwrap(),
            col("0.5"),
            col("1"),
            col("2"),
            col("5"),
            c["all"]["mean"].as_f64().unwrap(),
            c["all"]["p99"].as_f64().unwrap(),
            c["all"]["max"].as_f64().unwrap(),
            c["gpuRatio"].as_f64().unwrap_or(f64::NAN),
        );
    }
    table
}

/// Mean ΔE of configuration `name` in `column` ("all" or a dispersion).
pub fn mean_of(r: &Value, name: &str, column: &str) -> f64 {
    let c = r["results"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == name)
        .unwrap_or_else(|| panic!("{name} in {r}"));
    let stats = if column == "all" {
        &c["all"]
    } else {
        &c["byColumn"][column]
    };
    stats["mean"].as_f64().unwrap()
}
