// The playground page: reads the address, asks the library (compiled to
// WebAssembly) for everything numeric, draws the live render with the
// shader code the library emits, and reports in #status.

import init, { Playground } from './specgen_web.js';
import { WebGpuRenderer, WebGl2Renderer, ShaderError } from './gpu.js';

const $ = (id) => document.getElementById(id);

/// The contract of #status (see docs/playground.md).
const status = {
  ready: false,
  backend: null,
  error: null,
  mean_delta_e: null,
  gpu_cpu_max_abs_diff: null,
};

function publish(changes) {
  Object.assign(status, changes);
  $('status').textContent = JSON.stringify(status);
}

// The page's controls (element `c-KEY`), by address key.
const CONTROL_KEYS = [
  'n', 'method', 'mode', 'min', 'max', 'dispersion', 'material', 'cmf', 'basis', 'frames',
  'reference-line', 'no-correct', 'background', 'spread', 'medium', 'ior', 'abbe',
  'gltf-dispersion', 'format', 'snippet', 'debug',
];
// Each control's default, omitted from the address when equal ('' where the
// library chooses), and the methods it applies to (null: every method): both
// from Playground.flags(), the library's description of every key.
let CONTROLS = {};
let methodsOf = {};

let playground;
let renderer;
let liveScene = null;
let generation = 0;   // the change being drawn; a newer one cancels older work

function cmfDefault(method) {
  return method === 'spectral' ? 'cie1931' : 'wyman';
}

/// The address the controls describe, defaults left out, and the settings
/// the chosen method does not read (unless `changed` is one: the library
/// refuses it, as the command line does). The page's own `backend` and
/// `verify` are carried over from the current address.
function queryFromControls(changed) {
  const params = new URLSearchParams();
  const method = $('c-method').value;
  for (const [key, fallback] of Object.entries(CONTROLS)) {
    const el = $(`c-${key}`);
    if (methodsOf[key] && !methodsOf[key].includes(method) && key !== changed) continue;
    if (typeof fallback === 'boolean') {
      if (el.checked) params.append(key, '');
    } else {
      const value = el.value.trim();
      if (value === '' || value === fallback) continue;
      if (key === 'cmf' && value === cmfDefault($('c-method').value)) continue;
      params.append(key, value);
    }
  }
  const current = new URLSearchParams(location.search);
  for (const key of ['backend', 'verify']) {
    if (current.has(key)) params.append(key, current.get(key));
  }
  // Switches read best bare: `&snippet`, not `&snippet=`.
  return params.toString().replace(/=(&|$)/g, '$1');
}

/// Fill the controls from the address (what the library accepted is shown
/// again after it has read it).
function controlsFromQuery(summary) {
  const params = new URLSearchParams(location.search);
  for (const [key, fallback] of Object.entries(CONTROLS)) {
    const el = $(`c-${key}`);
    if (typeof fallback === 'boolean') {
      el.checked = params.has(key) && !['0', 'false'].includes(params.get(key));
    } else {
      el.value = params.has(key) ? params.get(key) : fallback;
    }
  }
  if (summary && summary.ok) {
    $('c-cmf').value = summary.cmf;
    $('c-material').value = summary.material ?? '';
  }
}

function fillSelect(id, values, labels = values) {
  const el = $(id);
  for (let i = 0; i < values.length; i++) {
    const option = document.createElement('option');
    option.value = values[i];
    option.textContent = labels[i];
    el.append(option);
  }
}

function putImage(canvas, rgba, width, height) {
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  ctx.putImageData(new ImageData(new Uint8ClampedArray(rgba), width, height), 0, 0);
}

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));

function optics(summary) {
  const gltf = summary.gltf_dispersion !== null;
  return { ior: summary.ior, dispersion: gltf ? summary.gltf_dispersion : summary.abbe, gltf };
}

/// Compile the emitted code for the current settings on the current backend.
async function compile(summary) {
  const constants = renderer.name === 'webgpu' ? playground.shader_wgsl() : playground.shader_glsl();
  await renderer.program(constants, summary.samples, summary.frames > 1, optics(summary).gltf);
}

/// Draw the live render, accumulating the sequence's frames a few per
/// animation frame so the average is seen converging.
async function drawLive(summary, mine) {
  // The background and the view change with the scene; both are cheap to send.
  renderer.destroy(liveScene);
  liveScene = renderer.scene(playground.background_width(), summary.size,
    playground.background(), summary.size, playground.view());
  liveScene.latest = 0;
  const m = summary.frames;
  const perTick = Math.max(1, Math.ceil(m / 30));
  for (let first = 0; first < m; first += perTick) {
    const count = Math.min(perTick, m - first);
    renderer.frames(liveScene, optics(summary), first, count, false);
    await renderer.show(liveScene);
    $('accumulated').textContent = m > 1 ? `${first + count} of ${m} frames accumulated` : '';
    if (first + count < m) {
      await nextFrame();
      if (mine !== generation) return false;
    }
  }
  await renderer.finish();
  return mine === generation;
}

/// Render the bench on the GPU into a float target and compare it with the
/// library's CPU model of the same shader.
async function verify(summary) {
  const size = summary.bench_size;
  const bench = renderer.scene(size, size, playground.bench_background(), size, playground.bench_view());
  try {
    renderer.frames(bench, optics(summary), 0, summary.frames, true);
    const gpu = await renderer.read(bench);
    const cpu = playground.bench_model();
    return Playground.max_abs_diff(gpu, cpu);
  } finally {
    renderer.destroy(bench);
  }
}

/// Apply the current address: rebuild, draw, score, report.
async function refresh({ runVerify = false } = {}) {
  const mine = ++generation;
  publish({ ready: false });
  const t0 = performance.now();
  const summary = JSON.parse(playground.update(location.search));
  if (!summary.ok) {
    $('error').textContent = `specgen: ${summary.error}`;
    $('error').hidden = false;
    publish({ ready: true, error: summary.error });
    return;
  }
  $('error').hidden = true;
  $('code').textContent = playground.code();
  $('command').textContent = summary.command;
  $('caption').textContent = summary.caption;
  try {
    await compile(summary);
  } catch (e) {
    if (!(e instanceof ShaderError)) throw e;
    $('error').textContent = `shader: ${e.message}`;
    $('error').hidden = false;
    publish({ ready: true, error: `the ${renderer.name} shader did not compile: ${e.message}` });
    return;
  }
  if (!(await drawLive(summary, mine))) return;
  const t1 = performance.now();
  // Let the live render reach the screen before the CPU's turn.
  await nextFrame();
  if (mine !== generation) return;
  const t2 = performance.now();
  const stats = JSON.parse(playground.render_cpu());
  putImage($('truth'), playground.truth_rgba(), summary.size, summary.size);
  putImage($('heat'), playground.heat_rgba(), summary.size, summary.size);
  const t3 = performance.now();
  $('stats').textContent = `CIEDE2000 truth vs approximation: mean ${stats.mean.toFixed(3)}, ` +
    `p99 ${stats.p99.toFixed(3)}, max ${stats.max.toFixed(3)}` +
    (stats.first_frame_mean === null ? '' :
      `; frame 0 alone: mean ${stats.first_frame_mean.toFixed(3)}, the ${summary.frames}-frame average: ${stats.mean.toFixed(3)}`);
  $('scale').textContent = `0 … ${stats.scale}+`;
  $('plot').innerHTML = playground.plot_svg();
  const t4 = performance.now();
  $('timings').textContent = `GPU render ${(t1 - t0).toFixed(1)} ms (${renderer.name}), ` +
    `CPU truth + ΔE ${(t3 - t2).toFixed(1)} ms, plot ${(t4 - t3).toFixed(1)} ms`;
  $('timings').dataset.gpuMs = (t1 - t0).toFixed(3);
  $('timings').dataset.cpuMs = (t3 - t2).toFixed(3);
  let diff = null;
  if (runVerify || summary.verify) {
    diff = await verify(summary);
    if (mine !== generation) return;
    $('verified').textContent = `GPU vs CPU model on the bench: largest difference ${diff.toExponential(3)}` +
      (diff <= 1e-3 ? ' (within 1e-3)' : ' (MORE than 1e-3)');
  }
  publish({ ready: true, error: null, mean_delta_e: stats.mean, gpu_cpu_max_abs_diff: diff });
}

function onControlChange(event) {
  if (event && event.target.id === 'c-method') {
    // Keep the observer following the method unless one was chosen.
    const cmf = $('c-cmf');
    if (cmf.value === cmfDefault(event.target.value === 'spectral' ? 'diagonal' : 'spectral')) {
      cmf.value = cmfDefault(event.target.value);
    }
  }
  const query = queryFromControls(event ? event.target.id.replace(/^c-/, '') : null);
  history.replaceState(null, '', query ? `?${query}` : location.pathname);
  refresh().catch(fail);
}

function fail(e) {
  publish({ ready: true, error: `the page failed: ${e && e.message ? e.message : e}` });
  if (e && e.stack) $("error").dataset.stack = e.stack;
  $('error').textContent = status.error;
  $('error').hidden = false;
}

async function start() {
  await init();
  playground = new Playground();
  const described = Object.fromEntries(JSON.parse(Playground.flags()).map((f) => [f.key, f]));
  for (const key of CONTROL_KEYS) {
    const f = described[key];
    CONTROLS[key] = f.kind === 'switch' ? false : (f.default ?? '');
    methodsOf[key] = f.methods;
  }
  const lists = JSON.parse(Playground.choices());
  for (const [id, values] of Object.entries(lists)) {
    if (id === 'material') fillSelect('c-material', ['', ...values], ['(the dispersion model)', ...values]);
    else if (id === 'medium') fillSelect('c-medium', ['', ...values], ['(the material, or N-BK7)', ...values]);
    else if (id === 'cmf') fillSelect('c-cmf', values);
    else if (id === 'basis') fillSelect('c-basis', ['', ...values], ['(the best in the space)', ...values]);
    else fillSelect(`c-${id}`, values);
  }
  const wanted = new URLSearchParams(location.search).get('backend') ?? 'auto';
  const canvas = $('live');
  canvas.width = canvas.height = 512;
  if (wanted === 'webgpu' || wanted === 'auto') renderer = await WebGpuRenderer.create(canvas);
  if (!renderer && wanted !== 'webgpu') renderer = WebGl2Renderer.create(canvas);
  if (!renderer) {
    publish({ ready: true, error: `no ${wanted === 'auto' ? 'WebGPU or WebGL2' : wanted} in this browser` });
    return;
  }
  publish({ backend: renderer.name });
  $('backend').textContent = renderer.name === 'webgpu' ? 'WebGPU (--format wgsl --snippet)' : 'WebGL2 (--format glsl --snippet)';
  const summary = JSON.parse(playground.update(location.search));
  controlsFromQuery(summary);
  for (const el of document.querySelectorAll('#controls input, #controls select')) {
    el.addEventListener('change', onControlChange);
  }
  $('split').addEventListener('input', () => {
    $('truth').style.clipPath = `inset(0 0 0 ${$('split').value}%)`;
  });
  $('verify').addEventListener('click', () => refresh({ runVerify: true }).catch(fail));
  $('copy').addEventListener('click', () => navigator.clipboard?.writeText($('code').textContent));
  $('download').addEventListener('click', () => {
    const ext = { text: 'txt', glsl: 'glsl', cpp: 'hpp', json: 'json', wgsl: 'wgsl', hlsl: 'hlsl', msl: 'metal', rust: 'rs' };
    const blob = new Blob([$('code').textContent], { type: 'text/plain' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `specgen.${ext[$('c-format').value] ?? 'txt'}`;
    a.click();
    URL.revokeObjectURL(a.href);
  });
  $('copy-command').addEventListener('click', () => navigator.clipboard?.writeText($('command').textContent));
  await refresh();
}

/// The live render read back and compared with the library's CPU model of
/// the shader on the live scene: the largest difference and how many pixels
/// differ by more than 1e-3 (a sample landing within float rounding of a
/// region's edge may fetch the texel beside it). For tests and the curious.
window.specgenLiveAgreement = async () => {
  const gpu = await renderer.read(liveScene);
  const cpu = playground.live_model();
  let over = 0;
  for (let i = 0; i < gpu.length; i += 4) {
    const d = Math.max(Math.abs(gpu[i] - cpu[i]), Math.abs(gpu[i + 1] - cpu[i + 1]), Math.abs(gpu[i + 2] - cpu[i + 2]));
    if (!(d <= 1e-3)) over++;
  }
  return { max_abs_diff: Playground.max_abs_diff(gpu, cpu), pixels_over: over, pixels: gpu.length / 4 };
};

start().catch(fail);
