//! Search the order in which a temporal sequence's sets are shown, for an
//! engine's exponential history, and measure the best order found through
//! `specgen eval --taa`'s engine model.
//!
//! ```sh
//! cargo run -p specgen-research --release -- order             # N = 4 and 8, M = 16
//! cargo run -p specgen-research --release -- order --settled   # the model's own error
//! ```
//!
//! With no rectification the settled output of a pixel whose set at frame t is
//! π((t + o) mod M) is Σ_j w_j c_π(p − j), w_j = α(1 − α)^j / (1 − (1 − α)^M):
//! the sets' colours weighted by how recent they are. Its distance from the
//! box average Σ c_s / M depends on the order only. The search minimises the
//! squared distance, summed over pixels and phases, by pairwise swaps from the
//! default order and from the orders f → k·f mod M, then judges the default
//! and the best order through the model, with the variance clip and with no
//! rectification, on the training and the judging scene. With `settled` the
//! swaps are judged by the model's own mean error instead (variance clip, the
//! training scene at 8 px), and the order found is judged at every spread on
//! both scenes: the figures are in docs/spectral.md.

use crate::common::{PLAIN, SCENES, scene, sequence_config, truths};
use crate::flags::{Flags, Kind};
use specgen::Material;
use specgen::experimental::spectral::generate_frames_with;
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::Observer;
use specgen::judge::experimental::Model;
use specgen::judge::experimental::Scene;
use specgen::judge::experimental::Truth;
use specgen::judge::{Rectify, TaaOptions};
use specgen::judge::{SceneSet, medium_offsets};
use specgen::{Config, Rgb, Table};

const SETS: usize = 16;
const ALPHA: f64 = 0.1;

/// Σ over pixels and phases of |Σ_j w_j D_order(p − j)|², D the sets'
/// deviations from their mean.
fn cost(deviations: &[Vec<Rgb>], order: &[usize], weights: &[f64]) -> f64 {
    let m = order.len();
    let width = deviations[0].len();
    let mut total = 0.0;
    for x in 0..width {
        for p in 0..m {
            let mut e = Rgb::default();
            for (j, &w) in weights.iter().enumerate() {
                e += deviations[order[(p + m - j) % m]][x] * w;
            }
            total += e.0.iter().map(|v| v * v).sum::<f64>();
        }
    }
    total
}

/// Each set's colour less the sets' mean, per pixel, summed over the spreads.
fn deviations(scene: &Scene, truths: &[Truth], frames: &[Table]) -> Vec<Vec<Rgb>> {
    let mut all = vec![Vec::new(); frames.len()];
    for truth in truths {
        let colours: Vec<Vec<Rgb>> = frames
            .iter()
            .map(|t| truth.render(scene, std::slice::from_ref(t)))
            .collect();
        let width = colours[0].len();
        for x in 0..width {
            let mean = colours
                .iter()
                .map(|c| c[x])
                .fold(Rgb::default(), |a, b| a + b)
                * (1.0 / frames.len() as f64);
            for (s, c) in colours.iter().enumerate() {
                all[s].push(c[x] - mean);
            }
        }
    }
    all
}

/// The order the pairwise swaps settle on from `start`.
fn search(deviations: &[Vec<Rgb>], start: Vec<usize>, weights: &[f64]) -> (Vec<usize>, f64) {
    let mut order = start;
    let mut best = cost(deviations, &order, weights);
    loop {
        let mut improved = false;
        for a in 0..order.len() {
            for b in a + 1..order.len() {
                order.swap(a, b);
                let c = cost(deviations, &order, weights);
                if c < best - 1e-15 {
                    best = c;
                    improved = true;
                } else {
                    order.swap(a, b);
                }
            }
        }
        if !improved {
            return (order, best);
        }
    }
}

/// The order pairwise swaps settle on from `start` when the objective is the
/// model's own settled mean error (variance clip) at one spread; each pass
/// tries every swap, two at a time on two threads, and keeps the better of
/// each two when it lowers the error.
fn settled_search(
    model: &Model,
    frames: &[Table],
    tile: &Interleave,
    start: Vec<usize>,
) -> (Vec<usize>, f64) {
    let error = |order: &[usize]| {
        let sets: Vec<Table> = order.iter().map(|&s| frames[s].clone()).collect();
        model.settle(&sets, tile).error.mean
    };
    let mut order = start;
    let mut best = error(&order);
    let pairs: Vec<(usize, usize)> = (0..order.len())
        .flat_map(|a| (a + 1..order.len()).map(move |b| (a, b)))
        .collect();
    loop {
        let mut improved = false;
        for two in pairs.chunks(2) {
            let tried: Vec<(f64, Vec<usize>)> = std::thread::scope(|scope| {
                let handles: Vec<_> = two
                    .iter()
                    .map(|&(a, b)| {
                        let mut candidate = order.clone();
                        candidate.swap(a, b);
                        scope.spawn(move || (error(&candidate), candidate))
                    })
                    .collect();
                handles
                    .into_iter()
                    .map(|h| h.join().expect("no panic"))
                    .collect()
            });
            for (e, candidate) in tried {
                if e < best - 1e-9 {
                    best = e;
                    order = candidate;
                    improved = true;
                }
            }
        }
        eprintln!("pass: {best:.4} {order:?}");
        if !improved {
            return (order, best);
        }
    }
}

/// The flags `order` reads.
pub(crate) const FLAGS: &[(&str, Kind)] = &[("settled", Kind::Switch)];

pub(crate) fn run(_modes: &[String], flags: &Flags) -> Result<(), String> {
    let settled = flags.switch("settled");
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let observer = Observer::default();
    let base = Config {
        material: Some(medium),
        ..Config::spectral(4)
    };
    let offsets = medium_offsets(medium, &base.reference_line.lines());
    let beta = 1.0 - ALPHA;
    let norm = 1.0 - beta.powi(SETS as i32);
    let weights: Vec<f64> = (0..SETS)
        .map(|j| ALPHA * beta.powi(j as i32) / norm)
        .collect();
    let tile = Interleave::pattern(Pattern::DEFAULT, SETS);
    let scenes: Vec<(SceneSet, Scene)> = SCENES.iter().map(|&(_, s)| (s, scene(s))).collect();
    let truths: Vec<Vec<Truth>> = scenes
        .iter()
        .map(|(_, scene)| truths(scene, &observer, &offsets))
        .collect();
    for n in [4, 8] {
        let config = sequence_config(n, SETS);
        let frames = generate_frames_with(&config, PLAIN).expect("valid");
        let d = deviations(&scenes[0].1, &truths[0], &frames);
        let identity: Vec<usize> = (0..SETS).collect();
        let start_cost = cost(&d, &identity, &weights);
        if settled {
            let scene = &scenes[0].1;
            let model = Model::new(
                scene,
                &observer,
                &offsets,
                &truths[0][1],
                TaaOptions::default(),
            );
            let found = settled_search(&model, &frames, &tile, identity.clone());
            let reordered: Vec<Table> = found.0.iter().map(|&s| frames[s].clone()).collect();
            println!(
                "N = {n}: settled at 8 px {:.4}, order {:?}",
                found.1, found.0
            );
            for ((set, scene), truths) in scenes.iter().zip(&truths) {
                let mut line = format!("  {set:?} searched, variance:");
                for truth in truths {
                    let model =
                        Model::new(scene, &observer, &offsets, truth, TaaOptions::default());
                    let s = model.settle(&reordered, &tile);
                    line += &format!(" {:.3} (flicker {:.3})", s.error.mean, s.flicker.mean);
                }
                println!("{line}");
            }
            continue;
        }
        let mut found = search(&d, identity.clone(), &weights);
        // A few restarts from the multiplicative orders f → k·f mod M.
        for k in (3..SETS).step_by(2) {
            let start: Vec<usize> = (0..SETS).map(|f| f * k % SETS).collect();
            let candidate = search(&d, start, &weights);
            if candidate.1 < found.1 {
                found = candidate;
            }
        }
        println!(
            "N = {n}: proxy {start_cost:.4e} → {:.4e}, order {:?}",
            found.1, found.0
        );
        let reordered: Vec<Table> = found.0.iter().map(|&s| frames[s].clone()).collect();
        for ((set, scene), truths) in scenes.iter().zip(&truths) {
            for (rectify, (name, sets)) in [Rectify::Variance, Rectify::None]
                .into_iter()
                .flat_map(|r| [(r, ("default", &frames)), (r, ("searched", &reordered))])
            {
                let options = TaaOptions {
                    rectify,
                    ..TaaOptions::default()
                };
                let mut line = format!("  {set:?} {rectify:?} {name}:");
                for truth in truths {
                    let model = Model::new(scene, &observer, &offsets, truth, options);
                    let s = model.settle(sets, &tile);
                    line += &format!(" {:.3} (flicker {:.3})", s.error.mean, s.flicker.mean);
                }
                println!("{line}");
            }
        }
    }
    Ok(())
}
