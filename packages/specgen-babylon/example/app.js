// @ts-check
// The example page: the measurement scene drawn live on the canvas, with a
// switch between stock Babylon (as its glTF loader maps dispersion, and at
// glTF's spread) and specgen tables. #readout shows the frame time.
import { generate } from 'specgen';
import { patches } from 'specgen/judge';
import { buildScene, makeEngine } from './scene.js';
import { setFrame, setStock, setTable } from './measure.js';

const backend = new URLSearchParams(location.search).get('backend') === 'webgpu' ? 'webgpu' : 'webgl2';
const readout = document.getElementById('readout');
const view = document.getElementById('view');
const engine = await makeEngine(512, backend, { canvas: view });
const world = buildScene(engine, patches(), 512);

// On screen: the camera draws to the canvas, encoded to sRGB (no tone mapping).
world.camera.outputRenderTarget = null;
world.scene.imageProcessingConfiguration.isEnabled = true;
world.scene.imageProcessingConfiguration.toneMappingEnabled = false;

const TABLES = {
  n4: { n: 4, method: 'spectral' },
  n8: { n: 8, method: 'spectral' },
  n4x16: { n: 4, method: 'spectral', frames: 16 },
};
const select = /** @type {HTMLSelectElement} */ (document.getElementById('config'));
function configure() {
  const v = select.value;
  if (v === 'loaded') setStock(world, (d) => 20 / d);
  else if (v === 'correct') setStock(world, (d) => 0.625 * d);
  else setTable(world, generate(TABLES[v]));
}
select.addEventListener('change', configure);
configure();

let frame = 0;
let last = performance.now();
let average = 0;
engine.runRenderLoop(() => {
  setFrame(world, frame++);
  world.scene.render();
  const now = performance.now();
  average = average ? 0.9 * average + 0.1 * (now - last) : now - last;
  last = now;
  window.specgenFrames = frame;
  if (frame % 10 === 0) {
    readout.textContent = `${backend}, Babylon.js ${/** @type {any} */ (engine.constructor).Version}: frame time ${average.toFixed(1)} ms`;
    // What packages/engine-tests/tests/babylon.rs waits for.
    document.getElementById('status').textContent = JSON.stringify({ done: true, readout: readout.textContent });
  }
});
