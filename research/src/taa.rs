//! Measure the temporal-sequence schemes and set tiles through `specgen eval
//! --taa`'s engine model on the training scene.
//!
//! ```sh
//! cargo run -p specgen-research --release -- taa            # N = 4 and 8, M = 16
//! cargo run -p specgen-research --release -- taa --scene judging --strata sensitivity \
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
//! cargo run -p specgen-research --release -- taa --strata sensitivity --orders golden \
//!     --tiles lattice --corrections fixed,right,left,shared,others,neighbours,mean
//! ```

use crate::common::{SCENES, means, scene, sequence_config, truths};
use crate::flags::{Flags, Kind};
use specgen::Choice;
use specgen::Config;
use specgen::Material;
use specgen::experimental::spectral::{
    Correction, FrameScheme, Order, Strata, generate_frames_with,
};
use specgen::interleave::{Interleave, Pattern};
use specgen::judge::Observer;
use specgen::judge::TaaOptions;
use specgen::judge::experimental::Model;
use specgen::judge::{SceneSet, medium_offsets};

const SETS: usize = 16;

/// The comma-separated values of `--name` among `all` (by their names, any
/// case), or `unset`.
fn list<T: Copy + std::fmt::Debug>(
    flags: &Flags,
    name: &str,
    all: &[T],
    unset: &[T],
) -> Result<Vec<T>, String> {
    let Some(wanted) = flags.all(name).last() else {
        return Ok(unset.to_vec());
    };
    wanted
        .split(',')
        .map(|w| {
            all.iter()
                .find(|t| format!("{t:?}").eq_ignore_ascii_case(w))
                .copied()
                .ok_or_else(|| format!("`--{name} {w}`: expected one of {all:?}"))
        })
        .collect()
}

/// The flags `taa` reads.
pub(crate) const FLAGS: &[(&str, Kind)] = &[
    ("scene", Kind::Value),
    ("strata", Kind::Value),
    ("orders", Kind::Value),
    ("tiles", Kind::Value),
    ("corrections", Kind::Value),
];

pub(crate) fn run(_modes: &[String], flags: &Flags) -> Result<(), String> {
    let scene_set = flags.choice("scene", &SCENES, SceneSet::Training)?;
    let stratas = list(flags, "strata", &Strata::ALL, &Strata::ALL)?;
    let orders = list(flags, "orders", &Order::ALL, &Order::ALL)?;
    let patterns = list(flags, "tiles", Pattern::ALL, &[Pattern::Bayer])?;
    let corrections = list(
        flags,
        "corrections",
        Correction::ALL,
        &[FrameScheme::DEFAULT.correction],
    )?;
    let medium = Material::find("N-BK7").expect("N-BK7 is catalogued");
    let base = Config {
        material: Some(medium),
        ..Config::spectral(4)
    };
    let observer = Observer::default();
    let offsets = medium_offsets(medium, &base.reference_line.lines());
    let scene = scene(scene_set);
    let truths = truths(&scene, &observer, &offsets);
    let models: Vec<Model> = truths
        .iter()
        .map(|t| Model::new(&scene, &observer, &offsets, t, TaaOptions::default()))
        .collect();
    let mut ranked = Vec::new();
    for &strata in &stratas {
        for &order in &orders {
            // Ign and r2 need 64 rows where the 8×8 Bayer tile needs 8: only the
            // Bayer tile unless `--tiles` says otherwise (`lattice` fits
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
                    let config = sequence_config(n, SETS);
                    let frames = generate_frames_with(&config, scheme).expect("valid");
                    let settled: Vec<_> = models.iter().map(|m| m.settle(&frames, &tile)).collect();
                    score += settled.iter().map(|s| s.error.mean.ln()).sum::<f64>() / 6.0;
                    line += &format!(
                        "  N = {n}: {} flicker {:.3} box {:.3}",
                        means(&settled),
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
    Ok(())
}
