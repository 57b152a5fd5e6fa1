// @ts-check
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
import { patches } from 'specgen/judge';
import { applySpecgen, specgenOf } from '../index.js';
import { buildScene } from './scene.js';
import { decodeColumns, measureWith, paintColumns, setFrameWith, setTableWith } from './scoring.js';

export { CONFIGS, DENSE, score, stats } from './scoring.js';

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

const ENTRY = { applySpecgen, specgenOf };

/** Set every prism to `table` (null: stock three.js). */
export const setTable = (prisms, table) => setTableWith(ENTRY, prisms, table);

export const setFrame = (prisms, frame) => setFrameWith(ENTRY, prisms, frame);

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
  const restore = paintColumns(world);
  const px = read(ctx, world.scene, world.camera);
  restore();
  return decodeColumns(px);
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

export async function measure({ size = 256, rounds = 5, renders = 4 } = {}) {
  const ctx = makeRenderer(size);
  const world = buildScene(patches());
  const bench = {
    entry: ENTRY,
    read: (scene, camera) => read(ctx, scene, camera),
    time: (renders) => time(ctx, world, renders),
  };
  return { ctx, ...(await measureWith(bench, world, { rounds, renders })), size, three: THREE.REVISION };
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
