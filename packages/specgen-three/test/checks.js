// What tests/three.rs asks of specgen-three in three.js's own WebGL2
// renderer: the patch fed three.js's per-channel table reproduces stock
// dispersion, tables of N = 3..32 and frame sets compile and render, and a
// same-size table swaps without a new program. Results go to #status as JSON.
import * as THREE from 'three';
import { generate } from 'specgen';
import { applySpecgen } from '../index.js';
import { makeRenderer, read } from '../example/measure.js';

const SIZE = 96;
const status = document.getElementById('status');
const report = (r) => (status.textContent = JSON.stringify(r));

// A float target without tone mapping: linear values as the shader wrote them.
const ctx = makeRenderer(SIZE);
const { renderer } = ctx;
const shaderErrors = [];
renderer.debug.onShaderError = (gl, program) => shaderErrors.push(gl.getProgramInfoLog(program) || 'shader error');

// A backdrop of coloured bars and thin white lines behind a thin prism.
function backdrop() {
  const w = 64;
  const data = new Float32Array(w * w * 4);
  for (let y = 0; y < w; y++) {
    for (let x = 0; x < w; x++) {
      const bar = Math.floor(x / 8) % 4;
      const c = x % 16 === 0 ? [1, 1, 1] : [[0.8, 0.1, 0.1], [0.1, 0.6, 0.2], [0.1, 0.2, 0.9], [0, 0, 0]][bar];
      data.set([...c, 1], (y * w + x) * 4);
    }
  }
  const tex = new THREE.DataTexture(data, w, w, THREE.RGBAFormat, THREE.FloatType);
  tex.needsUpdate = true;
  return tex;
}

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
camera.position.set(0, 0, 3);
const wall = new THREE.Mesh(new THREE.PlaneGeometry(3, 3), new THREE.MeshBasicMaterial({ map: backdrop() }));
wall.position.z = -1;
scene.add(wall);
const material = new THREE.MeshPhysicalMaterial({
  transmission: 1,
  roughness: 0,
  thickness: 1.5,
  ior: 1.5,
  dispersion: 5,
  attenuationColor: new THREE.Color(0.9, 0.8, 0.7),
  attenuationDistance: 2,
});
const prism = new THREE.Mesh(new THREE.CylinderGeometry(0.6, 0.6, 1.6, 3), material);
prism.rotation.set(Math.PI / 2, 0, 0.3);
scene.add(prism);

const render = () => read(ctx, scene, camera);

function maxDiff(a, b) {
  let m = 0;
  for (let i = 0; i < a.length; i++) if (i % 4 !== 3) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

// three.js's own three samples as a table: K = diag(1,0,0), diag(0,1,0),
// diag(0,0,1) at offsets -1/2, 0, +1/2.
const diag = (c) => [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === c && k === c ? 1 : 0)));
const stockTable = (order = [0, 1, 2]) => ({
  samples: [-0.5, 0, 0.5].map((offset, i) => ({ offset, matrix: diag(order[i]) })),
});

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
