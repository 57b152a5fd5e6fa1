//! Measure rank-1 lattice tiles, set = (frame + a·x + b·y) mod M, through
//! `specgen eval --taa`'s engine model, against the 8×8 Bayer tile.
//!
//! ```sh
//! cargo run --release --example fit_lattice -- training 1,6 1,5 3,7
//! cargo run --release --example fit_lattice -- judging 1,6
//! ```
//!
//! The sets are those of the default scheme, N = 4 and 8, M = 16; only the tile
//! changes, so the box average is the same for every tile. Printed: the mean
//! CIEDE2000 of the settled output at 2 / 8 / 32 px (α = 0.1, variance
//! clipping γ = 1, no jitter), its flicker at 8 px, and the score that ranks
//! the tiles, the mean over N and spreads of log(mean) less the Bayer tile's.
//! `Pattern::Lattice` is the best (a, b) of those tried on the training scene.

use specgen::Material;
use specgen::experimental::spectral::{Correction, FrameScheme, Order, generate_frames_with};
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::scene::{DEFAULT_PATCH_PX, Scene, SceneSet, medium_offsets};
use specgen::judge::taa::{Model, TaaOptions};
use specgen::judge::truth::{Observer, Truth};
use specgen::{Config, Method, Spectral};

/// The plain Golden sequence with the Others correction, the one the figures
/// in docs/spectral.md were measured with (the default moves it and mixes its
/// correction for an engine's TAA: `fit_strata`, `fit_taa`).
const PLAIN: FrameScheme = FrameScheme {
    order: Order::Golden,
    correction: Correction::Others,
    ..FrameScheme::DEFAULT
};

const SPREADS: [f64; 3] = [2.0, 8.0, 32.0];
const SETS: usize = 16;

/// The tile (a·x + b·y) mod M over one period of each axis.
fn lattice(a: usize, b: usize) -> Interleave {
    let gcd = |mut p: usize, mut q: usize| {
        while q != 0 {
            (p, q) = (q, p % q);
        }
        p
    };
    let (width, height) = (SETS / gcd(a, SETS), SETS / gcd(b, SETS));
    Interleave {
        width,
        height,
        offsets: (0..width * height)
            .map(|i| ((a * (i % width) + b * (i / width)) % SETS) as u32)
            .collect(),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let scene_set = if args.iter().any(|a| a == "judging") {
        SceneSet::Judging
    } else {
        SceneSet::Training
    };
    let mut tiles = vec![(
        "bayer".to_string(),
        Interleave::pattern(Pattern::Bayer, SETS),
    )];
    for arg in &args {
        if let Some((a, b)) = arg.split_once(',') {
            let (a, b) = (a.parse().expect("a"), b.parse().expect("b"));
            tiles.push((format!("a = {a}, b = {b}"), lattice(a, b)));
        }
    }
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let observer = Observer::default();
    let base = Config {
        material: Some(medium),
        ..Config::spectral(4)
    };
    let offsets = medium_offsets(medium, &base.reference_line.lines());
    let scene = Scene::standard(scene_set, DEFAULT_PATCH_PX);
    let truths: Vec<Truth> = SPREADS
        .iter()
        .map(|&s| Truth::new(&scene, &observer, &offsets, s))
        .collect();
    let models: Vec<Model> = truths
        .iter()
        .map(|t| Model::new(&scene, &observer, &offsets, t, TaaOptions::default()))
        .collect();
    let sequences: Vec<_> = [4, 8]
        .map(|n| {
            let config = Config {
                samples: n,
                method: Method::Spectral(Spectral {
                    frames: SETS,
                    ..Spectral::default()
                }),
                ..base.clone()
            };
            (n, generate_frames_with(&config, PLAIN).expect("valid"))
        })
        .into();
    let mut baseline = None;
    for (name, tile) in &tiles {
        let mut line = format!("{name} ({}x{}):", tile.width, tile.height);
        let mut score = 0.0;
        for (n, frames) in &sequences {
            let settled: Vec<_> = models.iter().map(|m| m.settle(frames, tile)).collect();
            score += settled.iter().map(|s| s.error.mean.ln()).sum::<f64>() / 6.0;
            line += &format!(
                "  N = {n}: {} flicker {:.3}",
                settled
                    .iter()
                    .map(|s| format!("{:.3}", s.error.mean))
                    .collect::<Vec<_>>()
                    .join(" / "),
                settled[1].flicker.mean,
            );
        }
        let base = *baseline.get_or_insert(score);
        println!("{line}  score {:+.4}", score - base);
    }
}
