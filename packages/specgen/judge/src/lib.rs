//! specgen for JavaScript, the `specgen/judge` entry: the helpers that judge
//! a render made elsewhere as `specgen eval` does (its patches' colours and
//! CIEDE2000), compiled to WebAssembly apart from the tables (`index.js`),
//! so that a page that only wants a table does not load the judge.

use specgen::judge::Observer;
use specgen::judge::SceneSet;
use specgen::judge::ciede2000;
use specgen::judge::preview::{Picture, input};
use specgen::{ColourSpace, Xyz};
use wasm_bindgen::prelude::*;

/// Linear sRGB of the patches of `specgen eval`'s judging strip (measured
/// reflectances under the default observer and illuminant), three floats per
/// patch: the colours a scene in another renderer puts behind its glass.
#[wasm_bindgen(js_name = judgingPatches)]
pub fn judging_patches() -> Vec<f32> {
    let picture = Picture::eval(SceneSet::Judging, 1, 1, 0.0);
    input(&picture, &Observer::default())
        .pixels
        .iter()
        .flat_map(|c| c.map(|v| v as f32))
        .collect()
}

/// Per-pixel CIEDE2000 between two images of linear sRGB, four floats per
/// pixel (alpha ignored, as a float render target reads back): to XYZ by
/// sRGB's matrix (IEC 61966-2-1), CIELAB against the default observer's
/// white, as `specgen eval` and `preview` judge.
pub fn delta_e_2000(truth: &[f32], approx: &[f32]) -> Result<Vec<f32>, String> {
    if truth.len() != approx.len() || truth.len() % 4 != 0 {
        return Err(format!(
            "two RGBA images of one size, got {} and {} floats",
            truth.len(),
            approx.len()
        ));
    }
    // The rounded published sRGB → XYZ (see `SpaceMatrices::rgb_to_xyz`).
    let to_xyz = ColourSpace::Srgb.matrices().rgb_to_xyz;
    let white = Observer::default().white;
    let lab_of = |p: &[f32]| Xyz(to_xyz.apply([p[0], p[1], p[2]].map(f64::from))).to_lab(white);
    Ok(truth
        .chunks_exact(4)
        .zip(approx.chunks_exact(4))
        .map(|(t, a)| ciede2000(lab_of(t), lab_of(a)) as f32)
        .collect())
}

/// [`delta_e_2000`] for JavaScript (`Float32Array`s in and out).
#[wasm_bindgen(js_name = deltaE2000)]
pub fn delta_e_2000_js(truth: &[f32], approx: &[f32]) -> Result<Vec<f32>, JsError> {
    delta_e_2000(truth, approx).map_err(|e| JsError::new(&e))
}
