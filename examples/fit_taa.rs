//! Measure the temporal-sequence schemes and set tiles through `specgen eval
//! --taa`'s engine model on the training scene.
//!
//! ```sh
//! cargo run --release --example fit_taa            # N = 4 and 8, M = 16
//! cargo run --release --example fit_taa -- --scene judging --strata sensitivity \
//!     --orders golden,shared --tiles bayer,lattice
//! ```
//!
//! For every stratum cut and order (with the default correction, or each of
//! `--corrections`), with the 8×8 Bayer tile (or those of `--tiles`), it
//! prints the mean CIEDE2000 of the settled output at 2 / 8 / 32 px (α = 0.1,
//! variance clipping γ = 1, no jitter), the output's flicker at 8 px and the
//! box average at 8 px; the score that ranks them is the mean over N and
//! spreads of log(mean).
//!
//! ```sh
//! cargo run --release --example fit_taa -- --strata sensitivity --orders golden \
//!     --tiles lattice --corrections fixed,right,left,shared,others,neighbours,mean
//! ```

use specgen::Choice;
use specgen::Material;
use specgen::experimental::spectral::{
    Correction, FrameScheme, Order, Strata, generate_frames_with,
};
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::scene::{DEFAULT_PATCH_PX, Scene, SceneSet, medium_offsets};
use specgen::judge::taa::{Model, TaaOptions};
use specgen::judge::truth::{Observer, Truth};
use specgen::{Config, Method, Spectral};

const SPREADS: [f64; 3] = [2.0, 8.0, 32.0];
const SETS: usize = 16;

/// The comma-separated values of `--flag` among `all`, or `unset`.
fn list<T: Copy + std::fmt::Debug>(args: &[String], flag: &str, all: &[T], unset: &[T]) -> Vec<T> {
    let Some(at) = args.iter().position(|a| a == flag) else {
        return unset.to_vec();
    };
    let wanted = args.get(at + 1).expect("a value after the flag");
    wanted
        .split(',')
        .map(|w| {
            *all.iter()
                .find(|t| format!("{t:?}").eq_ignore_ascii_case(w))
                .unwrap_or_else(|| panic!("{flag} {w}: one of {all:?}"))
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let scenes = [SceneSet::Training, SceneSet::Judging];
    let scene_set = list(&args, "--scene", &scenes, &scenes[..1])[0];
    let stratas = list(&args, "--strata", &Strata::ALL, &Strata::ALL);
    let orders = list(&args, "--orders", &Order::ALL, &Order::ALL);
    let patterns = list(&args, "--tiles", Pattern::ALL, &[Pattern::Bayer]);
    let corrections = list(
        &args,
        "--corrections",
        Correction::ALL,
        &[FrameScheme::DEFAULT.correction],
    );
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let base = Config {
        material: Some(medium),
        ..Config::spectral(4)
    };
    let observer = Observer::default();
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
    let mut ranked = Vec::new();
    for &strata in &stratas {
        for &order in &orders {
            // Ign and r2 need 64 rows where the 8×8 Bayer tile needs 8: only the
            // Bayer tile unless `--tiles` says otherwise (`fit_lattice` fits
            // the lattice tile).
            for (&pattern, &correction) in patterns
                .iter()
                .flat_map(|p| corrections.iter().map(move |c| (p, c)))
            {
                let scheme = FrameScheme {
                    strata,
                    order,
                    correction,
                };
                let tile = Interleave::pattern(pattern, SETS);
                let mut score = 0.0;
                let mut line = format!("{strata:?} {order:?} {correction:?} {}:", pattern.name());
                for n in [4, 8] {
                    let config = Config {
                        samples: n,
                        method: Method::Spectral(Spectral {
                            frames: SETS,
                            ..Spectral::default()
                        }),
                        ..base.clone()
                    };
                    let frames = generate_frames_with(&config, scheme).expect("valid");
                    let settled: Vec<_> = models.iter().map(|m| m.settle(&frames, &tile)).collect();
                    score += settled.iter().map(|s| s.error.mean.ln()).sum::<f64>() / 6.0;
                    line += &format!(
                        "  N = {n}: {} flicker {:.3} box {:.3}",
                        settled
                            .iter()
                            .map(|s| format!("{:.3}", s.error.mean))
                            .collect::<Vec<_>>()
                            .join(" / "),
                        settled[1].flicker.mean,
                        truths[1].score(&scene, &frames).mean,
                    );
                }
                println!("{line}  score {score:.4}");
                ranked.push((score, line));
            }
        }
    }
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    println!("best: {}", ranked[0].1);
}
