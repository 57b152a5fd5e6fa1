// @ts-check
// Small helpers over the page's elements.

/**
 * The page's element with `id`; the page has every id the modules ask for.
 * @param {string} id
 * @returns {HTMLElement}
 */
export const $ = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/**
 * The page's form control with `id`.
 * @param {string} id
 * @returns {HTMLInputElement}
 */
export const input = (id) => /** @type {HTMLInputElement} */ (document.getElementById(id));

/**
 * The page's canvas with `id`.
 * @param {string} id
 * @returns {HTMLCanvasElement}
 */
export const canvas = (id) => /** @type {HTMLCanvasElement} */ (document.getElementById(id));

/** @returns {Promise<void>} after the next animation frame */
export const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));

/** Longest part of an address key the page quotes, as the library cuts values. */
const QUOTED_CHARS = 40;

/**
 * `text` cut to QUOTED_CHARS characters.
 * @param {string} text
 */
export function cut(text) {
  const chars = [...text];
  return chars.length <= QUOTED_CHARS ? text : `${chars.slice(0, QUOTED_CHARS).join('')}…`;
}

/**
 * Show `text` in element `id`, hidden when there is none.
 * @param {string} id
 * @param {string | null} text
 */
export function show(id, text) {
  const el = $(id);
  el.textContent = text ?? '';
  el.hidden = !text;
}

/**
 * @param {HTMLCanvasElement} target
 * @param {Uint8Array} rgba
 * @param {number} width
 * @param {number} height
 */
export function putImage(target, rgba, width, height) {
  target.width = width;
  target.height = height;
  const context = /** @type {CanvasRenderingContext2D} */ (target.getContext('2d'));
  context.putImageData(new ImageData(new Uint8ClampedArray(rgba), width, height), 0, 0);
}

/**
 * The progress line, hidden with `null`.
 * @param {string | null} text
 */
export function progress(text) {
  $('progress').hidden = !text;
  $('progress-text').textContent = text ?? '';
}

/** @param {number} n */
export function bytes(n) {
  return n < 1024 * 1024 ? `${(n / 1024).toFixed(1)} kB` : `${(n / 1024 / 1024).toFixed(1)} MB`;
}

/** The pending clear of each feedback element. */
const feedbackTimers = new WeakMap();

/**
 * Copy `text` and say so beside the button; a refusal by the browser is
 * said too, never thrown.
 * @param {string} text
 * @param {string} feedbackId
 */
export async function copyText(text, feedbackId) {
  const fb = $(feedbackId);
  let ok = false;
  try {
    if (!navigator.clipboard) throw new Error('no clipboard');
    await navigator.clipboard.writeText(text);
    ok = true;
  } catch {
    ok = false;
  }
  fb.textContent = ok ? 'copied' : 'copy refused by the browser: select the text and copy it by hand';
  fb.classList.toggle('failed', !ok);
  fb.dataset.result = ok ? 'copied' : 'failed';
  clearTimeout(feedbackTimers.get(fb));
  feedbackTimers.set(fb, setTimeout(() => { fb.textContent = ''; }, 4000));
}

/**
 * Offer `data` as a file named `name`.
 * @param {Uint8Array} data
 * @param {string} type
 * @param {string} name
 */
export function download(data, type, name) {
  const a = document.createElement('a');
  // The library's bytes are a copy in an ArrayBuffer of their own.
  a.href = URL.createObjectURL(new Blob([/** @type {Uint8Array<ArrayBuffer>} */ (data)], { type }));
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 0);
}
