//! specgen for JavaScript: the table command of the command line, compiled to
//! WebAssembly. `index.js` beside this crate turns an options object into the
//! `(key, value)` pairs read here and parses the JSON; the flags, their
//! checks and every refusal's wording are the command line's own
//! ([`specgen::cli::options`]). It takes the library's feature `cli` alone:
//! neither clap nor the judge (whose helpers are the `specgen/judge` entry,
//! `judge/` beside this crate).

use specgen::cli::{TableRequest, describe, options};
use specgen::emit::write_frames;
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
