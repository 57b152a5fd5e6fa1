// @ts-check
// What packages/engine-tests/tests/three.rs asks of specgen-three/model-viewer, in model-viewer
// 4.4.0's own build (its bundled three.js r183), on prisms.glb:
// - the glTF dispersion arrives as material.dispersion;
// - fed three.js's per-channel table, the canvas equals stock model-viewer's;
// - ΔE2000 of stock and of spectral tables against a dense 401-sample render,
//   all through model-viewer (its tone mapping, its 8-bit canvas);
// - after a new src the new model's materials carry the table, and dispose()
//   gives back stock model-viewer. Results go to #status as JSON.
import { generate } from 'specgen';
import { applySpecgenToModelViewer, modelViewerScene } from '../model-viewer.js';
import { differs, linear, maxDiff, score } from './pixels.js';

const status = document.getElementById('status');
const report = (r) => (status.textContent = JSON.stringify(r));
const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
const loaded = (viewer) => new Promise((resolve) => viewer.addEventListener('load', resolve, { once: true }));

const diag = (c) => [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === c && k === c ? 1 : 0)));
const PER_CHANNEL = { samples: [-0.5, 0, 0.5].map((offset, i) => ({ offset, matrix: diag(i) })) };
const TABLES = [
  ['spectral N=4', { n: 4, method: 'spectral' }],
  ['spectral N=8', { n: 8, method: 'spectral' }],
];

async function run() {
  await customElements.whenDefined('model-viewer');
  // A slow frame must not lower the resolution between two renders.
  /** @type {any} */ (customElements.get('model-viewer')).minimumRenderScale = 1;
  // model-viewer's element: its properties are the component's, not in the DOM's types.
  const viewer = /** @type {any} */ (document.createElement('model-viewer'));
  viewer.setAttribute('camera-orbit', '0deg 90deg 10m');
  viewer.setAttribute('field-of-view', '35deg');
  viewer.setAttribute('interaction-prompt', 'none');
  const first = loaded(viewer);
  viewer.src = 'prisms.glb';
  document.body.append(viewer);
  await first;
  const scene = /** @type {any} */ (modelViewerScene(viewer));

  // The canvas once model-viewer has drawn what is set now: RGBA bytes.
  async function grab() {
    scene.queueRender();
    do await frame();
    while (scene.shouldRender());
    const img = new Image();
    img.src = viewer.toDataURL('image/png');
    await img.decode();
    const canvas = new OffscreenCanvas(img.width, img.height);
    const g = canvas.getContext('2d');
    g.drawImage(img, 0, 0);
    return g.getImageData(0, 0, img.width, img.height).data;
  }
  const prisms = () => {
    const out = [];
    scene.traverse((/** @type {any} */ o) => o.isMesh && o.material.isMeshPhysicalMaterial && out.push(o));
    return out;
  };

  const result = { size: null };
  result.materials = prisms().map((p) => ({ ior: p.material.ior, dispersion: p.material.dispersion, transmission: p.material.transmission, thickness: p.material.thickness }));
  const stock = await grab();
  result.size = Math.sqrt(stock.length / 4);

  for (const p of prisms()) p.material.dispersion = 0;
  result.stockDispersionEffect = maxDiff(stock, await grab());
  prisms().forEach((p, i) => (p.material.dispersion = result.materials[i].dispersion));
  result.stockAgain = maxDiff(stock, await grab());

  // Where each dispersion column's prisms are: the pixels that change when they are hidden.
  const masks = {};
  for (const d of [...new Set(result.materials.map((m) => m.dispersion))]) {
    const hidden = prisms().filter((p) => p.material.dispersion === d);
    hidden.forEach((p) => (p.visible = false));
    masks[d] = differs(stock, await grab());
    hidden.forEach((p) => (p.visible = true));
  }
  result.maskPixels = Object.fromEntries(Object.entries(masks).map(([d, m]) => [d, m.reduce((a, b) => a + b, 0)]));

  let start = performance.now();
  const controller = applySpecgenToModelViewer(viewer, PER_CHANNEL);
  const perChannel = await grab();
  result.applyMs = performance.now() - start;
  result.patched = controller.materials.length;
  result.patchedDefines = controller.materials.every((m) => m.defines.SPECGEN_N === 3);
  result.stockEquivalence = maxDiff(stock, perChannel);
  result.stockEquivalencePixels = differs(stock, perChannel).reduce((a, b) => a + b, 0);

  start = performance.now();
  applySpecgenToModelViewer(viewer, generate({ n: 401, method: 'spectral' }));
  const truth = linear(await grab());
  result.denseMs = performance.now() - start;
  result.results = [{ name: 'model-viewer (stock)', ...score(truth, linear(stock), masks) }];
  for (const [name, options] of TABLES) {
    applySpecgenToModelViewer(viewer, generate(options));
    result.results.push({ name, ...score(truth, linear(await grab()), masks) });
  }

  // A frame set interleaved by a 4x4 tile: setFrame redraws with another set.
  const frames = generate({ n: 4, method: 'spectral', frames: 16 });
  const tiled = applySpecgenToModelViewer(viewer, { ...frames, interleave: { width: 4, height: 4, offsets: [...Array(16).keys()].map((i) => (i * 7) % 16) } });
  const frame0 = await grab();
  tiled.setFrame(1);
  result.frames = { sets: tiled.sets, frameEffect: maxDiff(frame0, await grab()) };

  // Another model: the helper follows the load event.
  const table = applySpecgenToModelViewer(viewer, generate({ n: 8, method: 'spectral' }));
  const old = table.materials;
  const second = loaded(viewer);
  viewer.src = 'prism.glb';
  await second;
  const patchedOther = await grab();
  result.reload = {
    patched: table.materials.map((m) => ({ dispersion: m.dispersion, n: m.defines.SPECGEN_N })),
    oldRestored: old.every((m) => m.defines.SPECGEN_N === undefined),
  };
  table.setFrame(1);
  table.dispose();
  const stockOther = await grab();
  result.reload.effect = maxDiff(patchedOther, stockOther);
  result.reload.disposed = prisms().every((p) => p.material.defines?.SPECGEN_N === undefined);
  // A program compiled after the helper wrapped shaderSource, for a material it does not patch.
  prisms()[0].material.clearcoat = 1;
  result.reload.freshProgram = maxDiff(stockOther, await grab());

  result.refused = [];
  /** @type {Array<[string, () => unknown]>} */
  const refusals = [
    ['not a model-viewer', () => applySpecgenToModelViewer(/** @type {any} */ (document.body), PER_CHANNEL)],
    ['not a table', () => applySpecgenToModelViewer(viewer, /** @type {any} */ ({ samples: [] }))],
  ];
  for (const [what, call] of refusals) {
    try {
      call();
      result.refused.push({ what, message: null });
    } catch (e) {
      result.refused.push({ what, message: e instanceof Error ? e.message : String(e) });
    }
  }
  result.done = true;
  return result;
}

try {
  report(await run());
} catch (e) {
  report({ done: true, error: String(e && e.stack ? e.stack : e) });
}
