// @ts-check
// What the model-viewer and GLTFLoader checks share: 8-bit canvas pixels as
// linear values, masks of where the prisms are, and ΔE2000 statistics.
import { deltaE2000 } from 'specgen/judge';

/** Linear sRGB RGBA floats of 8-bit sRGB RGBA pixels. */
export function linear(bytes) {
  const out = new Float32Array(bytes.length);
  for (let i = 0; i < bytes.length; i++) {
    const c = bytes[i] / 255;
    out[i] = i % 4 === 3 ? c : c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  }
  return out;
}

/** The largest difference over the colour channels. */
export function maxDiff(a, b) {
  let m = 0;
  for (let i = 0; i < a.length; i++) if (i % 4 !== 3) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/** Per pixel, whether `a` and `b` differ in a colour channel. */
export function differs(a, b) {
  const out = new Uint8Array(a.length / 4);
  for (let i = 0; i < out.length; i++) {
    for (let c = 0; c < 3; c++) if (a[4 * i + c] !== b[4 * i + c]) out[i] = 1;
  }
  return out;
}

export function stats(values) {
  if (values.length === 0) return { mean: 0, p99: 0, max: 0, pixels: 0 };
  const sorted = Float64Array.from(values).sort();
  const mean = sorted.reduce((a, b) => a + b, 0) / sorted.length;
  const p99 = sorted[Math.min(sorted.length - 1, Math.floor(0.99 * sorted.length))];
  return { mean, p99, max: sorted[sorted.length - 1], pixels: sorted.length };
}

/**
 * ΔE2000 statistics of `image` against `truth` (linear RGBA floats) over the
 * pixels of each mask (`{ name: Uint8Array }`) and over all of them.
 */
export function score(truth, image, masks) {
  const de = deltaE2000(truth, image);
  const byColumn = {};
  const all = [];
  for (const [name, mask] of Object.entries(masks)) {
    const values = Array.from(de).filter((_, i) => mask[i]);
    byColumn[name] = stats(values);
    all.push(...values);
  }
  return { byColumn, all: stats(all) };
}
