//! Fit the spectral method's default bin placement on the training scene.
//!
//! ```sh
//! cargo run -p specgen-research --release -- spectral --write
//! ```
//!
//! The score of a placement is the mean CIEDE2000 of `specgen eval`'s scene
//! built from the training spectra (never the judging ones) through N-BK7, at
//! spreads of 2, 8 and 32 px, each relative to the diagonal method's best mode
//! there and to how far below it we aim (×0.90, ×0.69, ×0.71); the spreads are
//! combined as a soft maximum (power 16) so that no spread is traded away. Each spread is
//! scored three parts at pixel centres (what `specgen eval` reports) to one
//! part averaged over three other sampling phases, and any spread and phase at
//! which the placement does not beat the diagonal method is penalised, so a
//! placement cannot win only by where edges fall between pixel centres.
//!
//! - N = 3 ..= 8: coordinate descent over the N − 1 interior edges and the N
//!   sample wavelengths, from the current table's placement and from the
//!   density rule at a few exponents; the best descent is kept.
//! - Larger N: a grid over the exponents (α, β) of the placement density
//!   `w^α · |du/dλ|^β`, the best pair for each of N = 12, 16, 24, 32 and 64.
//!
//! With `--write` the result replaces `src/methods/spectral_fit.rs`; `--only N`
//! refits one size and keeps the others; `--exponents-only` refits only the
//! exponents.

use crate::common::{SPREADS, scene};
use crate::flags::{Flags, Kind};
use specgen::Material;
use specgen::experimental::spectral::{FITTED, FITTED_MAX_SAMPLES, Response};
use specgen::judge::Observer;
use specgen::judge::eval;
use specgen::judge::experimental::Scene;
use specgen::judge::experimental::Truth;
use specgen::judge::{SceneSet, medium_offsets};
use specgen::{Config, Table};
use std::fmt::Write as _;

const AIM: [f64; 3] = [0.90, 0.69, 0.71];
const PHASES: [f64; 4] = [0.5, 0.0, 0.25, 0.75];
const CENTRE_WEIGHT: f64 = 0.75;

struct Bench {
    scene: Scene,
    truths: Vec<Vec<Truth>>,
}

impl Bench {
    fn new(config: &Config) -> Bench {
        let observer = Observer::default();
        let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
        let offsets = medium_offsets(medium, &config.reference_line.lines());
        let scene = scene(SceneSet::Training);
        let truths = SPREADS
            .iter()
            .map(|&s| {
                PHASES
                    .iter()
                    .map(|&p| Truth::sampled_at(&scene, &observer, &offsets, s, p))
                    .collect()
            })
            .collect();
        Bench { scene, truths }
    }

    /// Mean CIEDE2000 at every spread and sampling phase.
    fn phases(&self, table: &Table) -> [[f64; 4]; 3] {
        let one = std::slice::from_ref(table);
        let mut out = [[0.0; 4]; 3];
        for (s, truths) in self.truths.iter().enumerate() {
            for (p, truth) in truths.iter().enumerate() {
                out[s][p] = truth.score(&self.scene, one).mean;
            }
        }
        out
    }

    /// The diagonal method's best mode at each spread and phase.
    fn diagonal(&self, config: &Config) -> [[f64; 4]; 3] {
        let mut best = [[f64::INFINITY; 4]; 3];
        for c in eval::diagonal_candidates(config) {
            let t = specgen::generate(&c).expect("diagonal candidates are valid");
            let scores = self.phases(&t);
            for s in 0..3 {
                for p in 0..4 {
                    best[s][p] = best[s][p].min(scores[s][p]);
                }
            }
        }
        best
    }
}

/// Each spread: three parts pixel centres to one part the other phases' mean.
fn combined(scores: [[f64; 4]; 3]) -> [f64; 3] {
    scores.map(|p| CENTRE_WEIGHT * p[0] + (1.0 - CENTRE_WEIGHT) * (p[1] + p[2] + p[3]) / 3.0)
}

/// Soft maximum over spreads of the score relative to the aim, plus a penalty
/// wherever the placement does not beat the diagonal method at some spread and
/// phase: the default must be better than the reference tool everywhere we look.
fn objective(scores: [[f64; 4]; 3], diagonal: [[f64; 4]; 3]) -> f64 {
    let (c, d) = (combined(scores), combined(diagonal));
    let r: f64 = (0..3).map(|k| (c[k] / (d[k] * AIM[k])).powi(16)).sum();
    let mut penalty = 0.0;
    for s in 0..3 {
        for p in 0..4 {
            penalty += 10.0 * (scores[s][p] / diagonal[s][p] - 0.98).max(0.0);
        }
    }
    (r / 3.0).powf(1.0 / 16.0) + penalty
}

/// What the command line asks for.
struct Options {
    /// Replace `src/methods/spectral_fit.rs` with the result.
    write: bool,
    /// Refit only this size (`--only N`).
    only: Option<usize>,
    /// Refit only the exponents (`--exponents-only`).
    exponents_only: bool,
}

impl Options {
    fn from_flags(flags: &Flags) -> Result<Options, String> {
        Ok(Options {
            write: flags.switch("write"),
            only: match flags.all("only") {
                [] => None,
                _ => Some(flags.get("only", 0)?),
            },
            exponents_only: flags.switch("exponents-only"),
        })
    }
}

/// A placement: bin edges and sample wavelengths, nm.
type Placement = (Vec<f64>, Vec<f64>);

/// The flags `spectral` reads.
pub(crate) const FLAGS: &[(&str, Kind)] = &[
    ("write", Kind::Switch),
    ("only", Kind::Value),
    ("exponents-only", Kind::Switch),
];

pub(crate) fn run(_modes: &[String], flags: &Flags) -> Result<(), String> {
    fit(Options::from_flags(flags)?).map_err(|e| e.to_string())
}

fn fit(options: Options) -> Result<(), specgen::Error> {
    let base = Config {
        material: Material::find("N-BK7").ok(),
        ..Config::spectral(4)
    };
    let bench = Bench::new(&base);
    let exponents = fit_exponents(&bench, &base)?;
    let (alpha, beta) = (exponents[0].1, exponents[0].2);
    let mut fitted = Vec::new();
    for n in (3..=FITTED_MAX_SAMPLES)
        .filter(|n| !options.exponents_only && options.only.is_none_or(|o| o == *n))
    {
        let (edges, wl) = fit_placement(&bench, &base, n, (alpha, beta))?;
        fitted.push((n, edges, wl));
    }
    // Sizes not refitted in this run keep their current placement.
    for (size, e, w) in FITTED {
        if !fitted.iter().any(|(n, _, _)| n == size) {
            fitted.push((*size, e.to_vec(), w.to_vec()));
        }
    }
    fitted.sort_by_key(|(n, _, _)| *n);
    if options.write {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../src/methods/spectral_fit.rs"
        );
        std::fs::write(path, fit_source(&exponents, &fitted)).expect("the source tree is writable");
        println!("wrote {path}");
    }
    Ok(())
}

/// The best placement exponents (α, β) on a grid, for each large size.
fn fit_exponents(bench: &Bench, base: &Config) -> Result<Vec<(usize, f64, f64)>, specgen::Error> {
    let alphas = [0.0, 0.25, 0.5, 0.75, 1.0];
    let betas = [0.0, 0.25, 0.5, 0.75, 1.0];
    let mut exponents = Vec::new();
    for n in [12usize, 16, 24, 32, 64] {
        let config = Config {
            samples: n,
            ..base.clone()
        };
        let diagonal = bench.diagonal(&config);
        let response = Response::new(&config)?;
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for &a in &alphas {
            for &b in &betas {
                let t = response.table(&config, &response.bin_edges(n, a, b));
                let v = objective(bench.phases(&t), diagonal);
                if v < best.0 {
                    best = (v, a, b);
                }
            }
        }
        println!(
            "N = {n}: alpha = {}, beta = {} (objective {:.4})",
            best.1, best.2, best.0
        );
        exponents.push((n, best.1, best.2));
    }
    Ok(exponents)
}

/// The best placement of `n` bins: coordinate descent from the current table's
/// placement and from the density rule at a few exponents.
fn fit_placement(
    bench: &Bench,
    base: &Config,
    n: usize,
    (alpha, beta): (f64, f64),
) -> Result<Placement, specgen::Error> {
    let config = Config {
        samples: n,
        ..base.clone()
    };
    let diagonal = bench.diagonal(&config);
    let response = Response::new(&config)?;
    let score = |edges: &[f64], wl: &[f64]| {
        objective(
            bench.phases(&response.table_at(&config, edges, Some(wl))),
            diagonal,
        )
    };
    let mut starts: Vec<Placement> = FITTED
        .iter()
        .filter(|(size, _, _)| *size == n)
        .map(|(_, e, w)| (e.to_vec(), w.to_vec()))
        .collect();
    for (a0, b0) in [(alpha, beta), (0.25, 0.5), (1.0, 0.0)] {
        let edges = response.bin_edges(n, a0, b0);
        let wl = response
            .table(&config, &edges)
            .samples
            .iter()
            .map(|s| s.wavelength_nm)
            .collect();
        starts.push((edges, wl));
    }
    let mut best_overall: Option<(f64, f64, Placement)> = None;
    for start in starts {
        let start_score = score(&start.0, &start.1);
        let (best, placement) = descend(n, start, start_score, &score);
        if best_overall.as_ref().is_none_or(|b| best < b.1) {
            best_overall = Some((start_score, best, placement));
        }
    }
    let (start, best, (edges, wl)) = best_overall.expect("at least one start");
    println!("N = {n}: objective {start:.4} -> {best:.4}; edges {edges:.2?}; wavelengths {wl:.2?}");
    Ok((edges, wl))
}

/// Coordinate descent on the interior edges and the sample wavelengths, halving
/// the step from 8 nm to 0.25 nm whenever no move improves `score`.
fn descend(
    n: usize,
    (mut edges, mut wl): Placement,
    mut best: f64,
    score: &dyn Fn(&[f64], &[f64]) -> f64,
) -> (f64, Placement) {
    let mut step = 8.0;
    while step >= 0.25 {
        let mut improved = false;
        for k in 1..n {
            for dir in [-1.0, 1.0] {
                let mut e = edges.clone();
                e[k] += dir * step;
                if e[k] <= e[k - 1] + 1.0 || e[k] >= e[k + 1] - 1.0 {
                    continue;
                }
                let mut w = wl.clone();
                for j in [k - 1, k] {
                    w[j] = w[j].clamp(e[j] + 0.1, e[j + 1] - 0.1);
                }
                let v = score(&e, &w);
                if v < best {
                    (best, edges, wl, improved) = (v, e, w, true);
                }
            }
        }
        for k in 0..n {
            for dir in [-1.0, 1.0] {
                let mut w = wl.clone();
                w[k] += dir * step;
                if w[k] <= edges[k] || w[k] >= edges[k + 1] {
                    continue;
                }
                let v = score(&edges, &w);
                if v < best {
                    (best, wl, improved) = (v, w, true);
                }
            }
        }
        if !improved {
            step /= 2.0;
        }
    }
    (best, (edges, wl))
}

/// The text of `src/methods/spectral_fit.rs` for these results.
fn fit_source(exponents: &[(usize, f64, f64)], fitted: &[(usize, Vec<f64>, Vec<f64>)]) -> String {
    let mut src = String::new();
    writeln!(src, "//! The spectral method's fitted default placements.").unwrap();
    writeln!(src, "//!").unwrap();
    writeln!(
        src,
        "//! Generated by `cargo run -p specgen-research --release -- spectral --write`"
    )
    .unwrap();
    writeln!(
        src,
        "//! (see research/src/spectral.rs for what is minimised); do not edit."
    )
    .unwrap();
    writeln!(src).unwrap();
    writeln!(
        src,
        "/// (N, α, β): exponents of the placement density w^α·|du/dλ|^β for sizes"
    )
    .unwrap();
    writeln!(src, "/// beyond [`FITTED`]; a size uses the nearest entry.").unwrap();
    writeln!(src, "pub const EXPONENTS: &[(usize, f64, f64)] = &[").unwrap();
    for (n, a, b) in exponents {
        writeln!(src, "    ({n}, {a:?}, {b:?}),").unwrap();
    }
    writeln!(src, "];").unwrap();
    writeln!(src).unwrap();
    writeln!(
        src,
        "/// (N, bin edges from 380 to 780 nm, sample wavelengths), nm."
    )
    .unwrap();
    writeln!(src, "#[rustfmt::skip]").unwrap();
    writeln!(src, "pub const FITTED: &[(usize, &[f64], &[f64])] = &[").unwrap();
    for (n, edges, wl) in fitted {
        let e: Vec<String> = edges.iter().map(|v| format!("{v:.2}")).collect();
        let w: Vec<String> = wl.iter().map(|v| format!("{v:.2}")).collect();
        writeln!(src, "    ({n}, &[{}], &[{}]),", e.join(", "), w.join(", ")).unwrap();
    }
    writeln!(src, "];").unwrap();
    src
}
