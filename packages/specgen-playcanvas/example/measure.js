// @ts-check
// The PlayCanvas measurements of docs/engines.md, in PlayCanvas's own
// renderer (WebGL2 or WebGPU): each configuration renders the scene to a
// float target (no tone mapping, no gamma, linear sRGB) and is compared per
// pixel, with CIEDE2000, against a dense spectral render of the same scene
// through the same patch (401 samples, one matrix per nanometre). Only
// pixels behind a prism count, per dispersion column. GPU time per frame is
// the wall time of finished renders, each configuration timed in turn in the
// same rounds, as a ratio to stock PlayCanvas.
import { generate } from 'specgen';
import { deltaE2000, patches } from 'specgen/judge';
import { applySpecgen, specgenOf } from '../index.js';
import { DISPERSIONS, IORS, buildScene, makeApp, materialOf, read, setMaterial, unlit } from './scene.js';

// glTF's three samples: channel i from sample i at offsets -1/2, 0, +1/2
// (red at the lower IOR), what three.js and the glTF Sample Viewer draw.
const diag = (c) => [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === c && k === c ? 1 : 0)));
const GLTF = { samples: [-0.5, 0, 0.5].map((offset, i) => ({ offset, matrix: diag(i) })) };

export const CONFIGS = [
  { name: 'PlayCanvas (stock, as it renders)', table: null },
  { name: "glTF's 3 samples (red least)", table: GLTF },
  { name: 'specgen default (Filament constants)', options: {} },
  { name: 'spectral N=4', options: { n: 4, method: 'spectral' } },
  { name: 'spectral N=8', options: { n: 8, method: 'spectral' } },
  { name: 'spectral N=16', options: { n: 16, method: 'spectral' } },
  { name: 'spectral N=4, 16 frames, frame mean', options: { n: 4, method: 'spectral', frames: 16 }, frames: 16 },
];
export const DENSE = { n: 401, method: 'spectral' };

/** Every prism to `table` (null: stock PlayCanvas). */
export function setTable(world, table) {
  for (const prism of world.prisms.flat()) {
    const material = materialOf(prism);
    if (table) applySpecgen(material, table, world.device);
    else specgenOf(material)?.dispose();
  }
}

export function setFrame(world, frame) {
  for (const prism of world.prisms.flat()) specgenOf(materialOf(prism))?.setFrame(frame);
}

/** The mean of `frames` renders, frame f with set f (a converged TAA history without jitter). */
export async function render(world, frames = 1) {
  if (frames === 1) return read(world);
  const sum = new Float32Array(world.size * world.size * 4);
  for (let f = 0; f < frames; f++) {
    setFrame(world, f);
    (await read(world)).forEach((v, i) => (sum[i] += v / frames));
  }
  setFrame(world, 0);
  return sum;
}

// Column colours whose values survive PlayCanvas's sRGB-to-linear colour
// conversion (0 and 1 only).
const COLUMN_RGB = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]];

/** Per pixel, the dispersion column of the prism in front (-1: none). */
export async function columns(world) {
  const saved = world.prisms.map((row) => row.map(materialOf));
  world.wall.enabled = false;
  world.prisms.forEach((row) => row.forEach((p, column) => setMaterial(p, unlit(null, COLUMN_RGB[column]))));
  const px = await read(world);
  world.prisms.forEach((row, r) => row.forEach((p, c) => (materialOf(p).destroy(), setMaterial(p, saved[r][c]))));
  world.wall.enabled = true;
  const out = new Int8Array(px.length / 4);
  for (let i = 0; i < out.length; i++) {
    const bits = [0, 1, 2].map((c) => px[4 * i + c] > 0.5);
    out[i] = COLUMN_RGB.findIndex((rgb) => rgb.every((v, c) => (v > 0.5) === bits[c]));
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

/** ΔE statistics of `image` against `truth`, over the prisms, per column and over all. */
export function score(truth, image, mask) {
  const de = deltaE2000(truth, image);
  const byColumn = {};
  DISPERSIONS.forEach((d, c) => (byColumn[d] = stats(Array.from(de).filter((_, i) => mask[i] === c))));
  return { byColumn, all: stats(Array.from(de).filter((_, i) => mask[i] >= 0)) };
}

// Milliseconds per finished frame: `renders` frames, then a 1-pixel read
// that waits for them.
async function time(world, renders) {
  const start = performance.now();
  for (let i = 0; i < renders; i++) world.app.render();
  await world.color.read(0, 0, 1, 1, { renderTarget: world.target, immediate: true });
  return (performance.now() - start) / renders;
}

// Lets the page answer (DevTools, input) between long renders.
const breathe = () => new Promise((resolve) => setTimeout(resolve, 0));

export async function measure({ size = 256, rounds = 5, renders = 4, backend = 'webgl2' } = {}) {
  const world = buildScene(await makeApp(size, backend), patches());
  const mask = await columns(world);
  setTable(world, generate(DENSE));
  const truth = await render(world);
  const results = [];
  for (const c of CONFIGS) {
    await breathe();
    const table = c.options ? generate(c.options) : c.table;
    setTable(world, table);
    const image = await render(world, c.frames ?? 1);
    results.push({ name: c.name, table, ...score(truth, image, mask), image, ms: [] });
  }
  for (let round = 0; round < rounds; round++) {
    for (const r of results) {
      await breathe();
      setTable(world, r.table);
      await time(world, 1);
      r.ms.push(await time(world, renders));
    }
  }
  const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
  const stock = median(results[0].ms);
  return {
    world,
    truth,
    results: results.map((r) => ({
      name: r.name,
      byColumn: r.byColumn,
      all: r.all,
      msPerFrame: median(r.ms),
      gpuRatio: median(r.ms) / stock,
      image: r.image,
    })),
    iors: IORS,
    dispersions: DISPERSIONS,
    size,
    backend,
  };
}

/** An 8-bit sRGB PNG of linear images side by side (data: URL); `bottomFirst`: WebGL2's read order. */
export function picture(images, size, bottomFirst = true) {
  const canvas = document.createElement('canvas');
  canvas.width = size * images.length;
  canvas.height = size;
  const g = canvas.getContext('2d');
  const out = g.createImageData(canvas.width, size);
  const encode = (v) => {
    const c = Math.min(Math.max(v, 0), 1);
    return 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
  };
  images.forEach((img, k) => {
    for (let y = 0; y < size; y++) {
      for (let x = 0; x < size; x++) {
        const src = ((bottomFirst ? size - 1 - y : y) * size + x) * 4;
        const dst = (y * canvas.width + k * size + x) * 4;
        for (let ch = 0; ch < 3; ch++) out.data[dst + ch] = encode(img[src + ch]);
        out.data[dst + 3] = 255;
      }
    }
  });
  g.putImageData(out, 0, 0);
  return canvas.toDataURL('image/png');
}
