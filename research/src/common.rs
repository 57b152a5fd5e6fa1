//! What every search shares: the spreads it judges at and the scenes it judges on.

use specgen::experimental::spectral::{Correction, FrameScheme, Order};
use specgen::judge::Observer;
use specgen::judge::Settled;
use specgen::judge::experimental::Scene;
use specgen::judge::experimental::Truth;
use specgen::judge::{DEFAULT_PATCH_PX, SceneSet};
use specgen::{Config, Material, Method, Spectral};

/// The F–C spreads every search judges at, pixels: `specgen eval`'s own.
pub(crate) use specgen::judge::eval::SPREADS_PX as SPREADS;

/// The scenes by the names `--scene` takes.
pub(crate) const SCENES: [(&str, SceneSet); 2] = [
    ("training", SceneSet::Training),
    ("judging", SceneSet::Judging),
];

/// `specgen eval`'s scene built from `set`'s spectra.
pub(crate) fn scene(set: SceneSet) -> Scene {
    Scene::standard(set, DEFAULT_PATCH_PX)
}

/// The spectral render of `scene` through `medium` at each of [`SPREADS`].
pub(crate) fn truths(scene: &Scene, observer: &Observer, medium: &[f64]) -> Vec<Truth> {
    SPREADS
        .iter()
        .map(|&s| Truth::new(scene, observer, medium, s))
        .collect()
}

/// The plain Golden sequence with the Others correction, the one the figures
/// in docs/spectral.md were measured with and the fitted orders were searched
/// from (the default moves it and mixes its correction for an engine's TAA:
/// `strata`, `taa`).
pub(crate) const PLAIN: FrameScheme = FrameScheme {
    order: Order::Golden,
    correction: Correction::Others,
    ..FrameScheme::DEFAULT
};

/// The medium every search refracts through.
pub(crate) fn medium() -> &'static Material {
    Material::find("N-BK7").expect("N-BK7 is catalogued")
}

/// N spectral bins through [`medium`], with `frames` frames.
pub(crate) fn sequence_config(n: usize, frames: usize) -> Config {
    Config {
        material: Some(medium()),
        samples: n,
        method: Method::Spectral(Spectral {
            frames,
            ..Spectral::default()
        }),
        ..Config::spectral(n)
    }
}

/// The mean errors of `settled`, one per spread: "a / b / c".
pub(crate) fn means(settled: &[Settled]) -> String {
    settled
        .iter()
        .map(|s| format!("{:.3}", s.error.mean))
        .collect::<Vec<_>>()
        .join(" / ")
}
