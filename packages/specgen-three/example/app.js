// @ts-check
// The example page: the DispersionTest-like grid split in two, each half
// rendered with stock three.js or a specgen table, with the frame time and,
// on demand, the ΔE of each half against a dense (1 matrix per nm) render.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { generate } from 'specgen';
import { patches } from 'specgen/judge';
import { DENSE, columns, render, score, setFrame, setTable } from './measure.js';
import { buildScene } from './scene.js';

const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('canvas'));
const readout = document.getElementById('readout');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
renderer.toneMapping = THREE.NoToneMapping;
renderer.setPixelRatio(window.devicePixelRatio);
const world = buildScene(patches(), 1.6);
const controls = new OrbitControls(world.camera, canvas);

const sides = {};
let error = '';

function read_side(fieldset) {
  const v = (name) => fieldset.querySelector(`[name=${name}]`).value;
  if (v('mode') === 'stock') return { label: 'three.js (stock)', table: null };
  const options = { n: Number(v('n')), method: v('method') };
  if (Number(v('frames')) > 1) options.frames = Number(v('frames'));
  const label = `specgen ${Object.entries(options).map(([k, x]) => `--${k} ${x}`).join(' ')}`;
  return { label, table: generate(options), frames: options.frames ?? 1 };
}

function update() {
  error = '';
  for (const fieldset of document.querySelectorAll('fieldset')) {
    try {
      sides[fieldset.dataset.side] = read_side(fieldset);
    } catch (e) {
      error = `${fieldset.dataset.side}: ${e.message}`;
    }
  }
}
document.getElementById('controls').addEventListener('change', update);
update();

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas;
  if (canvas.width !== Math.floor(w * renderer.getPixelRatio())) {
    renderer.setSize(w, h, false);
    world.camera.aspect = w / h;
    world.camera.updateProjectionMatrix();
  }
}

let frame = 0;
let frameMs = 0;
let measured = '';
function draw() {
  resize();
  controls.update();
  const { width, height } = renderer.domElement;
  const half = width / renderer.getPixelRatio() / 2;
  const full = height / renderer.getPixelRatio();
  const start = performance.now();
  renderer.setScissorTest(true);
  for (const [side, x] of [['left', 0], ['right', half]]) {
    setTable(world.prisms, sides[side].table);
    setFrame(world.prisms, frame);
    renderer.setViewport(0, 0, 2 * half, full);
    renderer.setScissor(x, 0, half, full);
    renderer.render(world.scene, world.camera);
  }
  renderer.setScissorTest(false);
  renderer.getContext().finish();
  frameMs = 0.9 * frameMs + 0.1 * (performance.now() - start);
  frame++;
  readout.textContent =
    `left: ${sides.left.label}\nright: ${sides.right.label}\n` +
    `frame time (both halves): ${frameMs.toFixed(1)} ms\n${measured}${error ? `\n${error}` : ''}`;
  requestAnimationFrame(draw);
}
requestAnimationFrame(draw);

// ΔE of each half's configuration against the dense render, over the prisms,
// from the current view, at 256 x 256 on a float target.
document.getElementById('measure').addEventListener('click', () => {
  const size = 256;
  const ctx = { renderer, target: new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType }), size };
  const aspect = world.camera.aspect;
  world.camera.aspect = 1;
  world.camera.updateProjectionMatrix();
  const mask = columns(ctx, world);
  setTable(world.prisms, generate(DENSE));
  const truth = render(ctx, world);
  const lines = [];
  let pixels = 0;
  for (const side of ['left', 'right']) {
    const s = sides[side];
    setTable(world.prisms, s.table);
    // A frame set as the engine's TAA converges: the mean of its frames.
    const { all } = score(truth, render(ctx, world, s.frames ?? 1), mask);
    pixels = all.pixels;
    lines.push(`${side}: ΔE2000 mean ${all.mean.toFixed(3)}, p99 ${all.p99.toFixed(3)}, max ${all.max.toFixed(3)}`);
  }
  world.camera.aspect = aspect;
  world.camera.updateProjectionMatrix();
  ctx.target.dispose();
  measured = `${lines.join('\n')}\n(against a dense 401-sample render, over the prisms' ${pixels} pixels)`;
});
