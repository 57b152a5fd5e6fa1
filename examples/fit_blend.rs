//! Shrink each temporal set toward the sets' mean, and measure the result
//! through `specgen eval --taa`'s engine model.
//!
//! ```sh
//! cargo run --release --example fit_blend -- SCENE N SPREAD BM,BO [BM,BO …]
//! cargo run --release --example fit_blend -- training 4 8 1,1 0.5,1 1,0.5
//! ```
//!
//! Set f's sample n becomes K = K̄_n + b_m·(K_{f,n} − K̄_n) at offset
//! ō_n + b_o·(o_{f,n} − ō_n), the bars the means over the M sets. Both the
//! sets and their means sum to I, so every shrunk set does too; b_m = b_o = 1
//! is `--frames M` as it is, b_m = b_o = 0 the sets' mean, shown every frame.
//! Shrinking trades the box average's error (the sets stop following the
//! colour across a bin) for less change from frame to frame, which an
//! exponential history and its neighbourhood clip see.

use specgen::Material;
use specgen::experimental::spectral::{Correction, FrameScheme, Order, generate_frames_with};
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::scene::{DEFAULT_PATCH_PX, Scene, SceneSet, medium_offsets};
use specgen::judge::taa::{Model, TaaOptions};
use specgen::judge::truth::{Observer, Truth};
use specgen::{Config, Mat3, Method, Spectral, Table};

/// The plain Golden sequence with the Others correction, the one the figures
/// in docs/spectral.md were measured with (the default moves it and mixes its
/// correction for an engine's TAA: `fit_strata`, `fit_taa`).
const PLAIN: FrameScheme = FrameScheme {
    order: Order::Golden,
    correction: Correction::Others,
    ..FrameScheme::DEFAULT
};

const SETS: usize = 16;

/// The sets shrunk toward their mean by `bm` (matrices) and `bo` (offsets).
fn shrink(frames: &[Table], bm: f64, bo: f64) -> Vec<Table> {
    let m = frames.len() as f64;
    let n = frames[0].samples.len();
    let mean_k: Vec<Mat3> = (0..n)
        .map(|i| frames.iter().map(|t| t.samples[i].matrix).sum::<Mat3>() * (1.0 / m))
        .collect();
    let mean_o: Vec<f64> = (0..n)
        .map(|i| frames.iter().map(|t| t.samples[i].offset).sum::<f64>() / m)
        .collect();
    frames
        .iter()
        .map(|t| {
            let mut t = t.clone();
            for (i, s) in t.samples.iter_mut().enumerate() {
                s.matrix = mean_k[i] + (s.matrix - mean_k[i]) * bm;
                s.offset = mean_o[i] + (s.offset - mean_o[i]) * bo;
            }
            t
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: fit_blend SCENE N SPREAD BM,BO [BM,BO …]";
    let set = match args.first().map(String::as_str) {
        Some("training") => SceneSet::Training,
        Some("judging") => SceneSet::Judging,
        _ => panic!("{usage}"),
    };
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).expect(usage);
    let spread: f64 = args.get(2).and_then(|a| a.parse().ok()).expect(usage);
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
    let scene = Scene::standard(set, DEFAULT_PATCH_PX);
    let truth = Truth::new(&scene, &observer, &offsets, spread);
    let frames = generate_frames_with(&config, PLAIN).expect("valid");
    let tile = Interleave::pattern(Pattern::DEFAULT, SETS);
    let model = Model::new(&scene, &observer, &offsets, &truth, TaaOptions::default());
    for pair in &args[3..] {
        let (bm, bo) = pair
            .split_once(',')
            .and_then(|(a, b)| Some((a.parse::<f64>().ok()?, b.parse::<f64>().ok()?)))
            .expect(usage);
        let sets = shrink(&frames, bm, bo);
        let settled = model.settle(&sets, &tile);
        let box_average = truth.score(&scene, &sets).mean;
        println!(
            "N = {n} × {SETS}, {spread} px, b_m = {bm}, b_o = {bo}: TAA {:.3} (flicker {:.3}), box average {box_average:.3}",
            settled.error.mean, settled.flicker.mean
        );
    }
}
