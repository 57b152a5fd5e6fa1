// The measurements of docs/engines.md, in three.js's own renderer: each
// configuration renders the scene to a float target (no tone mapping,
// linear sRGB) and is compared per pixel, with CIEDE2000, against a dense
// spectral render of the same scene through the same patch (401 samples,
// one matrix per nanometre). Only pixels behind a prism count, per
// dispersion column. GPU time per frame is the wall time of a finished
// render, each configuration timed in turn in the same rounds, as a ratio to
// stock three.js. Results go to #status as JSON.
import * as THREE from 'three';
import { generate } from 'specgen';
import { deltaE2000, patches } from 'specgen/judge';
import { applySpecgen, specgenOf } from '../index.js';
import { DISPERSIONS, IORS, buildScene } from './scene.js';

export const CONFIGS = [
  { name: 'three.js (stock)', options: null },
  { name: 'specgen default (Filament constants)', options: {} },
  { name: 'spectral N=4', options: { n: 4, method: 'spectral' } },
  { name: 'spectral N=8', options: { n: 8, method: 'spectral' } },
  { name: 'spectral N=16', options: { n: 16, method: 'spectral' } },
  { name: 'spectral N=4, 16 frames, TAA', options: { n: 4, method: 'spectral', frames: 16 }, taa: 16 },
];
export const DENSE = { n: 401, method: 'spectral' };

export function makeRenderer(size) {
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setSize(size, size);
  renderer.toneMapping = THREE.NoToneMapping;
  const target = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType });
  return { renderer, target, size };
}

export function read({ renderer, target, size }, scene, camera) {
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  const px = new Float32Array(size * size * 4);
  renderer.readRenderTargetPixels(target, 0, 0, size, size, px);
  renderer.setRenderTarget(null);
  return px;
}

/** Set every prism to `table` (null: stock three.js). */
export function setTable(prisms, table) {
  for (const prism of prisms.flat()) {
    if (table) applySpecgen(prism.material, table);
    else specgenOf(prism.material)?.dispose();
  }
}

export function setFrame(prisms, frame) {
  for (const prism of prisms.flat()) specgenOf(prism.material)?.setFrame(frame);
}

/** The frame average of `frames` renders (the engine TAA model: its converged history). */
export function render(ctx, world, frames = 1) {
  if (frames === 1) return read(ctx, world.scene, world.camera);
  const sum = new Float32Array(ctx.size * ctx.size * 4);
  for (let f = 0; f < frames; f++) {
    setFrame(world.prisms, f);
    read(ctx, world.scene, world.camera).forEach((v, i) => (sum[i] += v / frames));
  }
  setFrame(world.prisms, 0);
  return sum;
}

/** Per pixel, the dispersion column of the prism in front (-1: none). */
export function columns(ctx, world) {
  const saved = world.prisms.map((row) => row.map((p) => p.material));
  const wall = world.scene.children[0];
  wall.visible = false;
  world.prisms.forEach((row) =>
    row.forEach((p, column) => (p.material = new THREE.MeshBasicMaterial({ color: new THREE.Color((column + 1) / 8, 0, 0) }))),
  );
  const px = read(ctx, world.scene, world.camera);
  world.prisms.forEach((row, r) => row.forEach((p, c) => (p.material.dispose(), (p.material = saved[r][c]))));
  wall.visible = true;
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
  return { byColumn, all: stats(Array.from(de).filter((_, i) => mask[i] >= 0)), de };
}

// Milliseconds per finished frame.
function time(ctx, world, renders) {
  const gl = ctx.renderer.getContext();
  const one = new Float32Array(4);
  const start = performance.now();
  for (let i = 0; i < renders; i++) {
    ctx.renderer.setRenderTarget(ctx.target);
    ctx.renderer.render(world.scene, world.camera);
    ctx.renderer.readRenderTargetPixels(ctx.target, 0, 0, 1, 1, one);
  }
  gl.finish();
  ctx.renderer.setRenderTarget(null);
  return (performance.now() - start) / renders;
}

// Lets the page answer (DevTools, input) between long renders.
const breathe = () => new Promise((resolve) => setTimeout(resolve, 0));

export async function measure({ size = 256, rounds = 5, renders = 4 } = {}) {
  const ctx = makeRenderer(size);
  const world = buildScene(patches());
  const mask = columns(ctx, world);
  setTable(world.prisms, generate(DENSE));
  const truth = render(ctx, world);
  const results = [];
  for (const c of CONFIGS) {
    await breathe();
    const table = c.options && generate(c.options);
    setTable(world.prisms, table);
    const image = render(ctx, world, c.taa ?? 1);
    const { byColumn, all } = score(truth, image, mask);
    results.push({ name: c.name, table, byColumn, all, image, ms: [] });
  }
  for (let round = 0; round < rounds; round++) {
    for (const r of results) {
      await breathe();
      setTable(world.prisms, r.table);
      time(ctx, world, 1);
      r.ms.push(time(ctx, world, renders));
    }
  }
  const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
  const stock = median(results[0].ms);
  return {
    ctx,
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
    three: THREE.REVISION,
  };
}

/** An 8-bit sRGB PNG of linear images side by side (data: URL). */
export function picture(images, size) {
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
        // Render targets read back bottom row first.
        const src = ((size - 1 - y) * size + x) * 4;
        const dst = (y * canvas.width + k * size + x) * 4;
        for (let ch = 0; ch < 3; ch++) out.data[dst + ch] = encode(img[src + ch]);
        out.data[dst + 3] = 255;
      }
    }
  });
  g.putImageData(out, 0, 0);
  return canvas.toDataURL('image/png');
}
