//! Search the stratum each bin samples in each frame of a temporal sequence
//! (the per-bin orders) for an engine's TAA, judged through `specgen eval
//! --taa`'s engine model (α = 0.1, variance clip γ = 1, no jitter) on the
//! training scene, then measured on both scenes at 2 / 8 / 32 px.
//!
//! ```sh
//! cargo run --release --example fit_strata -- shifts 3 4 1 # N = 4 (8: N = 8), box within 1 %
//! cargo run --release --example fit_strata -- starts 24 4  # 24 random starts
//! cargo run --release --example fit_strata -- sobol 6 4    # Sobol' dimensions, 5 shifts
//! cargo run --release --example fit_strata -- classes 0 4 LAG HALVES STEP
//! cargo run --release --example fit_strata -- swaps 3 4    # where polish starts (N = 4)
//! cargo run --release --example fit_strata -- box 3 4      # the box average alone
//! cargo run --release --example fit_strata -- polish 1 4 1000 # POLISHED (8: N = 8)
//! cargo run --release --example fit_strata -- polish 1 4 1000 2000 1 # from it, 32 px weighed twice
//! cargo run --release --example fit_strata -- mix 0 4                 # Others and Right mixed
//! cargo run --release --example fit_strata -- polish 1 4 1000 1000 1 1 # Order::Fitted's table
//! ```
//!
//! - `shifts`: every bin's Golden sequence started t frames later and, or,
//!   mirrored in the bin; coordinate descent over the 2·M choices of each bin
//!   in turn (at most as many passes as the first number), a choice kept when
//!   it lowers the mean log error of the three spreads (the model with a
//!   64-frame warm-up) and keeps the box average within the third number's
//!   per cent (3 unless given) of Golden's at every spread.
//! - `swaps`: from the starts `shifts` found (`STARTS`), swap the strata of
//!   two frames within one bin, every pair of every bin in turn (at most as
//!   many passes as the first number), keeping a swap that lowers the mean
//!   log error of the three spreads (64-frame warm-up) and keeps the box
//!   average at every spread at most the start's (plus the third number's
//!   per mille, 0 unless given).
//! - `polish`: the same swaps from the tables `swaps` found (`SWAPPED`), under
//!   the same box limit (the starts' box average), the objective the mean
//!   log of the three errors and of the flicker at 8 px, the flicker weighted
//!   by the third number in per mille (0 unless given: the errors alone)
//!   and the error at 32 px by the fourth (1000 unless given). A fifth
//!   number 1 starts from the tables of that first polish (`POLISHED`), and a sixth
//!   number 1 builds every frame with `Correction::Fitted` (the mean of the
//!   Others and Right corrections) instead of Others.
//! - `mix`: the tables of the first polish (`POLISHED`; with a first number
//!   1 the plain sequence, for any N) with every frame's matrices
//!   (1 − B)·Others + B·Right for B = 0, ¼, ⅜, ½, ⅝, ¾ and 1 (B = ½ is
//!   `Correction::Mean`): how far to move from the additive correction.
//! - `box`: the same swaps judged by the box average alone: how low the box
//!   average of these strata goes, and what the TAA model makes of it.
//! - `starts`: every bin's Golden sequence started a random number of frames
//!   later, for as many draws as the first number.
//! - `sobol`: bin n the ranks of Sobol' dimension n (Joe and Kuo's direction
//!   numbers), as they are (seed 0) or with a random digital shift.
//! - `classes`: two classes of M/2 sets, the even and the odd frames, each
//!   visiting one stratum of every pair (2j, 2j + 1) of every bin (the Golden
//!   order of M/2 frames), with the tile 2·((x + 3y) mod 8), whose every 3×3
//!   window holds a whole class: the neighbourhood the clip sees is then a
//!   complete set of M/2 strata. LAG and STEP place bin n's odd frames
//!   LAG + n·STEP frames after its even ones; HALVES picks which half of each
//!   pair the even frames take.

use specgen::Material;
use specgen::experimental::spectral::{Correction, FrameScheme, Order, frames_with_slots};
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::scene::{DEFAULT_PATCH_PX, Scene, SceneSet, medium_offsets};
use specgen::judge::taa::{Model, TaaOptions};
use specgen::judge::truth::{Observer, Truth};
use specgen::{Config, Method, Spectral, Table};

const SPREADS: [f64; 3] = [2.0, 8.0, 32.0];
const SETS: usize = 16;
/// The starts and mirrors `shifts` found (`shifts 3 4 1` and `shifts 2 8 1`):
/// where `swaps` and `box` begin.
const STARTS: [&[(usize, bool)]; 2] = [
    &[(11, false), (0, false), (13, true), (0, true)],
    &[
        (2, false),
        (8, false),
        (0, true),
        (4, false),
        (0, false),
        (7, true),
        (15, true),
        (10, false),
    ],
];

/// The tables `swaps` found from `STARTS` (`swaps 3 4` and `swaps 1 8`):
/// where `polish` begins.
#[rustfmt::skip]
const SWAPPED: [&[[usize; SETS]]; 2] = [
    &[
        [14,  5,  7,  2, 13, 12, 11,  8,  1, 15,  6, 10,  3,  9,  4,  0],
        [12,  3, 14,  7,  1, 10,  5, 11,  2, 13, 15,  8,  4,  0,  9,  6],
        [ 8,  5,  0,  9,  6,  3, 10, 15,  4, 13,  1,  7, 12,  2, 11, 14],
        [ 2, 13, 11,  9,  6,  4, 15,  1,  3, 12,  8, 10,  0,  7, 14,  5],
    ],
    &[
        [10,  7,  4,  3,  0, 12,  6,  9,  5, 14,  1,  8, 11,  2, 13, 15],
        [ 7,  0,  4, 10, 12,  5, 14,  1,  8, 11,  3,  6,  9, 13, 15,  2],
        [ 6,  3, 15,  2, 10,  7,  4, 12,  0,  9,  5, 14,  1, 11,  8, 13],
        [ 2,  3, 15,  8,  5, 10, 13,  6,  1, 14,  7,  4,  9,  0, 11, 12],
        [14,  0, 11,  6,  4, 15,  8,  2, 12,  5,  1, 10,  7,  3, 13,  9],
        [ 0,  8, 12,  7, 13,  1, 15, 11,  2,  5, 10,  4,  9,  3,  6, 14],
        [ 4,  7, 12,  5, 15,  0, 10,  1,  8, 11,  6, 14,  3, 13,  2,  9],
        [ 3,  7,  8,  0, 15,  4, 11,  9,  6, 12,  1,  5, 14,  2, 13, 10],
    ],
];

/// The tables `polish` found from `SWAPPED` with the flicker weighed in
/// (`polish 1 4 1000` and `polish 1 8 1000`): where a further `polish` begins
/// with a fifth number 1.
#[rustfmt::skip]
const POLISHED: [&[[usize; SETS]]; 2] = [
    &[
        [15,  5,  8,  2, 14, 10,  3, 11,  1, 12,  4, 13,  7,  9,  6,  0],
        [10,  3, 14,  7,  1,  5,  6, 13,  2, 11, 15,  9,  4,  0,  8, 12],
        [ 8,  5,  0,  9,  6,  3, 11, 15,  4, 14,  1,  7, 12,  2, 10, 13],
        [ 2,  7, 13,  9,  6,  4, 15,  1,  3, 12,  8, 11,  0, 10, 14,  5],
    ],
    &[
        [10, 15,  5,  4,  0, 14,  6,  9,  3, 12,  1,  8, 11,  2, 13,  7],
        [ 8,  0,  5,  9,  6, 14, 13,  4,  1, 10,  3,  7, 11, 12, 15,  2],
        [ 7,  1, 14,  4,  6,  8,  0, 12,  3, 10,  5, 15,  2,  9, 11, 13],
        [ 2,  4, 15,  7,  8,  6, 14,  3,  0, 10,  5, 12,  9,  1, 11, 13],
        [ 9,  0, 10,  3, 11, 15,  2,  5,  8,  4,  6, 14,  7,  1, 13, 12],
        [ 1,  4,  9,  8, 13,  0, 15, 11,  2,  5, 10,  6, 12,  3,  7, 14],
        [ 9,  7, 12,  6, 15,  1,  8,  0, 10, 11,  4, 13,  3, 14,  2,  5],
        [ 5, 11,  0, 10, 15,  4,  8,  9,  3, 13,  6,  2, 14,  1, 12,  7],
    ],
];

/// The plain sequence with the Others correction, the tables were searched
/// with; `polish` with a sixth number 1 takes `Correction::Fitted` instead.
const GOLDEN: FrameScheme = FrameScheme {
    order: Order::Golden,
    correction: Correction::Others,
    ..FrameScheme::DEFAULT
};

/// A 64-bit linear congruential generator (Knuth's MMIX constants): the
/// random choices of `starts` and `sobol`.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u32 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 32) as u32
    }
}

/// Each frame's rank among `values`: the stratum it samples.
fn ranks(values: &[u32]) -> Vec<usize> {
    let mut v: Vec<(u32, usize)> = values.iter().copied().zip(0..).collect();
    v.sort();
    let mut slots = vec![0; values.len()];
    for (rank, &(_, f)) in v.iter().enumerate() {
        slots[f] = rank;
    }
    slots
}

/// Joe and Kuo's direction numbers (new-joe-kuo-6.21201, dimensions 2–8):
/// (s, a, m_1…m_s); dimension 1 is the van der Corput sequence.
const JOE_KUO: [(usize, u32, &[u32]); 7] = [
    (1, 0, &[1]),
    (2, 1, &[1, 3]),
    (3, 1, &[1, 3, 1]),
    (3, 2, &[1, 1, 1]),
    (4, 1, &[1, 1, 3, 3]),
    (4, 4, &[1, 3, 5, 13]),
    (5, 2, &[1, 1, 5, 5, 17]),
];

/// The first 32 direction numbers of Sobol' dimension `dim` (0-based).
fn directions(dim: usize) -> [u32; 32] {
    let mut v = [0u32; 32];
    if dim == 0 {
        for (k, d) in v.iter_mut().enumerate() {
            *d = 1 << (31 - k);
        }
        return v;
    }
    let (s, a, m0) = JOE_KUO[dim - 1];
    let mut m: Vec<u32> = m0.to_vec();
    for k in s..32 {
        let mut x = m[k - s] ^ (m[k - s] << s);
        for i in 1..s {
            if (a >> (s - 1 - i)) & 1 == 1 {
                x ^= m[k - i] << i;
            }
        }
        m.push(x);
    }
    for (k, d) in v.iter_mut().enumerate() {
        *d = m[k] << (31 - k);
    }
    v
}

/// Bin n's slots: the ranks of Sobol' dimension n, each dimension XORed with
/// a random digital shift unless `seed` is 0.
fn sobol(bins: usize, seed: u32) -> Vec<Vec<usize>> {
    let mut random = Lcg(u64::from(seed));
    (0..bins)
        .map(|n| {
            let v = directions(n);
            let shift = if seed == 0 { 0 } else { random.next() };
            let values: Vec<u32> = (0..SETS)
                .map(|f| {
                    (0..32)
                        .filter(|k| (f >> k) & 1 == 1)
                        .fold(shift, |x, k| x ^ v[k])
                })
                .collect();
            ranks(&values)
        })
        .collect()
}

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

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |i: usize, unset: usize| -> usize {
        args.get(i).map_or(unset, |a| a.parse().expect("a number"))
    };
    let mode = args.first().map_or("shifts", String::as_str);
    let count = number(1, 3);
    let n = number(2, 4);
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let observer = Observer::default();
    let config = Config {
        material: Some(medium),
        samples: n,
        method: Method::Spectral(Spectral {
            frames: SETS,
            ..Spectral::default()
        }),
        ..Config::spectral(n)
    };
    let offsets = medium_offsets(medium, &config.reference_line.lines());
    let scenes: Vec<Scene> = [SceneSet::Training, SceneSet::Judging]
        .into_iter()
        .map(|s| Scene::standard(s, DEFAULT_PATCH_PX))
        .collect();
    let truths: Vec<Vec<Truth>> = scenes
        .iter()
        .map(|scene| {
            SPREADS
                .iter()
                .map(|&s| Truth::new(scene, &observer, &offsets, s))
                .collect()
        })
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
    let scheme = if mode == "polish" && number(6, 0) == 1 {
        FrameScheme {
            correction: Correction::Fitted,
            ..GOLDEN
        }
    } else {
        GOLDEN
    };
    let build = |slots: &[Vec<usize>]| {
        frames_with_slots(&config, scheme, Some(slots))
            .expect("valid")
            .1
    };
    let (golden, frames) = frames_with_slots(&config, GOLDEN, None).expect("valid");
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
            let allowed = 1.0 + number(3, 0) as f64 / 1000.0;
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
            let from = if number(5, 0) == 1 { POLISHED } else { SWAPPED };
            let mut slots = table_for(from, n);
            let limit = training.boxes(&build(&start()));
            let weight = number(3, 0) as f64 / 1000.0;
            let spreads = [1.0, 1.0, number(4, 1000) as f64 / 1000.0];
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
        }
        "mix" => {
            // The first polish's tables (or the plain sequence), each frame's
            // matrices mixed from the Others and Right corrections, the weight
            // of Right in eighths.
            let slots: Vec<Vec<usize>> = if count == 1 {
                golden.clone()
            } else {
                table_for(POLISHED, n)
            };
            let with = |correction: Correction| {
                let scheme = FrameScheme {
                    correction,
                    ..GOLDEN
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
            let half = frames_with_slots(&eight, GOLDEN, None).expect("valid").0;
            let (lag, halves, step) = (number(3, 4), number(4, 0), number(5, 0));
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
            let allowed = 1.0 + number(3, 3) as f64 / 100.0;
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
}
