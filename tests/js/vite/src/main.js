// @ts-check
// A page as a user of the packages writes it, bundled by Vite
// (packages/specgen/tests/bundle.rs): a table from specgen, applied by specgen-three to a
// dispersive glass in three.js's WebGL renderer. #status gets, as JSON, the
// table generate() returned and how the patched render differs from stock.
import * as THREE from 'three';
import { generate } from 'specgen';
import { applySpecgen } from 'specgen-three';

const SIZE = 48;
const OPTIONS = { n: 8, method: 'spectral', material: 'N-BK7' };
const status = /** @type {HTMLElement} */ (document.getElementById('status'));

// Linear values as the shader wrote them: a float target, no tone mapping.
const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setSize(SIZE, SIZE);
renderer.toneMapping = THREE.NoToneMapping;
const target = new THREE.WebGLRenderTarget(SIZE, SIZE, { type: THREE.FloatType });
/** @type {string[]} */
const shaderErrors = [];
renderer.debug.onShaderError = (/** @type {WebGL2RenderingContext} */ gl, /** @type {WebGLProgram} */ program) => shaderErrors.push(gl.getProgramInfoLog(program) || 'shader error');

// Coloured bars and thin white lines behind a thin prism.
function backdrop() {
  const w = 32;
  const data = new Float32Array(w * w * 4);
  for (let y = 0; y < w; y++) {
    for (let x = 0; x < w; x++) {
      const c = x % 8 === 0 ? [1, 1, 1] : [[0.8, 0.1, 0.1], [0.1, 0.6, 0.2], [0.1, 0.2, 0.9], [0, 0, 0]][Math.floor(x / 4) % 4];
      data.set([...c, 1], (y * w + x) * 4);
    }
  }
  const texture = new THREE.DataTexture(data, w, w, THREE.RGBAFormat, THREE.FloatType);
  texture.needsUpdate = true;
  return texture;
}

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
camera.position.set(0, 0, 3);
const wall = new THREE.Mesh(new THREE.PlaneGeometry(3, 3), new THREE.MeshBasicMaterial({ map: backdrop() }));
wall.position.z = -1;
scene.add(wall);
const material = new THREE.MeshPhysicalMaterial({ transmission: 1, roughness: 0, thickness: 1.5, ior: 1.5, dispersion: 5 });
const prism = new THREE.Mesh(new THREE.CylinderGeometry(0.6, 0.6, 1.6, 3), material);
prism.rotation.set(Math.PI / 2, 0, 0.3);
scene.add(prism);

function render() {
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  const pixels = new Float32Array(SIZE * SIZE * 4);
  renderer.readRenderTargetPixels(target, 0, 0, SIZE, SIZE, pixels);
  renderer.setRenderTarget(null);
  return pixels;
}

try {
  const table = generate(OPTIONS);
  const stock = render();
  applySpecgen(material, table);
  const patched = render();
  let changed = 0;
  for (let p = 0; p < SIZE * SIZE; p++) {
    const d = [0, 1, 2].map((c) => Math.abs(patched[4 * p + c] - stock[4 * p + c]));
    if (Math.max(...d) > 1e-3) changed++;
  }
  status.textContent = JSON.stringify({
    done: true,
    options: OPTIONS,
    table,
    pixels: SIZE * SIZE,
    changed,
    finite: patched.every(Number.isFinite),
    shaderErrors,
  });
} catch (e) {
  status.textContent = JSON.stringify({ done: true, error: String(/** @type {Error} */ (e).stack ?? e) });
}
