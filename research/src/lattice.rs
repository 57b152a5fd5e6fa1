//! Measure rank-1 lattice tiles, set = (frame + a·x + b·y) mod M, through
//! `specgen eval --taa`'s engine model, against the 8×8 Bayer tile.
//!
//! ```sh
//! cargo run -p specgen-research --release -- lattice --tile 1,6 --tile 1,5 --tile 3,7
//! cargo run -p specgen-research --release -- lattice --scene judging --tile 1,6
//! ```
//!
//! The sets are those of the default scheme, N = 4 and 8, M = 16; only the tile
//! changes, so the box average is the same for every tile. Printed: the mean
//! CIEDE2000 of the settled output at 2 / 8 / 32 px (α = 0.1, variance
//! clipping γ = 1, no jitter), its flicker at 8 px, and the score that ranks
//! the tiles, the mean over N and spreads of log(mean) less the Bayer tile's.
//! `Pattern::Lattice` is the best (a, b) of those tried on the training scene.

use crate::common::{PLAIN, SCENES, means, scene, sequence_config, truths};
use crate::flags::{Flags, Kind};
use specgen::Config;
use specgen::Material;
use specgen::experimental::spectral::generate_frames_with;
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::Observer;
use specgen::judge::TaaOptions;
use specgen::judge::experimental::Model;
use specgen::judge::{SceneSet, medium_offsets};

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

/// The flags `lattice` reads.
pub(crate) const FLAGS: &[(&str, Kind)] = &[("scene", Kind::Value), ("tile", Kind::Value)];

pub(crate) fn run(_modes: &[String], flags: &Flags) -> Result<(), String> {
    let scene_set = flags.choice("scene", &SCENES, SceneSet::Training)?;
    let mut tiles = vec![(
        "bayer".to_string(),
        Interleave::pattern(Pattern::Bayer, SETS),
    )];
    for arg in flags.all("tile") {
        let (a, b) = arg
            .split_once(',')
            .and_then(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)))
            .ok_or_else(|| format!("`--tile {arg}`: expected A,B, two whole numbers"))?;
        tiles.push((format!("a = {a}, b = {b}"), lattice(a, b)));
    }
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let observer = Observer::default();
    let base = Config {
        material: Some(medium),
        ..Config::spectral(4)
    };
    let offsets = medium_offsets(medium, &base.reference_line.lines());
    let scene = scene(scene_set);
    let truths = truths(&scene, &observer, &offsets);
    let models: Vec<Model> = truths
        .iter()
        .map(|t| Model::new(&scene, &observer, &offsets, t, TaaOptions::default()))
        .collect();
    let sequences: Vec<_> = [4, 8]
        .map(|n| {
            let config = sequence_config(n, SETS);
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
                means(&settled),
                settled[1].flicker.mean,
            );
        }
        let base = *baseline.get_or_insert(score);
        println!("{line}  score {:+.4}", score - base);
    }
    Ok(())
}
