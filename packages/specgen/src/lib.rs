//! specgen for JavaScript: the table command of the command line, compiled to
//! WebAssembly. `index.js` beside this crate turns an options object into the
//! `(key, value)` pairs read here and parses the JSON; the flags, their
//! checks and every refusal's wording are the command line's own
//! ([`specgen::cli::options`]).

use specgen::cli::{TableRequest, describe, options};
use specgen::emit::write_frames;
use specgen::judge::difference::ciede2000;
use specgen::judge::preview::{Picture, input};
use specgen::judge::scene::SceneSet;
use specgen::judge::truth::Observer;
use specgen::{ColourSpace, Xyz};
use wasm_bindgen::prelude::*;

/// What `specgen` prints for these flags (`keys[i]` = `values[i]`, keys the
/// long flags without dashes), or the line it prints after `specgen: ` when
/// it refuses them.
pub fn table_text(keys: &[String], values: &[String]) -> Result<String, String> {
    if keys.len() != values.len() {
        return Err(format!(
            "{} option names for {} values",
            keys.len(),
            values.len()
        ));
    }
    let request: TableRequest = options(keys.iter().zip(values))?;
    if request.output.is_some() {
        return Err(
            "invalid --output: generate and emit return the table instead of writing a file".into(),
        );
    }
    let frames = specgen::generate_frames(&request.config).map_err(|e| describe(&e))?;
    let mut out = Vec::new();
    write_frames(&frames, request.format, request.options, &mut out)
        .map_err(|e| format!("cannot write the table: {e}"))?;
    String::from_utf8(out).map_err(|e| format!("cannot write the table: {e}"))
}

/// [`table_text`] for JavaScript: a refusal is thrown as an `Error` whose
/// message is the command line's line.
#[wasm_bindgen(js_name = tableText)]
pub fn table_text_js(keys: Vec<String>, values: Vec<String>) -> Result<String, JsError> {
    table_text(&keys, &values).map_err(|e| JsError::new(&e))
}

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
