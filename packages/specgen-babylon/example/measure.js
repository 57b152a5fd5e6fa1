// @ts-check
// The Babylon.js measurements of docs/engines.md, in Babylon's own renderer
// (WebGL2 or WebGPU): each configuration renders the scene to a float target
// (no tone mapping, no image processing, linear sRGB) and is compared per
// pixel, with CIEDE2000, against a dense spectral render of the same scene
// through the same plugin (401 samples, one matrix per nanometre). Only
// pixels behind a prism count, per dispersion column. GPU time per frame is
// the wall time of finished renders, each configuration timed in turn in the
// same rounds, as a ratio to stock Babylon as loaded from glTF.
import { Color3 } from '@babylonjs/core/Maths/math.color.js';
import { TAARenderingPipeline } from '@babylonjs/core/PostProcesses/RenderPipeline/Pipelines/taaRenderingPipeline.js';
import { generate } from 'specgen';
import { deltaE2000, patches } from 'specgen/judge';
import { applySpecgen, specgenOf } from '../index.js';
import { DISPERSIONS, IORS, buildScene, makeEngine, read, ready, unlit } from './scene.js';

// Babylon spreads 0.04 · D · (ior − 1) per side for subSurface.dispersion D;
// glTF 0.025 · d · (ior − 1) for dispersion d. Stock "glTF-correct" sets
// D = 0.625 d; "as loaded" keeps the loader's D = 20 / d.
export const CONFIGS = [
  { name: 'Babylon stock, as loaded from glTF (D = 20/d)', stock: (d) => 20 / d },
  { name: 'Babylon stock, glTF-correct spread (D = 0.625 d)', stock: (d) => 0.625 * d },
  { name: 'specgen default (Filament constants)', options: {} },
  { name: 'spectral N=4', options: { n: 4, method: 'spectral' } },
  { name: 'spectral N=8', options: { n: 8, method: 'spectral' } },
  { name: 'spectral N=16', options: { n: 16, method: 'spectral' } },
  { name: 'spectral N=4, 16 frames, frame mean', options: { n: 4, method: 'spectral', frames: 16 }, frames: 16 },
];
export const DENSE = { n: 401, method: 'spectral' };
export const TIMING_BASE = CONFIGS[1].name;

/** Every prism back to stock Babylon with D = abbe(d) for its column's glTF dispersion d. */
export function setStock(world, abbe) {
  world.prisms.forEach((row) =>
    row.forEach((prism, column) => {
      specgenOf(prism.material)?.dispose();
      prism.material.subSurface.dispersion = abbe(DISPERSIONS[column]);
    }),
  );
}

/** Every prism to `table`, spread by its column's glTF dispersion (subSurface.dispersion = 20 / d, as loaded). */
export function setTable(world, table) {
  world.prisms.forEach((row) =>
    row.forEach((prism, column) => {
      prism.material.subSurface.dispersion = 20 / DISPERSIONS[column];
      applySpecgen(prism.material, table);
    }),
  );
}

export function setFrame(world, frame) {
  for (const prism of world.prisms.flat()) specgenOf(prism.material)?.setFrame(frame);
}

/** The mean of `frames` renders, frame f with set f (a converged TAA history without jitter). */
export async function render(world, frames = 1) {
  if (frames === 1) return read(world);
  const sum = new Float32Array((await read(world)).length);
  for (let f = 0; f < frames; f++) {
    setFrame(world, f);
    (await read(world)).forEach((v, i) => (sum[i] += v / frames));
  }
  setFrame(world, 0);
  return sum;
}

/** Per pixel, the dispersion column of the prism in front (-1: none). */
export async function columns(world) {
  const saved = world.prisms.map((row) => row.map((p) => p.material));
  world.wall.isVisible = false;
  world.prisms.forEach((row) =>
    row.forEach((p, column) => (p.material = unlit(`column-${column}`, world.scene, null, new Color3((column + 1) / 8, 0, 0)))),
  );
  const px = await read(world);
  world.prisms.forEach((row, r) => row.forEach((p, c) => (p.material.dispose(), (p.material = saved[r][c]))));
  world.wall.isVisible = true;
  const out = new Int8Array(px.length / 4);
  for (let i = 0; i < out.length; i++) out[i] = Math.round(px[4 * i] * 8) - 1;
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

// Milliseconds per finished frame: `renders` frames, then one 1-pixel read
// that waits for them.
async function time(world, renders) {
  const start = performance.now();
  for (let i = 0; i < renders; i++) world.scene.render();
  await world.output.readPixels(0, 0, null, true, false, 0, 0, 1, 1);
  return (performance.now() - start) / renders;
}

// Lets the page answer (DevTools, input) between long renders.
const breathe = () => new Promise((resolve) => setTimeout(resolve, 0));

async function configure(world, c) {
  if (c.stock) setStock(world, c.stock);
  else setTable(world, c.table);
  await ready(world.scene);
}

export async function measure({ size = 256, rounds = 5, renders = 4, backend = 'webgl2', flat = false } = {}) {
  const engine = await makeEngine(size, backend);
  const world = buildScene(engine, patches(), size, { flat });
  const mask = await columns(world);
  setTable(world, generate(DENSE));
  const truth = await render(world);
  const results = [];
  for (const c of CONFIGS) {
    await breathe();
    const entry = { ...c, table: c.options && generate(c.options) };
    await configure(world, entry);
    const image = await render(world, c.frames ?? 1);
    results.push({ ...entry, ...score(truth, image, mask), image, ms: [] });
  }
  for (let round = 0; round < rounds; round++) {
    for (const r of results) {
      await breathe();
      await configure(world, r);
      await time(world, 1);
      r.ms.push(await time(world, renders));
    }
  }
  const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
  const base = median(results.find((r) => r.name === TIMING_BASE).ms);
  return {
    engine,
    world,
    truth,
    mask,
    results: results.map((r) => ({
      name: r.name,
      byColumn: r.byColumn,
      all: r.all,
      msPerFrame: median(r.ms),
      gpuRatio: median(r.ms) / base,
      image: r.image,
    })),
    iors: IORS,
    dispersions: DISPERSIONS,
    size,
    backend,
    flat,
    babylon: /** @type {any} */ (engine.constructor).Version,
  };
}

// Under Babylon's TAARenderingPipeline (16 samples, blend factor 0.05, its
// sub-pixel jitter), `frames` frames are rendered and the last one read; the
// table's frame counter advances with the pipeline's frames. The truth is the
// dense table through the same pipeline and clamp setting.
export const TAA_CONFIGS = [
  { name: 'spectral N=4, TAA', options: { n: 4, method: 'spectral' } },
  { name: 'spectral N=8, TAA', options: { n: 8, method: 'spectral' } },
  { name: 'spectral N=4 × 16 sets, interleaved, TAA', options: { n: 4, method: 'spectral', frames: 16 } },
];

export async function measureTaa({ size = 96, frames = 64, backend = 'webgl2' } = {}) {
  const engine = await makeEngine(size, backend);
  const world = buildScene(engine, patches(), size);
  const mask = await columns(world);
  // `frames` frames of `table` through a fresh pipeline; the last one is read.
  const converge = async (table, clamp) => {
    setTable(world, table);
    await ready(world.scene);
    const taa = new TAARenderingPipeline('taa', world.scene, [world.camera]);
    taa.samples = 16;
    taa.clampHistory = clamp;
    taa.disableOnCameraMove = false;
    for (let f = 0; f < frames; f++) {
      await breathe();
      setFrame(world, f);
      await ready(world.scene);
      world.scene.render();
      // Waits for the frame without blocking the page (the dense table is slow).
      await world.output.readPixels(0, 0, null, true, false, 0, 0, 1, 1);
    }
    const image = await read(world);
    taa.dispose();
    return image;
  };
  const out = [];
  const dense = generate(DENSE);
  for (const clamp of [false, true]) {
    // The truth through the same pipeline, so that its jitter and blend
    // cancel: what is left is the table's.
    const truth = await converge(dense, clamp);
    for (const c of TAA_CONFIGS) {
      const image = await converge(generate(c.options), clamp);
      out.push({ name: c.name, clamp, ...score(truth, image, mask) });
    }
  }
  return { results: out, size, frames, backend };
}

/** An 8-bit sRGB PNG of linear images side by side (data: URL). */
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
