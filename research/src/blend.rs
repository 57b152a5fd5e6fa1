//! Shrink each temporal set toward the sets' mean, and measure the result
//! through `specgen eval --taa`'s engine model.
//!
//! ```sh
//! cargo run -p specgen-research --release -- blend --scene SCENE --n N --spread PX --blend BM,BO [--blend BM,BO …]
//! cargo run -p specgen-research --release -- blend --scene training --n 4 --spread 8 \
//!     --blend 1,1 --blend 0.5,1 --blend 1,0.5
//! ```
//!
//! Set f's sample n becomes K = K̄_n + b_m·(K_{f,n} − K̄_n) at offset
//! ō_n + b_o·(o_{f,n} − ō_n), the bars the means over the M sets. Both the
//! sets and their means sum to I, so every shrunk set does too; b_m = b_o = 1
//! is `--frames M` as it is, b_m = b_o = 0 the sets' mean, shown every frame.
//! Shrinking trades the box average's error (the sets stop following the
//! colour across a bin) for less change from frame to frame, which an
//! exponential history and its neighbourhood clip see.

use crate::common::PLAIN;
use crate::common::{SCENES, scene, sequence_config};
use crate::flags::{Flags, Kind};
use specgen::Material;
use specgen::experimental::spectral::generate_frames_with;
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::Observer;
use specgen::judge::TaaOptions;
use specgen::judge::experimental::Model;
use specgen::judge::experimental::Truth;
use specgen::judge::{SceneSet, medium_offsets};
use specgen::{Mat3, Table};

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

/// The flags `blend` reads.
pub(crate) const FLAGS: &[(&str, Kind)] = &[
    ("scene", Kind::Value),
    ("n", Kind::Value),
    ("spread", Kind::Value),
    ("blend", Kind::Value),
];

pub(crate) fn run(_modes: &[String], flags: &Flags) -> Result<(), String> {
    let set = flags.choice("scene", &SCENES, SceneSet::Training)?;
    let n: usize = flags.get("n", 4)?;
    let spread: f64 = flags.get("spread", 8.0)?;
    let pairs: Vec<(f64, f64)> = flags
        .all("blend")
        .iter()
        .map(|pair| {
            pair.split_once(',')
                .and_then(|(a, b)| Some((a.parse::<f64>().ok()?, b.parse::<f64>().ok()?)))
                .ok_or_else(|| format!("`--blend {pair}`: expected BM,BO, two numbers"))
        })
        .collect::<Result<_, _>>()?;
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let observer = Observer::default();
    let config = sequence_config(n, SETS);
    let offsets = medium_offsets(medium, &config.reference_line.lines());
    let scene = scene(set);
    let truth = Truth::new(&scene, &observer, &offsets, spread);
    let frames = generate_frames_with(&config, PLAIN).expect("valid");
    let tile = Interleave::pattern(Pattern::DEFAULT, SETS);
    let model = Model::new(&scene, &observer, &offsets, &truth, TaaOptions::default());
    for (bm, bo) in pairs {
        let sets = shrink(&frames, bm, bo);
        let settled = model.settle(&sets, &tile);
        let box_average = truth.score(&scene, &sets).mean;
        println!(
            "N = {n} × {SETS}, {spread} px, b_m = {bm}, b_o = {bo}: TAA {:.3} (flicker {:.3}), box average {box_average:.3}",
            settled.error.mean, settled.flicker.mean
        );
    }
    Ok(())
}
