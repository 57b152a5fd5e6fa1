// @ts-check
// What packages/engine-tests/tests/three.rs asks of specgen-three in three.js's own WebGL2
// renderer: the patch fed three.js's per-channel table reproduces stock
// dispersion, tables of N = 3..32 and frame sets compile and render, and a
// same-size table swaps without a new program. Results go to #status as JSON.
import * as THREE from 'three';
import { generate } from 'specgen';
import { applySpecgen } from '../index.js';
import { makeRenderer, read } from '../example/measure.js';
import { checkScene, maxDiff, stockTable } from './scene.js';

const SIZE = 96;
const status = document.getElementById('status');
const report = (r) => (status.textContent = JSON.stringify(r));

// A float target without tone mapping: linear values as the shader wrote them.
const ctx = makeRenderer(SIZE);
const { renderer } = ctx;
const shaderErrors = [];
renderer.debug.onShaderError = (gl, program) => shaderErrors.push(gl.getProgramInfoLog(program) || 'shader error');

const { scene, camera, prism } = checkScene();
const material = prism.material;

const render = () => read(ctx, scene, camera);

function run() {
  const result = { three: THREE.REVISION };
  const stock = render();
  material.dispersion = 0;
  const still = render();
  material.dispersion = 5;
  result.stockDispersionEffect = maxDiff(stock, still);

  const controller = applySpecgen(material, stockTable());
  const patched = render();
  result.stockEquivalence = maxDiff(stock, patched);
  const programs = renderer.info.programs.length;
  applySpecgen(material, stockTable([2, 1, 0]));
  const swapped = render();
  result.swapEffect = maxDiff(swapped, patched);
  result.swapNewPrograms = renderer.info.programs.length - programs;

  result.rendered = [];
  for (let n = 3; n <= 32; n++) {
    const errors = shaderErrors.length;
    applySpecgen(material, generate(n % 2 ? { n, mode: 'gaussian' } : { n, method: 'spectral' }));
    const px = render();
    const finite = px.every(Number.isFinite);
    result.rendered.push({ n, ok: finite && shaderErrors.length === errors, diff: maxDiff(px, stock) });
  }

  // A frame set, whole-screen (no interleave key) and interleaved by a 4x4 tile.
  const frames = generate({ n: 8, method: 'spectral', frames: 16 });
  const tiled = { ...frames, interleave: { width: 4, height: 4, offsets: [...Array(16).keys()].map((i) => (i * 7) % 16) } };
  result.frames = [];
  for (const [name, table] of [['whole', frames], ['tiled', tiled]]) {
    const errors = shaderErrors.length;
    applySpecgen(material, table);
    const seen = [];
    for (let f = 0; f < 3; f++) {
      controller.setFrame(f);
      seen.push(render());
    }
    result.frames.push({
      name,
      ok: shaderErrors.length === errors && seen.every((p) => p.every(Number.isFinite)),
      frameEffect: maxDiff(seen[0], seen[1]),
    });
  }
  result.shaderErrors = shaderErrors;
  result.done = true;
  return result;
}

try {
  report(run());
} catch (e) {
  report({ done: true, error: String(e && e.stack ? e.stack : e) });
}
