//! Search the stratum each bin samples in each frame of a temporal sequence
//! (the per-bin orders) for an engine's TAA, judged through `specgen eval
//! --taa`'s engine model (α = 0.1, variance clip γ = 1, no jitter) on the
//! training scene, then measured on both scenes at 2 / 8 / 32 px.
//!
//! ```sh
//! R="cargo run -p specgen-research --release --"
//! $R strata shifts --passes 3 --n 4 --box-percent 1   # N = 4 (8: N = 8), box within 1 %
//! $R strata starts --draws 24 --n 4                   # 24 random starts
//! $R strata sobol --draws 6 --n 4                     # Sobol' dimensions, 5 shifts
//! $R strata classes --n 4 --lag 4 --halves 0 --step 1
//! $R strata swaps --passes 3 --n 4                    # where polish starts (N = 4)
//! $R strata box --passes 3 --n 4                      # the box average alone
//! $R strata polish --passes 1 --n 4 --flicker 1000    # POLISHED (8: N = 8)
//! $R strata polish --passes 1 --n 4 --flicker 1000 --weight-32 2000 --from polished
//! $R strata mix --n 4                                 # Others and Right mixed
//! $R strata polish --n 4,8 --passes 1 --flicker 1000 --weight-32 1000 --from polished \
//!     --correction fitted --write src/methods/spectral/fitted.rs   # Order::Fitted's tables
//! ```
//!
//! `--n` is one size (4 or 8, where the fitted starts are), or several
//! (`--n 4,8`), each searched in turn.
//!
//! - `shifts`: every bin's Golden sequence started t frames later and, or,
//!   mirrored in the bin; coordinate descent over the 2·M choices of each bin
//!   in turn (at most `--passes` passes, 3 unless given), a choice kept when
//!   it lowers the mean log error of the three spreads (the model with a
//!   64-frame warm-up) and keeps the box average within `--box-percent`
//!   per cent (3 unless given) of Golden's at every spread.
//! - `swaps`: from the starts `shifts` found (`STARTS`), swap the strata of
//!   two frames within one bin, every pair of every bin in turn (at most
//!   `--passes` passes), keeping a swap that lowers the mean log error of the
//!   three spreads (64-frame warm-up) and keeps the box average at every
//!   spread at most the start's (plus `--box-permille` per mille, 0 unless
//!   given).
//! - `polish`: the same swaps from the tables `swaps` found (`--from swapped`,
//!   the default: `SWAPPED`), under the same box limit (the starts' box
//!   average), the objective the mean log of the three errors and of the
//!   flicker at 8 px, the flicker weighted by `--flicker` in per mille (0
//!   unless given: the errors alone) and the error at 32 px by `--weight-32`
//!   (1000 unless given). `--from polished` starts from the tables of that
//!   first polish (`POLISHED`), and `--correction fitted` builds every frame
//!   with `Correction::Fitted` (the mean of the Others and Right corrections)
//!   instead of `--correction others`. `--write PATH` writes the tables found
//!   for every `--n` as the generated `fitted.rs`.
//! - `mix`: the tables of the first polish (`POLISHED`; with `--plain` the
//!   plain sequence, for any N) with every frame's matrices
//!   (1 − B)·Others + B·Right for B = 0, ¼, ⅜, ½, ⅝, ¾ and 1 (B = ½ is
//!   `Correction::Mean`): how far to move from the additive correction.
//! - `box`: the same swaps judged by the box average alone: how low the box
//!   average of these strata goes, and what the TAA model makes of it.
//! - `starts`: every bin's Golden sequence started a random number of frames
//!   later, for `--draws` draws.
//! - `sobol`: bin n the ranks of Sobol' dimension n (Joe and Kuo's direction
//!   numbers), as they are (seed 0) or with a random digital shift, for
//!   `--draws` seeds.
//! - `classes`: two classes of M/2 sets, the even and the odd frames, each
//!   visiting one stratum of every pair (2j, 2j + 1) of every bin (the Golden
//!   order of M/2 frames), with the tile 2·((x + 3y) mod 8), whose every 3×3
//!   window holds a whole class: the neighbourhood the clip sees is then a
//!   complete set of M/2 strata. `--lag` and `--step` place bin n's odd frames
//!   LAG + n·STEP frames after its even ones (4 and 0 unless given); `--halves`
//!   picks which half of each pair the even frames take.

use crate::common::{PLAIN, SCENES, scene, sequence_config, truths};
use crate::flags::{Flags, Kind};
use specgen::Material;
use specgen::experimental::spectral::fitted_file;
use specgen::experimental::spectral::{Correction, FrameScheme, frames_with_slots};
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::Observer;
use specgen::judge::TaaOptions;
use specgen::judge::experimental::Model;
use specgen::judge::experimental::Scene;
use specgen::judge::experimental::Truth;
use specgen::judge::medium_offsets;
use specgen::{Config, Method, Spectral, Table};

mod sobol;
mod starts;

use sobol::{Lcg, sobol};
use starts::{POLISHED, STARTS, SWAPPED};

/// The frames of every sequence searched.
const SETS: usize = 16;

/// One scene's models at the three spreads.
struct Judge<'a> {
    scene: &'a Scene,
    truths: &'a [Truth],
    models: Vec<Model<'a>>,
}

impl Judge<'_> {
    fn errors(&self, frames: &[Table], tile: &Interleave) -> Vec<f64> {
        self.models
            .iter()
            .map(|m| m.settle(frames, tile).error.mean)
            .collect()
    }

    fn boxes(&self, frames: &[Table]) -> Vec<f64> {
        self.truths
            .iter()
            .map(|t| t.score(self.scene, frames).mean)
            .collect()
    }

    /// Whether the box average of `frames` is at most `limit` at every spread.
    fn boxed(&self, frames: &[Table], limit: &[f64]) -> bool {
        self.boxes(frames).iter().zip(limit).all(|(b, l)| b <= l)
    }

    fn line(&self, frames: &[Table], tile: &Interleave) -> String {
        let settled: Vec<_> = self.models.iter().map(|m| m.settle(frames, tile)).collect();
        let errors: Vec<String> = settled
            .iter()
            .map(|s| format!("{:.3}", s.error.mean))
            .collect();
        let boxes: Vec<String> = self
            .boxes(frames)
            .iter()
            .map(|b| format!("{b:.3}"))
            .collect();
        format!(
            "{} flicker {:.3} box {}",
            errors.join(" / "),
            settled[1].flicker.mean,
            boxes.join(" / ")
        )
    }
}

/// The table of `tables` for N = `n` bins, one row of slots per bin.
fn table_for(tables: [&[[usize; SETS]]; 2], n: usize) -> Vec<Vec<usize>> {
    tables
        .iter()
        .find(|t| t.len() == n)
        .expect("fitted for N = 4 and 8")
        .iter()
        .map(|bin| bin.to_vec())
        .collect()
}

/// The mean log error over the spreads: what the searches lower.
fn score(errors: &[f64]) -> f64 {
    errors.iter().map(|e| e.ln()).sum::<f64>() / errors.len() as f64
}

/// Bin n's Golden sequence `golden[n]` started `choice[n].0` frames later,
/// mirrored where `choice[n].1`.
fn shifted(golden: &[Vec<usize>], choice: &[(usize, bool)]) -> Vec<Vec<usize>> {
    golden
        .iter()
        .zip(choice)
        .map(|(bin, &(t, mirror))| {
            (0..SETS)
                .map(|f| {
                    let s = bin[(f + t) % SETS];
                    if mirror { SETS - 1 - s } else { s }
                })
                .collect()
        })
        .collect()
}

/// Swap the strata of two frames within one bin, every pair of every bin in
/// turn, for at most `passes` passes, keeping a swap that lowers `objective`;
/// `after_pass` sees the slots at the end of each pass.
fn swap_search(
    slots: &mut [Vec<usize>],
    passes: usize,
    objective: impl Fn(&[Vec<usize>]) -> f64,
    mut after_pass: impl FnMut(usize, &[Vec<usize>]),
) {
    let mut current = objective(slots);
    eprintln!("  start {current:.4}");
    for pass in 0..passes {
        let mut improved = false;
        for bin in 0..slots.len() {
            for a in 0..SETS {
                for b in a + 1..SETS {
                    slots[bin].swap(a, b);
                    let s = objective(slots);
                    if s < current - 1e-6 {
                        (current, improved) = (s, true);
                        eprintln!("  pass {pass} bin {bin} swap {a} {b}: {s:.4}");
                    } else {
                        slots[bin].swap(a, b);
                    }
                }
            }
        }
        after_pass(pass, slots);
        if !improved {
            break;
        }
    }
}

/// The two-class sequence of `classes` from the Golden slots of M/2 frames.
fn classes(half: &[Vec<usize>], lag: usize, step: usize, halves: usize) -> Vec<Vec<usize>> {
    let k = SETS / 2;
    let side = |n: usize, i: usize| -> usize {
        match halves {
            0 => 0,
            1 => (i + n) % 2,
            _ => (i / 2 + n) % 2,
        }
    };
    half.iter()
        .enumerate()
        .map(|(n, bin)| {
            let mut s = vec![0; SETS];
            for i in 0..k {
                s[2 * i] = 2 * bin[i] + side(n, i);
                s[2 * ((i + lag + n * step) % k) + 1] = 2 * bin[i] + 1 - side(n, i);
            }
            s
        })
        .collect()
}

/// The flags `strata` reads; which of them a mode reads is in the module's
/// documentation.
pub(crate) const FLAGS: &[(&str, Kind)] = &[
    ("n", Kind::Value),
    ("passes", Kind::Value),
    ("draws", Kind::Value),
    ("box-percent", Kind::Value),
    ("box-permille", Kind::Value),
    ("flicker", Kind::Value),
    ("weight-32", Kind::Value),
    ("from", Kind::Value),
    ("correction", Kind::Value),
    ("plain", Kind::Switch),
    ("lag", Kind::Value),
    ("halves", Kind::Value),
    ("step", Kind::Value),
    ("write", Kind::Value),
];

/// The modes `strata` runs.
const MODES: [&str; 8] = [
    "shifts", "starts", "sobol", "classes", "swaps", "box", "polish", "mix",
];

pub(crate) fn run(modes: &[String], flags: &Flags) -> Result<(), String> {
    let mode = match modes {
        [] => "shifts",
        [mode] if MODES.contains(&mode.as_str()) => mode.as_str(),
        _ => {
            return Err(format!(
                "expected one MODE of {}, not {modes:?}",
                MODES.join(", ")
            ));
        }
    };
    let sizes: Vec<usize> = flags.list("n", vec![4])?;
    let write = flags.all("write").last();
    if write.is_some() && mode != "polish" {
        return Err("`--write` writes the tables `polish` finds; give it to `polish`".into());
    }
    let mut tables = Vec::new();
    for n in sizes {
        if !STARTS.iter().any(|s| s.len() == n) && mode != "classes" {
            return Err(format!(
                "`--n {n}`: the searches start from tables fitted for N = 4 and 8"
            ));
        }
        tables.extend(search(mode, n, flags)?);
    }
    if let Some(path) = write {
        std::fs::write(path, fitted_file(&tables)).map_err(|e| format!("{path}: {e}"))?;
        println!("wrote {path}");
    }
    Ok(())
}

/// Run `mode` for N = `n`; `polish` returns the tables it found.
fn search(mode: &str, n: usize, flags: &Flags) -> Result<Option<Vec<Vec<usize>>>, String> {
    let count: usize = if matches!(mode, "starts" | "sobol") {
        flags.get("draws", 3)?
    } else {
        flags.get("passes", 3)?
    };
    let mut found = None;
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let observer = Observer::default();
    let config = sequence_config(n, SETS);
    let offsets = medium_offsets(medium, &config.reference_line.lines());
    let scenes: Vec<Scene> = SCENES.iter().map(|&(_, s)| scene(s)).collect();
    let truths: Vec<Vec<Truth>> = scenes
        .iter()
        .map(|scene| truths(scene, &observer, &offsets))
        .collect();
    let judge = |i: usize, warmup: usize| Judge {
        scene: &scenes[i],
        truths: &truths[i],
        models: truths[i]
            .iter()
            .map(|t| {
                let options = TaaOptions {
                    warmup,
                    ..TaaOptions::default()
                };
                Model::new(&scenes[i], &observer, &offsets, t, options)
            })
            .collect(),
    };
    let warmup = TaaOptions::default().warmup;
    let (training, judging, fast) = (judge(0, warmup), judge(1, warmup), judge(0, 64));
    let lattice = Interleave::pattern(Pattern::DEFAULT, SETS);
    let fitted = &[("others", false), ("fitted", true)];
    let scheme = if mode == "polish" && flags.choice("correction", fitted, false)? {
        FrameScheme {
            correction: Correction::Fitted,
            ..PLAIN
        }
    } else {
        PLAIN
    };
    let build = |slots: &[Vec<usize>]| {
        frames_with_slots(&config, scheme, Some(slots))
            .expect("valid")
            .1
    };
    let (golden, frames) = frames_with_slots(&config, PLAIN, None).expect("valid");
    let report = |name: &str, frames: &[Table], tile: &Interleave| {
        println!("N = {n} {name}");
        println!("  training {}", training.line(frames, tile));
        println!("  judging  {}", judging.line(frames, tile));
    };
    report("golden", &frames, &lattice);
    let start = || {
        let choice = STARTS
            .iter()
            .find(|s| s.len() == n)
            .expect("starts fitted for N = 4 and 8");
        shifted(&golden, choice)
    };
    match mode {
        "starts" | "sobol" => {
            let mut best = (score(&training.errors(&frames, &lattice)), golden.clone());
            for seed in 0..count as u32 {
                let slots = if mode == "starts" {
                    let mut random = Lcg(u64::from(seed) + 1);
                    let choice: Vec<(usize, bool)> = (0..n)
                        .map(|_| (random.next() as usize % SETS, false))
                        .collect();
                    shifted(&golden, &choice)
                } else {
                    sobol(n, seed)
                };
                let e = training.errors(&build(&slots), &lattice);
                println!(
                    "  {mode} {seed}: training {:.3} / {:.3} / {:.3}",
                    e[0], e[1], e[2]
                );
                if score(&e) < best.0 {
                    best = (score(&e), slots);
                }
            }
            report(
                &format!("best {mode} {:?}", best.1),
                &build(&best.1),
                &lattice,
            );
        }
        "box" => {
            let mut slots = start();
            report("fitted starts", &build(&slots), &lattice);
            let objective = |slots: &[Vec<usize>]| score(&training.boxes(&build(slots)));
            swap_search(&mut slots, count, objective, |_, _| {});
            report(&format!("box {slots:?}"), &build(&slots), &lattice);
        }
        "swaps" => {
            // Judged by the TAA model, keeping the box average at most the
            // fitted starts' at every spread (plus the third number's per mille).
            let mut slots = start();
            let allowed = 1.0 + flags.get::<f64>("box-permille", 0.0)? / 1000.0;
            let limit: Vec<f64> = training
                .boxes(&build(&slots))
                .iter()
                .map(|b| b * allowed)
                .collect();
            let objective = |slots: &[Vec<usize>]| {
                let frames = build(slots);
                if training.boxed(&frames, &limit) {
                    score(&fast.errors(&frames, &lattice))
                } else {
                    f64::INFINITY
                }
            };
            swap_search(&mut slots, count, objective, |pass, slots| {
                report(
                    &format!("swaps pass {pass} {slots:?}"),
                    &build(slots),
                    &lattice,
                );
            });
        }
        "polish" => {
            // Where `swaps` (or the first `polish`) stopped, the box limit
            // still the starts' own.
            let starts = &[("swapped", SWAPPED), ("polished", POLISHED)];
            let from = flags.choice("from", starts, SWAPPED)?;
            let mut slots = table_for(from, n);
            let limit = training.boxes(&build(&start()));
            let weight = flags.get::<f64>("flicker", 0.0)? / 1000.0;
            let spreads = [1.0, 1.0, flags.get::<f64>("weight-32", 1000.0)? / 1000.0];
            report("polish start", &build(&slots), &lattice);
            let objective = |slots: &[Vec<usize>]| {
                let frames = build(slots);
                if !training.boxed(&frames, &limit) {
                    return f64::INFINITY;
                }
                let settled: Vec<_> = fast
                    .models
                    .iter()
                    .map(|m| m.settle(&frames, &lattice))
                    .collect();
                let logs: f64 = settled
                    .iter()
                    .zip(spreads)
                    .map(|(s, w)| w * s.error.mean.ln())
                    .sum();
                let total = spreads.iter().sum::<f64>() + weight;
                (logs + weight * settled[1].flicker.mean.ln()) / total
            };
            swap_search(&mut slots, count, objective, |pass, slots| {
                report(
                    &format!("polish pass {pass} {slots:?}"),
                    &build(slots),
                    &lattice,
                );
            });
            found = Some(slots);
        }
        "mix" => {
            // The first polish's tables (or the plain sequence), each frame's
            // matrices mixed from the Others and Right corrections, the weight
            // of Right in eighths.
            let slots: Vec<Vec<usize>> = if flags.switch("plain") {
                golden.clone()
            } else {
                table_for(POLISHED, n)
            };
            let with = |correction: Correction| {
                let scheme = FrameScheme {
                    correction,
                    ..PLAIN
                };
                frames_with_slots(&config, scheme, Some(&slots))
                    .expect("valid")
                    .1
            };
            let (others, right) = (with(Correction::Others), with(Correction::Right));
            for eighths in [0, 2, 3, 4, 5, 6, 8] {
                let b = f64::from(eighths) / 8.0;
                let mut mixed = others.clone();
                for (frame, r) in mixed.iter_mut().zip(&right) {
                    for (sample, rs) in frame.samples.iter_mut().zip(&r.samples) {
                        sample.matrix = sample.matrix * (1.0 - b) + rs.matrix * b;
                    }
                }
                report(&format!("mix {eighths}/8 Right"), &mixed, &lattice);
            }
        }
        "classes" => {
            let eight = Config {
                method: Method::Spectral(Spectral {
                    frames: SETS / 2,
                    ..Spectral::default()
                }),
                ..config.clone()
            };
            let half = frames_with_slots(&eight, PLAIN, None).expect("valid").0;
            let (lag, halves, step) = (
                flags.get("lag", 4)?,
                flags.get("halves", 0)?,
                flags.get("step", 0)?,
            );
            let tile = Interleave {
                width: 8,
                height: 8,
                offsets: (0..64)
                    .map(|i| (2 * ((i % 8 + 3 * (i / 8)) % 8)) as u32)
                    .collect(),
            };
            let slots = classes(&half, lag, step, halves);
            report(
                &format!("classes lag {lag} halves {halves} step {step}"),
                &build(&slots),
                &tile,
            );
        }
        _ => {
            let allowed = 1.0 + flags.get::<f64>("box-percent", 3.0)? / 100.0;
            let limit: Vec<f64> = training
                .boxes(&frames)
                .iter()
                .map(|b| b * allowed)
                .collect();
            let mut choice = vec![(0, false); n];
            let mut current = score(&fast.errors(&frames, &lattice));
            for pass in 0..count {
                let mut improved = false;
                for bin in 0..n {
                    for t in 0..SETS {
                        for mirror in [false, true] {
                            if (t, mirror) == choice[bin] {
                                continue;
                            }
                            let mut c = choice.clone();
                            c[bin] = (t, mirror);
                            let frames = build(&shifted(&golden, &c));
                            if !training.boxed(&frames, &limit) {
                                continue;
                            }
                            let s = score(&fast.errors(&frames, &lattice));
                            if s < current - 1e-6 {
                                (current, choice, improved) = (s, c, true);
                                eprintln!("  pass {pass}: {s:.4} {choice:?}");
                            }
                        }
                    }
                }
                if !improved {
                    break;
                }
            }
            report(
                &format!("shifts {choice:?}"),
                &build(&shifted(&golden, &choice)),
                &lattice,
            );
        }
    }
    Ok(found)
}
