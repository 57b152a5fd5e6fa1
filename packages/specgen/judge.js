// @ts-check
// specgen/judge: the helpers that judge a render made elsewhere as
// `specgen eval` does, in a WebAssembly module of their own so that a page
// that only wants a table (the `specgen` entry) does not download them.
// Loaded as index.js loads its module: fetched beside this file in a
// browser, read from disk under Node.
import init, { deltaE2000 as deltaE, judgingPatches } from './wasm/specgen_judge_js.js';

const wasmUrl = new URL('./wasm/specgen_judge_js_bg.wasm', import.meta.url);

// fetch() cannot read file: URLs in Node, so the bytes are read from disk there.
await init({
  module_or_path:
    wasmUrl.protocol === 'file:'
      ? await (await import('node:fs/promises')).readFile(wasmUrl)
      : wasmUrl,
});

/**
 * Linear sRGB of the measured patches `specgen eval` judges with, a
 * Float32Array of r, g, b per patch.
 */
export function patches() {
  return judgingPatches();
}

/**
 * Per-pixel CIEDE2000 between two Float32Arrays of linear sRGB RGBA pixels
 * (what a float render target reads back), as `specgen eval` judges.
 * @param {Float32Array} truth
 * @param {Float32Array} approx
 * @returns {Float32Array}
 */
export function deltaE2000(truth, approx) {
  return deltaE(truth, approx);
}
