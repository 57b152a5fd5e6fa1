// @ts-check
// specgen for JavaScript: dispersion tables from the specgen library compiled
// to WebAssembly. One ES module for browsers and Node >= 18: the .wasm is
// fetched beside this file in a browser and read from disk under Node. The
// judging helpers are the `specgen/judge` entry (judge.js), a module of its own.
import init, { tableText } from './wasm/specgen_js.js';

const wasmUrl = new URL('./wasm/specgen_js_bg.wasm', import.meta.url);

// fetch() cannot read file: URLs in Node, so the bytes are read from disk there.
await init({
  module_or_path:
    wasmUrl.protocol === 'file:'
      ? await (await import('node:fs/promises')).readFile(wasmUrl)
      : wasmUrl,
});

// The flags as the command line takes them: `{ n: 8, snippet: true }` is
// `--n=8 --snippet`. undefined leaves a flag out, as an absent key does.
/**
 * @param {import('./index.js').Options} options
 * @param {string | undefined} format
 * @returns {[string[], string[]]}
 */
function pairs(options, format) {
  if (options === null || typeof options !== 'object' || Array.isArray(options)) {
    throw new TypeError('specgen options must be an object keyed by the long flags, e.g. { n: 8 }');
  }
  const keys = [];
  const values = [];
  for (const [key, value] of Object.entries(options)) {
    if (value === undefined) continue;
    if (!['string', 'number', 'boolean'].includes(typeof value)) {
      throw new TypeError(`specgen option ${key} takes a string, number or boolean, not ${value === null ? 'null' : typeof value}`);
    }
    keys.push(key);
    values.push(String(value));
  }
  if (format !== undefined) {
    // The last of a key given twice wins, as on the command line.
    keys.push('format');
    values.push(String(format));
  }
  return [keys, values];
}

/**
 * @param {import('./index.js').Options} options
 * @param {string | undefined} format
 */
function run(options, format) {
  // A refusal is thrown by the wasm side as an Error with the command line's line.
  return tableText(...pairs(options, format));
}

/** The table as `specgen ... -f json` prints it, parsed. */
export function generate(options = {}) {
  return JSON.parse(run(options, 'json'));
}

/** The text `specgen ... -f FORMAT` prints (without a format: options.format, else the command line's default). */
export function emit(options = {}, format = undefined) {
  return run(options, format);
}
