// @ts-check
// What packages/engine-tests/tests/three.rs asks of specgen-three on prisms.glb loaded by three.js's
// GLTFLoader, in the renderer ?renderer= names (renderers.js; webgl by
// default), drawn with the file's camera to a float target:
// - the glTF values arrive as the MeshPhysicalMaterials' dispersion, ior,
//   transmission and thickness, and materials built by hand from the values
//   written in the file draw the same picture;
// - fed three.js's per-channel table, the patch draws stock three.js;
// - ΔE2000 of stock and of spectral tables against a dense 401-sample render.
// Results go to #status as JSON.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { generate } from 'specgen';
import { makeRenderer } from './renderers.js';
import { differs, maxDiff, score } from './pixels.js';

const SIZE = 160;
const status = document.getElementById('status');
const report = (r) => (status.textContent = JSON.stringify(r));

const diag = (c) => [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === c && k === c ? 1 : 0)));
const PER_CHANNEL = { samples: [-0.5, 0, 0.5].map((offset, i) => ({ offset, matrix: diag(i) })) };
const TABLES = [
  ['spectral N=4', { n: 4, method: 'spectral' }],
  ['spectral N=8', { n: 8, method: 'spectral' }],
];

async function run() {
  const kind = new URLSearchParams(location.search).get('renderer') ?? 'webgl';
  const r = await makeRenderer(kind, SIZE);
  const gltf = await new GLTFLoader().loadAsync('prisms.glb');
  const scene = new THREE.Scene();
  scene.add(gltf.scene);
  const camera = gltf.cameras[0];
  const prisms = [];
  gltf.scene.traverse((o) => o.isMesh && o.material.isMeshPhysicalMaterial && prisms.push(o));
  const render = () => r.render(scene, camera);

  const result = { renderer: r.kind, three: THREE.REVISION, size: SIZE };
  result.materials = prisms.map(({ material: m }) => ({ ior: m.ior, dispersion: m.dispersion, transmission: m.transmission, thickness: m.thickness }));
  const stock = await render();

  // The same prisms with materials made from what the file says.
  const loaded = prisms.map((p) => p.material);
  const written = gltf.parser.json.materials;
  for (const p of prisms) {
    const { extensions: e } = written[gltf.parser.associations.get(p.material).materials];
    p.material = new THREE.MeshPhysicalMaterial({
      metalness: 0,
      roughness: 0,
      transmission: e.KHR_materials_transmission.transmissionFactor,
      thickness: e.KHR_materials_volume.thicknessFactor,
      ior: e.KHR_materials_ior.ior,
      dispersion: e.KHR_materials_dispersion.dispersion,
    });
  }
  result.handBuilt = maxDiff(stock, await render());
  prisms.forEach((p, i) => (p.material = loaded[i]));

  for (const p of prisms) p.material.dispersion = 0;
  result.stockDispersionEffect = maxDiff(stock, await render());
  prisms.forEach((p, i) => (p.material.dispersion = result.materials[i].dispersion));

  const masks = {};
  for (const d of [...new Set(result.materials.map((m) => m.dispersion))]) {
    const hidden = prisms.filter((p) => p.material.dispersion === d);
    hidden.forEach((p) => (p.visible = false));
    masks[d] = differs(stock, await render());
    hidden.forEach((p) => (p.visible = true));
  }
  result.maskPixels = Object.fromEntries(Object.entries(masks).map(([d, m]) => [d, m.reduce((a, b) => a + b, 0)]));

  const applyAll = (table) => prisms.forEach((p) => r.apply(p.material, table));
  applyAll(PER_CHANNEL);
  result.stockEquivalence = maxDiff(stock, await render());
  applyAll(generate({ n: 401, method: 'spectral' }));
  const truth = await render();
  result.results = [{ name: 'three.js (stock)', ...score(truth, stock, masks) }];
  for (const [name, options] of TABLES) {
    applyAll(generate(options));
    result.results.push({ name, ...score(truth, await render(), masks) });
  }
  result.shaderErrors = r.shaderErrors;
  result.done = true;
  return result;
}

try {
  report(await run());
} catch (e) {
  report({ done: true, error: String(e && e.stack ? e.stack : e) });
}
