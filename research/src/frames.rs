//! Measure the temporal-sequence schemes of the spectral method on the training scene.
//!
//! ```sh
//! cargo run -p specgen-research --release -- frames          # every scheme, N = 4, 8, 16
//! cargo run -p specgen-research --release -- frames --n 4    # one size
//! cargo run -p specgen-research --release -- frames --scene judging
//! ```
//!
//! It prints the per-nanometre limit, then for each [`FrameScheme`] (strata ×
//! order × correction) and N the
//! mean CIEDE2000 of the M-frame average on `specgen eval`'s scene built from
//! the training spectra (never the judging ones) through N-BK7, for
//! M = 1, 4, 16, 64, 256 at 8 px, the 256-frame average at 2 and 32 px, the
//! worst p99 and max ratio of any average to the single frame's, whether every
//! spread's curve falls monotonically, and the flicker (mean CIEDE2000 of each
//! frame against the average) of 16 frames at 8 px. The score that ranks the
//! schemes is the mean over N and spreads of log(mean) at 16 and 256 frames.
//! `FrameScheme::DEFAULT`'s strata and correction ranked first, with
//! `Order::Golden`; its `Order::Fitted` moves the Golden sequences for an
//! engine's TAA (`strata`).

use crate::common::{SCENES, scene, truths};
use crate::flags::{Flags, Kind};
use specgen::Material;
use specgen::experimental::spectral::{
    Correction, FrameScheme, Order, Strata, generate_frames_with,
};
use specgen::judge::Observer;
use specgen::judge::{SceneSet, medium_offsets};
use specgen::{Config, Method, Spectral};

const FRAMES: [usize; 5] = [1, 4, 16, 64, 256];

/// The flags `frames` reads.
pub(crate) const FLAGS: &[(&str, Kind)] = &[("n", Kind::Value), ("scene", Kind::Value)];

pub(crate) fn run(_modes: &[String], flags: &Flags) -> Result<(), String> {
    let sizes: Vec<usize> = flags.list("n", vec![4, 8, 16])?;
    let set = flags.choice("scene", &SCENES, SceneSet::Training)?;
    let base = Config {
        material: Material::find("N-BK7").ok(),
        ..Config::spectral(4)
    };
    let observer = Observer::default();
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let offsets = medium_offsets(medium, &base.reference_line.lines());
    let scene = scene(set);
    let truths = truths(&scene, &observer, &offsets);
    for &n in &sizes {
        let limit = specgen::experimental::spectral::per_nanometre(&Config {
            samples: n,
            ..base.clone()
        })
        .expect("valid");
        let one = std::slice::from_ref(&limit);
        println!(
            "per-nanometre limit: {}",
            truths
                .iter()
                .map(|t| format!("{:.3}", t.score(&scene, one).mean))
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
    let mut schemes = vec![FrameScheme::FIXED];
    for strata in if std::env::var("QUICK").is_ok() {
        vec![]
    } else {
        vec![Strata::Sensitivity, Strata::Width]
    } {
        for order in Order::ALL {
            for correction in [
                Correction::Right,
                Correction::Left,
                Correction::Shared,
                Correction::Others,
                Correction::Neighbours,
            ] {
                schemes.push(FrameScheme {
                    strata,
                    order,
                    correction,
                });
            }
        }
    }
    println!(
        "training scene, N-BK7; mean CIEDE2000 of the M-frame average at 8 px, M = {FRAMES:?}; \
         M = 256 at 2 and 32 px; worst p99 and max ratio to M = 1; monotone; flicker of 16 at 8 px"
    );
    let mut ranked = Vec::new();
    for scheme in &schemes {
        let mut score = 0.0;
        let mut lines = Vec::new();
        for &n in &sizes {
            let mut means = [[0.0; FRAMES.len()]; 3];
            let mut worst: f64 = 0.0;
            let mut single = Vec::new();
            let mut flicker = 0.0;
            for (k, &m) in FRAMES.iter().enumerate() {
                let config = Config {
                    samples: n,
                    method: Method::Spectral(Spectral {
                        frames: m,
                        ..Spectral::default()
                    }),
                    ..base.clone()
                };
                let frames = generate_frames_with(&config, *scheme).expect("valid");
                for (s, truth) in truths.iter().enumerate() {
                    let stats = truth.score(&scene, &frames);
                    means[s][k] = stats.mean;
                    if m == 1 {
                        single.push(stats);
                    } else {
                        worst = worst
                            .max(stats.p99 / single[s].p99)
                            .max(stats.max / single[s].max);
                    }
                }
                if m == 16 {
                    flicker = truths[1].flicker(&scene, &frames).mean;
                }
            }
            let monotone = means.iter().all(|c| c.windows(2).all(|p| p[1] < p[0]));
            for s in 0..3 {
                score += (means[s][2].ln() + means[s][4].ln()) / (6.0 * sizes.len() as f64);
            }
            lines.push(format!(
                "  N = {n:>2}: {}  | 2 px {:.3} 32 px {:.3} | worst {:.2} | {} | flicker {:.3}",
                means[1].map(|v| format!("{v:.3}")).join(" "),
                means[0][4],
                means[2][4],
                worst,
                if monotone { "monotone" } else { "NOT monotone" },
                flicker
            ));
        }
        println!("{scheme:?}: score {:.4}", score.exp());
        for l in &lines {
            println!("{l}");
        }
        ranked.push((score, *scheme));
    }
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    println!("ranking (geometric mean of the 16- and 256-frame means over N and spreads):");
    for (score, scheme) in ranked {
        println!("  {:.4}  {scheme:?}", score.exp());
    }
    Ok(())
}
