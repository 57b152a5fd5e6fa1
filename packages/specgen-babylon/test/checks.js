// @ts-check
// What packages/engine-tests/tests/babylon.rs asks of specgen-babylon in Babylon's own renderer
// (?backend=webgl2 or webgpu): the patch fed Babylon's own three samples at
// Babylon's own spread reproduces stock dispersion, tables of N = 3..32 and
// frame sets (whole-screen and interleaved) compile and render, a same-shape
// table swaps without a new shader, and dispose() gives stock back. Results
// go to #status as JSON.
import { Constants } from '@babylonjs/core/Engines/constants.js';
import { Color4 } from '@babylonjs/core/Maths/math.color.js';
import { Vector3 } from '@babylonjs/core/Maths/math.vector.js';
import { Scene } from '@babylonjs/core/scene.js';
import { FreeCamera } from '@babylonjs/core/Cameras/freeCamera.js';
import { CreatePlane } from '@babylonjs/core/Meshes/Builders/planeBuilder.js';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder.js';
import { RawTexture } from '@babylonjs/core/Materials/Textures/rawTexture.js';
import { RenderTargetTexture } from '@babylonjs/core/Materials/Textures/renderTargetTexture.js';
import { generate } from 'specgen';
import { applySpecgen, registerSpecgen, specgenOf } from '../index.js';
import { makeEngine, prismMaterial, read, unlit } from '../example/scene.js';

const SIZE = 96;
const status = document.getElementById('status');
const report = (r) => (status.textContent = JSON.stringify(r));
const backend = new URLSearchParams(location.search).get('backend') === 'webgpu' ? 'webgpu' : 'webgl2';

// A backdrop of coloured bars and thin white lines behind a thin prism.
function backdrop(scene) {
  const w = 64;
  const data = new Float32Array(w * w * 4);
  for (let y = 0; y < w; y++) {
    for (let x = 0; x < w; x++) {
      const bar = Math.floor(x / 8) % 4;
      const c = x % 16 === 0 ? [1, 1, 1] : [[0.8, 0.1, 0.1], [0.1, 0.6, 0.2], [0.1, 0.2, 0.9], [0, 0, 0]][bar];
      data.set([...c, 1], (y * w + x) * 4);
    }
  }
  return new RawTexture(data, w, w, Constants.TEXTUREFORMAT_RGBA, scene, false, false,
    Constants.TEXTURE_NEAREST_SAMPLINGMODE, Constants.TEXTURETYPE_FLOAT);
}

function maxDiff(a, b) {
  let m = 0;
  for (let i = 0; i < a.length; i++) if (i % 4 !== 3) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

// Babylon's own three samples as a table: channel i from sample i, at
// 0.04 * D * (ior - 1) per side for subSurface.dispersion D. Given d = D, the
// patch spreads (d / 20) * offset * (ior - 1), so the offsets are -0.8, 0, +0.8.
const diag = (c) => [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === c && k === c ? 1 : 0)));
const stockTable = (order = [0, 1, 2]) => ({
  samples: [-0.8, 0, 0.8].map((offset, i) => ({ offset, matrix: diag(order[i]) })),
});

// A glTF of one triangular prism (glass: transmission, volume thickness,
// KHR_materials_dispersion 1), its buffers in data: URIs.
function prismGltf() {
  const r = 0.6;
  const corners = [0, 1, 2].map((k) => [r * Math.cos((2 * Math.PI * k) / 3 + 0.3), r * Math.sin((2 * Math.PI * k) / 3 + 0.3)]);
  const positions = [];
  const face = (a, b, c) => positions.push(...a, ...b, ...c);
  const [a, b, c] = corners;
  const z0 = -0.8;
  const z1 = 0.8;
  face([...a, z1], [...b, z1], [...c, z1]);
  face([...a, z0], [...c, z0], [...b, z0]);
  for (const [p, q] of [[a, b], [b, c], [c, a]]) {
    face([...p, z0], [...q, z0], [...q, z1]);
    face([...p, z0], [...q, z1], [...p, z1]);
  }
  const data = new Float32Array(positions);
  const bytes = new Uint8Array(data.buffer);
  const base64 = btoa(String.fromCharCode(...bytes));
  const min = [0, 1, 2].map((k) => Math.min(...positions.filter((_, i) => i % 3 === k)));
  const max = [0, 1, 2].map((k) => Math.max(...positions.filter((_, i) => i % 3 === k)));
  return {
    asset: { version: '2.0' },
    extensionsUsed: ['KHR_materials_transmission', 'KHR_materials_volume', 'KHR_materials_dispersion'],
    buffers: [{ byteLength: bytes.length, uri: `data:application/octet-stream;base64,${base64}` }],
    bufferViews: [{ buffer: 0, byteLength: bytes.length }],
    accessors: [{ bufferView: 0, componentType: 5126, count: data.length / 3, type: 'VEC3', min, max }],
    materials: [{
      name: 'glass',
      pbrMetallicRoughness: { metallicFactor: 0, roughnessFactor: 0 },
      extensions: {
        KHR_materials_transmission: { transmissionFactor: 1 },
        KHR_materials_volume: { thicknessFactor: 0.6 },
        KHR_materials_dispersion: { dispersion: 1 },
      },
    }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, material: 0 }] }],
    nodes: [{ mesh: 0 }],
    scenes: [{ nodes: [0] }],
    scene: 0,
  };
}

async function run() {
  const engine = await makeEngine(SIZE, backend);
  const shaderErrors = [];
  const scene = new Scene(engine);
  scene.useRightHandedSystem = true;
  scene.clearColor = new Color4(0, 0, 0, 1);
  scene.imageProcessingConfiguration.isEnabled = false;
  const camera = new FreeCamera('camera', new Vector3(0, 0, 3), scene);
  camera.setTarget(Vector3.Zero());
  camera.fov = (40 * Math.PI) / 180;
  const wall = CreatePlane('wall', { size: 3 }, scene);
  wall.position.z = -1;
  wall.material = unlit('wall', scene, backdrop(scene));
  const behind = new RenderTargetTexture('behind', SIZE, scene, { generateMipMaps: false, type: Constants.TEXTURETYPE_HALF_FLOAT });
  behind.renderList = [wall];
  scene.customRenderTargets.push(behind);
  const output = new RenderTargetTexture('output', SIZE, scene, { generateMipMaps: false, type: Constants.TEXTURETYPE_FLOAT });
  camera.outputRenderTarget = output;
  const D = 5;
  const material = prismMaterial('prism', scene, 1.5, D, behind);
  material.onError = (effect, errors) => shaderErrors.push(String(errors));
  const prism = CreateCylinder('prism', { diameter: 1.2, height: 1.6, tessellation: 3 }, scene);
  prism.rotation.set(Math.PI / 2, 0, 0.3);
  prism.material = material;
  const world = { scene, output };
  const render = () => read(world);

  const result = { backend, babylon: engine.description ?? '', version: /** @type {any} */ (engine.constructor).Version };
  const stock = await render();
  material.subSurface.isDispersionEnabled = false;
  const still = await render();
  material.subSurface.isDispersionEnabled = true;
  result.stockDispersionEffect = maxDiff(stock, still);

  const plugin = applySpecgen(material, stockTable(), { dispersion: D });
  const patched = await render();
  result.stockEquivalence = maxDiff(stock, patched);
  // A same-shape table: the mesh keeps its compiled effect.
  const effect = prism.subMeshes[0].effect;
  applySpecgen(material, stockTable([2, 1, 0]), { dispersion: D });
  const swapped = await render();
  result.swapEffect = maxDiff(swapped, patched);
  result.swapKeptEffect = effect !== null && prism.subMeshes[0].effect === effect;

  result.rendered = [];
  for (let n = 3; n <= 32; n++) {
    const errors = shaderErrors.length;
    applySpecgen(material, generate(n % 2 ? { n, mode: 'gaussian' } : { n, method: 'spectral' }));
    const px = await render();
    const finite = px.every(Number.isFinite);
    result.rendered.push({ n, ok: finite && shaderErrors.length === errors, diff: maxDiff(px, stock) });
  }

  // A frame set, whole-screen (no interleave key) and interleaved by its tile.
  const tiled = generate({ n: 4, method: 'spectral', frames: 16 });
  const { interleave, ...whole } = tiled;
  result.frames = [];
  for (const [name, table] of [['whole', whole], ['tiled', tiled]]) {
    const errors = shaderErrors.length;
    applySpecgen(material, table);
    const seen = [];
    for (let f = 0; f < 3; f++) {
      plugin.setFrame(f);
      seen.push(await render());
    }
    result.frames.push({
      name,
      tile: interleave && name === 'tiled' ? [interleave.width, interleave.height] : null,
      ok: shaderErrors.length === errors && seen.every((p) => p.every(Number.isFinite)),
      frameEffect: maxDiff(seen[0], seen[1]),
    });
  }

  specgenOf(material).dispose();
  result.disposedToStock = maxDiff(await render(), stock);

  // Malformed tables and a foreign material are refused by name.
  const refusals = [];
  const refuse = (f) => {
    try {
      f();
      refusals.push(null);
    } catch (e) {
      refusals.push(e.message);
    }
  };
  // Bad input on purpose: what the package refuses.
  refuse(() => applySpecgen(material, /** @type {any} */ ({ samples: [{ offset: 0 }] })));
  refuse(() => applySpecgen(material, { samples: [{ offset: Infinity, matrix: diag(0) }] }));
  refuse(() => applySpecgen(material, { ...tiled, interleave: { ...interleave, offsets: interleave.offsets.map((o) => o + 16) } }));
  refuse(() => applySpecgen(material, stockTable(), { dispersion: -1 }));
  refuse(() => applySpecgen(/** @type {any} */ (unlit('x', scene)), stockTable()));
  result.refusals = refusals;

  // A glTF loaded with registerSpecgen on: its glass materials get the plugin
  // (spread from the loader's subSurface.dispersion) and render with it.
  const { LoadAssetContainerAsync } = await import('@babylonjs/core/Loading/sceneLoader.js');
  await import('@babylonjs/loaders/glTF/index.js');
  const errors = shaderErrors.length;
  const stop = registerSpecgen(generate({ n: 8, method: 'spectral' }));
  const container = await LoadAssetContainerAsync(`data:${JSON.stringify(prismGltf())}`, scene, { pluginExtension: '.gltf' });
  stop();
  prism.isVisible = false;
  container.addAllToScene();
  for (const m of container.materials) m.onError = (effect, e) => shaderErrors.push(String(e));
  const gltfImage = await render();
  const glass = container.meshes.filter((m) => m.material?.name === 'glass');
  result.gltf = {
    meshes: glass.length,
    dispersion: glass.map((m) => specgenOf(/** @type {any} */ (m.material))?.dispersion ?? null),
    compiledWithTable: glass.map((m) => /#define SPECGEN\b/.test(m.subMeshes[0].effect?.defines ?? '')),
    finite: gltfImage.every(Number.isFinite),
    ok: shaderErrors.length === errors,
  };
  result.shaderErrors = shaderErrors;
  result.done = true;
  return result;
}

try {
  report(await run());
} catch (e) {
  report({ done: true, error: String(e && e.stack ? e.stack : e) });
}
