// @ts-check
// What packages/engine-tests/tests/three.rs asks of specgen-three/webgpu in three.js's
// WebGPURenderer, on the backend `?backend=` names (webgpu, or webgl2: the
// renderer's forceWebGL fallback): fed three.js's per-channel table the
// N-sample backdrop reproduces stock dispersion, for a MeshPhysicalMaterial
// (converted by the renderer) and for a MeshPhysicalNodeMaterial; a
// same-size table swaps without a new program; dispose() brings stock back;
// tables of several N and frame sets compile and render; and an interleave
// tile picks the same set per screen pixel as the WebGL entry does in
// WebGLRenderer. Results go to #status as JSON.
import * as THREE from 'three/webgpu';
import { WebGLRenderer, WebGLRenderTarget } from 'three';
import { generate } from 'specgen';
import { applySpecgen } from '../webgpu.js';
import { applySpecgen as applyWebGL } from '../index.js';
import { PRISM, checkScene, maxDiff, stockTable } from './scene.js';

const SIZE = 96;
const status = document.getElementById('status');
const report = (r) => (status.textContent = JSON.stringify(r));
const backend = new URLSearchParams(location.search).get('backend') === 'webgl2' ? 'webgl2' : 'webgpu';

async function renderer() {
  const r = new THREE.WebGPURenderer({ antialias: false, forceWebGL: backend === 'webgl2' });
  await r.init();
  r.setPixelRatio(1);
  r.setSize(SIZE, SIZE);
  r.toneMapping = THREE.NoToneMapping;
  return r;
}

// A float target without tone mapping: linear values as the shader wrote them.
function reader(r) {
  const target = new THREE.RenderTarget(SIZE, SIZE, { type: THREE.HalfFloatType });
  return async (scene, camera) => {
    r.setRenderTarget(target);
    r.render(scene, camera);
    const px = await r.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE);
    r.setRenderTarget(null);
    return Float32Array.from(px, (h) => THREE.DataUtils.fromHalfFloat(h));
  };
}

// WebGLRenderer's picture of the same scene, bottom row first.
function webgl(scene, camera) {
  const r = new WebGLRenderer({ antialias: false });
  r.setSize(SIZE, SIZE);
  r.toneMapping = THREE.NoToneMapping;
  const target = new WebGLRenderTarget(SIZE, SIZE, { type: THREE.FloatType });
  r.setRenderTarget(target);
  r.render(scene, camera);
  const px = new Float32Array(SIZE * SIZE * 4);
  r.readRenderTargetPixels(target, 0, 0, SIZE, SIZE, px);
  r.dispose();
  return px;
}

function flipRows(px) {
  const out = new Float32Array(px.length);
  const row = SIZE * 4;
  for (let y = 0; y < SIZE; y++) out.set(px.subarray(y * row, (y + 1) * row), (SIZE - 1 - y) * row);
  return out;
}

function meanDiff(a, b) {
  let sum = 0;
  for (let i = 0; i < a.length; i++) if (i % 4 !== 3) sum += Math.abs(a[i] - b[i]);
  return sum / ((a.length / 4) * 3);
}

async function equivalence(r, read, scene, camera, prism, material) {
  prism.material = material;
  const out = { material: material.type };
  const stock = await read(scene, camera);
  material.dispersion = 0;
  const still = await read(scene, camera);
  material.dispersion = PRISM.dispersion;
  out.stockDispersionEffect = maxDiff(stock, still);
  const controller = applySpecgen(material, stockTable());
  const patched = await read(scene, camera);
  out.stockEquivalence = maxDiff(stock, patched);
  const programs = r.info.memory.programs;
  applySpecgen(material, stockTable([2, 1, 0]));
  const swapped = await read(scene, camera);
  out.swapEffect = maxDiff(swapped, patched);
  out.swapNewPrograms = r.info.memory.programs - programs;
  controller.dispose();
  out.disposed = maxDiff(await read(scene, camera), stock);
  return { out, stock };
}

async function run() {
  const started = performance.now();
  const r = await renderer();
  const result = { three: THREE.REVISION, backend: r.backend.isWebGPUBackend ? 'webgpu' : 'webgl2' };
  const read = reader(r);
  const { scene, camera, prism } = checkScene();
  // WebGPURenderer runs the lighting model, where the transmission is, only
  // in a lit scene; a light of no intensity changes nothing else.
  scene.add(new THREE.AmbientLight(0xffffff, 0));
  const physical = prism.material;
  const node = new THREE.MeshPhysicalNodeMaterial(PRISM);
  result.materials = [];
  let stock;
  for (const material of [physical, node]) {
    const e = await equivalence(r, read, scene, camera, prism, material);
    result.materials.push(e.out);
    stock ??= e.stock;
  }

  result.equivalenceSeconds = (performance.now() - started) / 1000;
  prism.material = node;
  result.rendered = [];
  for (const n of [3, 4, 8, 32]) {
    applySpecgen(node, generate({ n, method: 'spectral' }));
    const px = await read(scene, camera);
    result.rendered.push({ n, finite: px.every(Number.isFinite), diff: maxDiff(px, stock) });
  }
  const frames = generate({ n: 4, method: 'spectral', frames: 16 });
  const whole = { ...frames, interleave: undefined };
  result.frames = [];
  for (const [name, table] of [['whole', whole], ['tiled', frames]]) {
    const controller = applySpecgen(node, table);
    const seen = [];
    for (let f = 0; f < 2; f++) {
      controller.setFrame(f);
      seen.push(await read(scene, camera));
    }
    result.frames.push({ name, finite: seen.every((p) => p.every(Number.isFinite)), frameEffect: maxDiff(seen[0], seen[1]) });
  }

  // The tile's rows, counted from the bottom in both entries: set 1 (no
  // light through the prism) on every other row. SIZE is even, so rows
  // counted from the top would put set 1 where WebGLRenderer has set 0.
  const dark = { samples: stockTable().samples.map((s) => ({ ...s, matrix: s.matrix.map((row) => row.map(() => 0)) })) };
  const striped = { frames: [stockTable(), dark], interleave: { width: 1, height: 2, offsets: [[0], [1]] } };
  prism.material = physical;
  const glStock = webgl(scene, camera);
  const gpuStock = await read(scene, camera);
  // WebGPURenderer's read-back may start at the top row: orient it by the stock picture.
  const flipped = meanDiff(glStock, flipRows(gpuStock)) < meanDiff(glStock, gpuStock);
  const orient = (px) => (flipped ? flipRows(px) : px);
  applySpecgen(physical, striped);
  const gpuStriped = orient(await read(scene, camera));
  const twin = new THREE.MeshPhysicalMaterial(PRISM);
  prism.material = twin;
  applyWebGL(twin, striped);
  const glStriped = webgl(scene, camera);
  result.tile = {
    readBackFlipped: flipped,
    stockAcrossRenderers: meanDiff(glStock, orient(gpuStock)),
    stripedAcrossRenderers: meanDiff(glStriped, gpuStriped),
    stripedEffect: meanDiff(gpuStriped, orient(gpuStock)),
  };
  result.seconds = (performance.now() - started) / 1000;
  result.done = true;
  return result;
}

try {
  report(await run());
} catch (e) {
  report({ done: true, error: String(e && e.stack ? e.stack : e) });
}
