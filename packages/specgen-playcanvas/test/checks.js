// @ts-check
// What packages/engine-tests/tests/playcanvas.rs asks of specgen-playcanvas in PlayCanvas's own
// renderer (?backend=webgl2 or webgpu): stock PlayCanvas's sign and spread
// (a white line behind a tilted slab), the patch fed PlayCanvas's own three
// samples reproducing stock, tables of N = 3..32 and frame sets compiling and
// rendering, a same-shape table swapping without a new shader, dispose()
// giving stock back, and malformed tables refused. Results go to #status as JSON.
import * as pc from 'playcanvas';
import { generate } from 'specgen';
import { applySpecgen, specgenOf } from '../index.js';
import { floatTexture, makeApp, materialOf, meshEntity, prismMaterial, read, setMaterial, unlit } from '../example/scene.js';

const SIZE = 96;
// How far the page got: which render, for an error's report.
let step = 0;
let gpuLost = null;
const gpuErrors = [];
const status = document.getElementById('status');
const backend = new URLSearchParams(location.search).get('backend') === 'webgpu' ? 'webgpu' : 'webgl2';

// Coloured bars and thin white lines (both directions).
function bars(device) {
  const w = 64;
  const data = new Float32Array(w * w * 4);
  for (let y = 0; y < w; y++) {
    for (let x = 0; x < w; x++) {
      const bar = Math.floor(x / 8) % 4;
      const line = x % 16 === 0 || y % 16 === 0;
      const c = line ? [1, 1, 1] : [[0.8, 0.1, 0.1], [0.1, 0.6, 0.2], [0.1, 0.2, 0.9], [0, 0, 0]][bar];
      data.set([...c, 1], (y * w + x) * 4);
    }
  }
  return floatTexture(device, data, w, w);
}

// Black with one white horizontal line across the middle.
function line(device) {
  const w = 64;
  const data = new Float32Array(w * w * 4);
  for (let x = 0; x < w; x++) data.set([1, 1, 1, 1], (32 * w + x) * 4);
  for (let i = 3; i < data.length; i += 4) data[i] = 1;
  return floatTexture(device, data, w, w);
}

function maxDiff(a, b) {
  let m = 0;
  for (let i = 0; i < a.length; i++) if (i % 4 !== 3) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

const diag = (c) => [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === c && k === c ? 1 : 0)));

/** glTF's three samples: red at -1/2 (the lower IOR), blue at +1/2. */
export const gltfTable = () => ({ samples: [-0.5, 0, 0.5].map((offset, i) => ({ offset, matrix: diag(i) })) });

/**
 * PlayCanvas's own three samples for one material, in the patch's terms.
 * Stock refracts red at the ratio 1/ior - h and blue at 1/ior + h, with
 * h = (ior - 1) * 0.025 * d: IORs 1 / (1/ior -/+ h). The patch places sample
 * n at ior + (ior - 1) * (d / 20) * offset_n, so the offsets are exact for
 * this ior and d only (the spread is not linear in 1/ior).
 */
export function stockTable(ior, d, order = [0, 1, 2]) {
  const h = (ior - 1) * 0.025 * d;
  const offset = (ratio) => (1 / ratio - ior) / ((ior - 1) * (d / 20));
  return { samples: [offset(1 / ior - h), 0, offset(1 / ior + h)].map((o, i) => ({ offset: o, matrix: diag(order[i]) })) };
}

// The intensity-weighted mean row of `channel` over the middle columns (the
// line's image; rows as read back).
function centroid(px, channel) {
  let sum = 0;
  let weight = 0;
  for (let y = 0; y < SIZE; y++) {
    for (let x = SIZE / 2 - 8; x < SIZE / 2 + 8; x++) {
      const v = px[(y * SIZE + x) * 4 + channel];
      sum += v * y;
      weight += v;
    }
  }
  return sum / weight;
}

async function run() {
  const ctx = await makeApp(SIZE, backend);
  const { app } = ctx;
  // The WebGPU device (`wgpu`) is PlayCanvas's own field, not in its types.
  const device = /** @type {any} */ (ctx.device);
  // WebGPU's own account of a failure, for the error's report.
  if (device.wgpu) {
    device.wgpu.lost.then((info) => (gpuLost = `${info.reason}: ${info.message}`));
    device.wgpu.addEventListener('uncapturederror', (e) => gpuErrors.push(String(e.error?.message ?? e)));
  }
  const shaderErrors = [];
  const onError = console.error;
  console.error = (...args) => {
    shaderErrors.push(args.map(String).join(' ').slice(0, 2000));
    onError(...args);
  };
  const camera = ctx.camera;
  camera.setPosition(0, 0, 3);
  camera.camera.fov = 40;
  const wall = meshEntity(app, new pc.PlaneGeometry({ halfExtents: new pc.Vec2(1.5, 1.5), widthSegments: 1, lengthSegments: 1 }), unlit(bars(device)), 'wall');
  wall.setEulerAngles(90, 0, 0);
  wall.setPosition(0, 0, -1);
  const ior = 1.5;
  const d = 5;
  const material = prismMaterial(ior, d, 0.5);
  const prism = meshEntity(app, new pc.CylinderGeometry({ radius: 0.6, height: 1.6, heightSegments: 1, capSegments: 3 }), material, 'prism');
  prism.setEulerAngles(90, 0, 17);
  const render = () => {
    status.textContent = JSON.stringify({ step: step++ });
    return read(ctx);
  };

  const result = { backend, version: pc.version };
  status.textContent = JSON.stringify({ step: 'app' });
  const stock = await render();
  material.dispersion = 0;
  material.update();
  const still = await render();
  material.dispersion = d;
  material.update();
  result.stockDispersionEffect = maxDiff(stock, still);

  const controller = applySpecgen(material, stockTable(ior, d), device);
  const patched = await render();
  result.stockEquivalence = maxDiff(stock, patched);
  // A same-shape table: the mesh instance keeps its shader.
  const shaders = () => [.../** @type {any} */ (prism.render.meshInstances[0])._shaderCache.values()].map((s) => s.shader);
  const before = shaders();
  applySpecgen(material, stockTable(ior, d, [2, 1, 0]), device);
  const swapped = await render();
  result.swapEffect = maxDiff(swapped, patched);
  result.swapKeptShader = before.length > 0 && shaders().every((s) => before.includes(s));

  result.rendered = [];
  for (let n = 3; n <= 32; n++) {
    const errors = shaderErrors.length;
    applySpecgen(material, generate(n % 2 ? { n, mode: 'gaussian' } : { n, method: 'spectral' }), device);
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
    applySpecgen(material, table, device);
    const seen = [];
    for (let f = 0; f < 3; f++) {
      controller.setFrame(f);
      seen.push(await render());
    }
    result.frames.push({
      name,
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
  refuse(() => applySpecgen(material, /** @type {any} */ ({ samples: [{ offset: 0 }] }), device));
  refuse(() => applySpecgen(material, { samples: [{ offset: Infinity, matrix: diag(0) }] }, device));
  refuse(() => applySpecgen(material, { ...tiled, interleave: { ...interleave, offsets: interleave.offsets.map((o) => o + 16) } }, device));
  refuse(() => applySpecgen(material, { ...tiled, interleave: { ...interleave, width: interleave.width + 1 } }, device));
  refuse(() => applySpecgen(material, { frames: [tiled.frames[0], { samples: tiled.frames[1].samples.slice(1) }] }, device));
  refuse(() => applySpecgen(/** @type {any} */ (new pc.ShaderMaterial()), gltfTable(), device));
  refuse(() => /** @type {any} */ (applySpecgen)(material, gltfTable()));
  result.refusals = refusals;
  if (specgenOf(material) !== undefined) throw new Error('a refused table left a controller');

  // Stock's sign and spread: a flat slab tilted about x in front of one white
  // line bends the line's image vertically; where each channel's image lands.
  prism.enabled = false;
  setMaterial(wall, unlit(line(device)));
  const slabMaterial = prismMaterial(ior, 0, 1.5);
  const slab = meshEntity(app, new pc.PlaneGeometry({ halfExtents: new pc.Vec2(0.9, 0.9), widthSegments: 1, lengthSegments: 1 }), slabMaterial, 'slab');
  slab.setEulerAngles(60, 0, 0);
  const rows = (px) => [0, 1, 2].map((c) => centroid(px, c));
  slab.enabled = false;
  const unbent = rows(await render());
  slab.enabled = true;
  const still2 = rows(await render());
  slabMaterial.dispersion = d;
  slabMaterial.update();
  const stockRows = rows(await render());
  applySpecgen(slabMaterial, gltfTable(), device);
  const gltfRows = rows(await render());
  specgenOf(slabMaterial).dispose();
  result.line = { ior, dispersion: d, unbent, withoutDispersion: still2, stock: stockRows, gltf: gltfRows };

  result.shaderErrors = shaderErrors;
  result.wallMaterial = materialOf(wall).constructor.name;
  result.done = true;
  return result;
}

run()
  .then((r) => (status.textContent = JSON.stringify(r)))
  .catch((e) => (status.textContent = JSON.stringify({ done: true, step, gpuLost, gpuErrors, error: String(e.stack ?? e) })));
