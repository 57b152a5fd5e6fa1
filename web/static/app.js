// The playground page: reads the address, asks the library (compiled to
// WebAssembly) for everything numeric, draws the live render with the
// shader code the library emits, and reports in #status.
//
// Every value is checked by the library before any GPU work; the controls
// are built from the library's own description of them (Playground.flags());
// what the page cannot draw on the GPU it says in a visible notice and shows
// the library's CPU model of the shader instead.

import init, { Playground } from './specgen_web.js';
import { WebGpuRenderer, WebGl2Renderer, ShaderError, LIMITS } from './gpu.js';

const $ = (id) => document.getElementById(id);

/// The contract of #status (see docs/playground.md).
const status = {
  ready: false,
  backend: null,
  error: null,
  gpu: null,
  layout: null,
  accumulate: null,
  frames_drawn: null,
  mean_delta_e: null,
  gpu_cpu_max_abs_diff: null,
  taa_history: null,
  renders: 0,
};

function publish(changes) {
  Object.assign(status, changes);
  $('status').textContent = JSON.stringify(status);
}

/// The code panel shows at most this many bytes; the download has it all.
const CODE_PANEL_MAX_BYTES = 2 * 1024 * 1024;

/// Longest part of an address key the page quotes, as the library cuts values.
const QUOTED_CHARS = 40;

const GROUPS = { constants: 'Constants', output: 'Code panel', scene: 'Scene', frames: 'Accumulating frames', page: 'Page' };
const EMPTY_CHOICE = { cmf: "(the method's)", material: '(none: the model)', medium: "(the material's)" };
const PLACEHOLDER = {
  ior: "(the medium's)", abbe: "(the medium's)", 'gltf-dispersion': '(use Abbe)',
  primaries: 'xr,yr,xg,yg,xb,yb', white: '0.3127,0.3290',
};
const EXTENSION = { text: 'txt', glsl: 'glsl', cpp: 'hpp', json: 'json', wgsl: 'wgsl', hlsl: 'hlsl', msl: 'metal', rust: 'rs' };

let playground;
let controls = [];          // Playground.flags()
let renderer = null;
let rendererFor = null;      // the backend setting the renderer was made for
let noGpu = null;            // why there is no renderer
let liveScene = null;
let generation = 0;          // the change being drawn; a newer one supersedes older work
let cancelRequested = false;
let recovering = false;

// ------------------------------------------------------------ small helpers

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));

function cut(text) {
  const chars = [...text];
  return chars.length <= QUOTED_CHARS ? text : `${chars.slice(0, QUOTED_CHARS).join('')}…`;
}

function show(id, text) {
  const el = $(id);
  el.textContent = text ?? '';
  el.hidden = !text;
}

function putImage(canvas, rgba, width, height) {
  canvas.width = width;
  canvas.height = height;
  canvas.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(rgba), width, height), 0, 0);
}

function progress(text) {
  $('progress').hidden = !text;
  $('progress-text').textContent = text ?? '';
}

function bytes(n) {
  return n < 1024 * 1024 ? `${(n / 1024).toFixed(1)} kB` : `${(n / 1024 / 1024).toFixed(1)} MB`;
}

/// Copy `text` and say so beside the button; a refusal by the browser is
/// said too, never thrown.
async function copyText(text, feedbackId) {
  const fb = $(feedbackId);
  let ok = false;
  try {
    if (!navigator.clipboard) throw new Error('no clipboard');
    await navigator.clipboard.writeText(text);
    ok = true;
  } catch {
    ok = false;
  }
  fb.textContent = ok ? 'copied' : 'copy refused by the browser: select the text and copy it by hand';
  fb.classList.toggle('failed', !ok);
  fb.dataset.result = ok ? 'copied' : 'failed';
  clearTimeout(fb.timer);
  fb.timer = setTimeout(() => { fb.textContent = ''; }, 4000);
}

// ------------------------------------------------------------ controls

function buildControls() {
  const groups = {};
  for (const [id, title] of Object.entries(GROUPS)) {
    const fieldset = document.createElement('fieldset');
    const legend = document.createElement('legend');
    legend.textContent = title;
    fieldset.append(legend);
    groups[id] = fieldset;
  }
  for (const c of controls) {
    const row = document.createElement('div');
    row.className = `control ${c.kind === 'switch' ? 'switch' : ''}`;
    row.dataset.key = c.key;
    const label = document.createElement('label');
    label.htmlFor = `c-${c.key}`;
    label.title = c.help;
    let el;
    if (c.kind === 'choice') {
      el = document.createElement('select');
      const values = c.default === null ? ['', ...c.choices] : c.choices;
      for (const v of values) {
        const option = document.createElement('option');
        option.value = v;
        option.textContent = v === '' ? (EMPTY_CHOICE[c.key] ?? '(default)') : v;
        el.append(option);
      }
    } else {
      el = document.createElement('input');
      el.type = { int: 'number', number: 'number', switch: 'checkbox', text: 'text' }[c.kind] ?? 'text';
      if (c.kind === 'int') el.step = '1';
      if (c.kind === 'number') el.step = 'any';
      if (c.kind !== 'switch') {
        el.placeholder = PLACEHOLDER[c.key] ?? (c.default ?? '');
        el.autocomplete = 'off';
        el.spellcheck = false;
      }
    }
    el.id = `c-${c.key}`;
    el.name = c.key;
    el.title = c.help;
    const doc = document.createElement('a');
    doc.className = 'doc';
    doc.href = `docs/${c.doc}`;
    doc.target = '_blank';
    doc.rel = 'noopener';
    doc.textContent = '?';
    doc.title = `${c.help} (docs/${c.doc.split('#')[0]})`;
    doc.setAttribute('aria-label', `${c.label}: documentation`);
    if (c.kind === 'switch') {
      label.append(el, ` ${c.label}`);
      row.append(label, doc);
    } else {
      label.textContent = c.label;
      row.append(label, el, doc);
    }
    el.addEventListener('change', onControlChange);
    (groups[c.group] ?? groups.page).append(row);
  }
  $('groups').replaceChildren(...Object.values(groups).filter((g) => g.children.length > 1));
}

function isSwitch(c) { return c.kind === 'switch'; }

/// The address the controls describe: defaults, and controls the method does
/// not read, left out.
function queryFromControls() {
  const params = new URLSearchParams();
  for (const c of controls) {
    const el = $(`c-${c.key}`);
    if (el.disabled) continue;
    if (isSwitch(c)) {
      if (el.checked) params.append(c.key, '');
      continue;
    }
    const value = el.value.trim();
    if (value === '' || value === c.default) continue;
    params.append(c.key, value);
  }
  // Switches read best bare: `&snippet`, not `&snippet=`.
  return params.toString().replace(/=(&|$)/g, '$1');
}

/// Fill the controls from the address; what the library read (the observer,
/// a material's catalogue name) is shown as it read it.
function controlsFromAddress(summary) {
  const params = new URLSearchParams(location.search);
  for (const c of controls) {
    const el = $(`c-${c.key}`);
    if (isSwitch(c)) {
      el.checked = params.has(c.key) && !['0', 'false'].includes(params.get(c.key));
    } else {
      el.value = params.has(c.key) ? params.get(c.key) : (c.default ?? '');
    }
  }
  if (summary.ok) {
    if (['cmf', 'lut', 'analytic'].some((k) => params.has(k))) $('c-cmf').value = summary.cmf;
    if (params.has('material')) $('c-material').value = summary.material ?? '';
    if (params.has('samples') && !params.has('n')) $('c-n').value = String(summary.samples);
  }
}

function setInactive(inactive) {
  for (const c of controls) {
    const el = $(`c-${c.key}`);
    const off = inactive.includes(c.key);
    el.disabled = off;
    el.closest('.control').classList.toggle('disabled', off);
    el.title = off ? `${c.help} (not read by this method)` : c.help;
  }
}

function onControlChange() {
  const query = queryFromControls();
  const url = query ? `?${query}` : location.pathname;
  if (`?${query}` !== location.search && !(query === '' && location.search === '')) {
    history.pushState(null, '', url);
  }
  refresh().catch(fail);
}

// ------------------------------------------------------------ the GPU

/// Make the renderer the `backend` setting asks for; values were checked
/// before this is called.
async function setUpRenderer(backend) {
  if (renderer && rendererFor === backend) return;
  if (renderer) renderer.release();
  renderer = null;
  liveScene = null;
  rendererFor = backend;
  noGpu = null;
  try {
    if (backend === 'webgpu' || backend === 'auto') renderer = await WebGpuRenderer.create(onGpuLost);
    if (!renderer && backend !== 'webgpu') renderer = WebGl2Renderer.create(onGpuLost);
  } catch (e) {
    renderer = null;
    noGpu = `the GPU could not be set up (${e.message})`;
  }
  if (!renderer && !noGpu) {
    noGpu = `this browser offers no ${backend === 'auto' ? 'WebGPU or WebGL2' : backend === 'webgpu' ? 'WebGPU' : 'WebGL2'}`;
  }
  publish({ backend: renderer ? renderer.name : null });
  $('backend').textContent = renderer
    ? (renderer.name === 'webgpu' ? 'WebGPU (--format wgsl --snippet)' : 'WebGL2 (--format glsl --snippet)')
    : 'the CPU only (no GPU interface)';
}

/// A lost device or context: drop it, make a new one, draw again.
function onGpuLost(which, why) {
  if (recovering) return;
  recovering = true;
  renderer = null;
  liveScene = null;
  const wanted = rendererFor;
  rendererFor = null;
  show('gpu-notice', `The ${which} device was lost (${why}); setting it up again…`);
  (async () => {
    await setUpRenderer(wanted);
    recovering = false;
    await refresh();
  })().catch(fail);
}

/// Compile the emitted code for the current settings on the current backend.
/// Past the compiler's limit for constants the emitted buffer form is
/// compiled instead, with the table's data in a buffer or texture.
async function compile(summary) {
  const buffer = usesBuffer(summary);
  const code = renderer.name === 'webgpu' ? playground.shader_wgsl(buffer) : playground.shader_glsl(buffer);
  const data = buffer ? playground.table_data() : null;
  await renderer.program(code, summary.samples, summary.frames > 1, optics(summary).gltf, data);
}

/// Whether the live render of `summary` reads the table from a buffer.
function usesBuffer(summary) {
  return summary.matrices > LIMITS[renderer.name].matrices;
}

/// How the frames of `summary` are accumulated: TAA (per-pixel sets and the
/// engine's history) or the running box average.
function accumulation(summary) {
  return {
    taa: summary.accumulate === 'taa' && summary.frames > 1,
    alpha: summary.alpha,
    gamma: summary.gamma,
    sets: summary.frames,
  };
}

/// The library's interleave tile, as the renderers take it.
function tile(summary) {
  return { width: summary.tile_width, height: summary.tile_height, texels: playground.tile() };
}

function optics(summary) {
  const gltf = summary.gltf_dispersion !== null;
  return { ior: summary.ior, dispersion: gltf ? summary.gltf_dispersion : summary.abbe, gltf };
}

/// Why the live render of `summary` is not attempted on this renderer, or null.
function refusal(summary) {
  const limit = LIMITS[renderer.name];
  const table = `${summary.samples} × ${summary.frames} = ${summary.matrices} matrices`;
  // On a software rasteriser a frame's time grows with the table's size
  // (the constant arrays are copied for every pixel shaded); read from a
  // buffer, with the samples of a frame.
  const soft = limit.software;
  const perFrame = soft.secondsPerFrame + (usesBuffer(summary)
    ? soft.secondsPerBufferSample * summary.samples
    : soft.secondsPerMatrix * summary.matrices);
  const seconds = summary.drawn_frames * perFrame;
  if (renderer.software && soft.frameSeconds && perFrame > soft.frameSeconds) {
    return `The live render is not drawn: ${renderer.adapter} rasterises on the CPU, and one frame of ${table} ` +
      `would hold the page for about ${perFrame.toFixed(1)} s (${renderer.name} draws on the page's own thread). ` +
      'The CPU model of the shader is shown instead; the code, plot and truth are complete.';
  }
  if (renderer.software && seconds > soft.budgetSeconds) {
    return `The live render is not drawn: ${renderer.adapter} rasterises on the CPU, and ${table} over ${summary.drawn_frames} ` +
      `frames would take about ${Math.round(seconds)} s there. The CPU model of the shader is shown instead; the code, plot and truth are complete.`;
  }
  return null;
}

/// Draw the live render, accumulating the sequence's frames a few per
/// animation frame so the average is seen converging. Returns 'done',
/// 'cancelled' or 'superseded'.
async function drawLive(summary, mine) {
  renderer.destroy(liveScene);
  liveScene = renderer.scene(playground.background_width(), summary.size,
    playground.background(), summary.size, playground.view(), tile(summary));
  liveScene.toSrgb = playground.display_matrix();
  const m = summary.drawn_frames;
  const how = accumulation(summary);
  const kind = how.taa ? `TAA, α = ${how.alpha}, γ = ${how.gamma}` : 'box average';
  const perTick = Math.max(1, Math.ceil(m / 30));
  for (let first = 0; first < m; first += perTick) {
    const count = Math.min(perTick, m - first);
    renderer.frames(liveScene, optics(summary), first, count, false, how);
    await renderer.show(liveScene, $('live'));
    if (mine !== generation) return 'superseded';
    $('accumulated').textContent = m > 1 ? `${first + count} of ${m} frames accumulated (${kind})` : '';
    if (m > 1) progress(`drawing: ${first + count} of ${m} frames`);
    if (first + count < m) {
      await nextFrame();
      if (mine !== generation) return 'superseded';
      if (cancelRequested) return 'cancelled';
    }
  }
  await renderer.finish();
  return mine === generation ? 'done' : 'superseded';
}

/// Draw `count` frames of the bench as `how` says and read them back.
async function drawBench(summary, count, how) {
  const size = summary.bench_size;
  const bench = renderer.scene(size, size, playground.bench_background(), size, playground.bench_view(), tile(summary));
  try {
    renderer.frames(bench, optics(summary), 0, count, true, how);
    return await renderer.read(bench);
  } finally {
    renderer.destroy(bench);
  }
}

/// How far `gpu` is from `cpu`: the largest difference, and the pixels
/// beyond 1e-3.
function agreement(gpu, cpu) {
  let over = 0;
  for (let i = 0; i < gpu.length; i += 4) {
    const d = Math.max(Math.abs(gpu[i] - cpu[i]), Math.abs(gpu[i + 1] - cpu[i + 1]), Math.abs(gpu[i + 2] - cpu[i + 2]));
    if (!(d <= 1e-3)) over++;
  }
  return { max_abs_diff: Playground.max_abs_diff(gpu, cpu), pixels_over: over, pixels: gpu.length / 4 };
}

/// Render the bench on the GPU into a float target and compare it with the
/// library's CPU model of the same shader. Returns the largest difference
/// and, under TAA, what was compared: the last of M frames alone (each pixel
/// its own set, through the resolve pass with α = 1) and the whole history
/// after the frames the live render draws (null otherwise). The largest
/// difference is the larger of the two.
async function verify(summary) {
  const how = accumulation(summary);
  if (!how.taa) {
    const gpu = await drawBench(summary, summary.drawn_frames, how);
    return { diff: Playground.max_abs_diff(gpu, playground.bench_model()), history: null };
  }
  const frame = await drawBench(summary, summary.frames, { ...how, alpha: 1 });
  const frameDiff = Playground.max_abs_diff(frame, playground.bench_frame_model());
  const history = agreement(await drawBench(summary, summary.drawn_frames, how), playground.bench_model());
  history.frame_max_abs_diff = frameDiff;
  history.frames = summary.drawn_frames;
  return { diff: Math.max(frameDiff, history.max_abs_diff), history };
}

// ------------------------------------------------------------ one change

function showCode() {
  const total = playground.code_len();
  const code = $('code');
  if (total <= CODE_PANEL_MAX_BYTES) {
    code.textContent = playground.code_head(total);
    delete code.dataset.truncated;
    $('code-size').textContent = '';
  } else {
    code.textContent = playground.code_head(CODE_PANEL_MAX_BYTES);
    code.dataset.truncated = String(total);
    $('code-size').textContent = `The panel shows the first ${bytes(CODE_PANEL_MAX_BYTES)} of ${bytes(total)}; download has it all.`;
  }
}

/// Run `f` with `setAttribute('style', …)` done through the CSSOM. The
/// plotting library measures its text in a browser with a hidden element
/// whose style it sets as an attribute, which the page's policy (no inline
/// style) refuses; the same declarations set through the CSSOM are allowed.
function withCssomStyles(f) {
  const original = Element.prototype.setAttribute;
  Element.prototype.setAttribute = function setAttribute(name, value) {
    if (String(name).toLowerCase() === 'style') {
      this.style.cssText = String(value);
      return undefined;
    }
    return original.call(this, name, value);
  };
  try {
    return f();
  } finally {
    Element.prototype.setAttribute = original;
  }
}

/// The plot's SVG, parsed as XML and adopted: no markup goes through innerHTML.
function showPlot() {
  const doc = new DOMParser().parseFromString(withCssomStyles(() => playground.plot_svg()), 'image/svg+xml');
  const svg = doc.documentElement;
  if (svg.nodeName !== 'svg' || doc.getElementsByTagName('parsererror').length) {
    $('plot').replaceChildren();
    return;
  }
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', 'specgen plot: the samples, their weights and matrices');
  $('plot').replaceChildren(document.importNode(svg, true));
}

function showStats(summary, stats) {
  $('stats').textContent = `CIEDE2000 truth vs approximation: mean ${stats.mean.toFixed(3)}, ` +
    `p99 ${stats.p99.toFixed(3)}, max ${stats.max.toFixed(3)}` +
    (stats.first_frame_mean === null ? '' :
      `; frame 0 alone: mean ${stats.first_frame_mean.toFixed(3)}, the ${summary.frames}-frame average: ${stats.mean.toFixed(3)}`);
  $('scale').textContent = `0 … ${stats.scale}+`;
  $('tick-mid').textContent = String(stats.scale / 2);
  $('tick-max').textContent = `${stats.scale}+`;
  putImage($('bar'), playground.heat_bar_rgba(256), 256, 1);
  $('heat').setAttribute('aria-label', `CIEDE2000 heat map: mean ${stats.mean.toFixed(3)}, p99 ${stats.p99.toFixed(3)}, max ${stats.max.toFixed(3)}`);
  $('truth').setAttribute('aria-label', `the spectral truth: ${summary.caption ? 'a prism' : ''} seen through ${summary.medium}`);
}

/// Apply the current address: check it, draw, score, report.
async function refresh({ runVerify = false, fromAddress = false } = {}) {
  const mine = ++generation;
  cancelRequested = false;
  publish({ ready: false });
  progress('building the table…');
  const t0 = performance.now();
  const summary = JSON.parse(playground.update(location.search));
  show('ignored', summary.ignored.length
    ? `Ignored (not settings of this page): ${summary.ignored.map(cut).join(', ')}`
    : null);
  if (fromAddress) controlsFromAddress(summary);
  if (!summary.ok) {
    show('error', `specgen: ${summary.error}`);
    if (!fromAddress) {
      progress(null);
      publish({ ready: true, error: summary.error, renders: status.renders + 1 });
      return;
    }
    // A bad first address: the defaults are drawn under the error.
  } else {
    show('error', null);
  }
  setInactive(summary.inactive);
  await setUpRenderer(summary.backend);
  if (mine !== generation) return;
  showCode();
  $('command').textContent = summary.command;
  $('download-data').hidden = !summary.data;
  $('caption').textContent = summary.caption;

  let gpuNote = noGpu ? `The live render needs a GPU interface, but ${noGpu}. ` +
    'The code, command line, plot, truth and the CPU model of the shader below still work.' : null;
  let drawn = false;
  if (renderer && !gpuNote) gpuNote = refusal(summary);
  if (renderer && !gpuNote) {
    progress('compiling the shader…');
    try {
      await compile(summary);
    } catch (e) {
      if (!(e instanceof ShaderError)) throw e;
      const line = (e.message.split('\n').find((l) => l.trim()) ?? e.message).trim().slice(0, 200);
      gpuNote = `The ${renderer.name} shader for ${summary.samples} × ${summary.frames} = ${summary.matrices} matrices did not compile ` +
        `(${line}); the table may be too large for shader constants in this browser. ` +
        'The CPU model of the shader is shown instead; the code, plot and truth are complete.';
    }
    if (mine !== generation) return;
    if (!gpuNote) {
      progress(summary.frames > 1 ? `drawing: 0 of ${summary.drawn_frames} frames` : 'drawing…');
      const result = await drawLive(summary, mine);
      if (result === 'superseded') return;
      if (result === 'cancelled') {
        gpuNote = `Cancelled after ${$('accumulated').textContent || 'a few frames'}.`;
      } else {
        drawn = true;
      }
    }
  }
  const t1 = performance.now();
  progress('the spectral truth…');
  // Let the live render reach the screen before the CPU's turn.
  await nextFrame();
  if (mine !== generation) return;
  const t2 = performance.now();
  const stats = JSON.parse(playground.render_cpu());
  putImage($('truth'), playground.truth_rgba(), summary.size, summary.size);
  putImage($('heat'), playground.heat_rgba(), summary.size, summary.size);
  if (!drawn && !(gpuNote && gpuNote.startsWith('Cancelled'))) {
    putImage($('live'), playground.approximation_rgba(), summary.size, summary.size);
  }
  const cpuModel = !drawn && !(gpuNote && gpuNote.startsWith('Cancelled'));
  $('label-live').textContent = cpuModel ? 'CPU model' : 'GPU render';
  $('left-is').textContent = cpuModel ? 'the CPU model of the shader' : 'the GPU';
  $('live').setAttribute('aria-label', `${cpuModel ? 'the CPU model of the shader' : 'the live GPU render'}: ${summary.caption}`);
  const t3 = performance.now();
  showStats(summary, stats);
  showPlot();
  show('gpu-notice', gpuNote);
  const t4 = performance.now();
  $('timings').textContent = (drawn ? `GPU render ${(t1 - t0).toFixed(1)} ms (${renderer.name}), ` : '') +
    `CPU truth + ΔE ${(t3 - t2).toFixed(1)} ms, plot ${(t4 - t3).toFixed(1)} ms`;
  $('timings').dataset.gpuMs = drawn ? (t1 - t0).toFixed(3) : '';
  $('timings').dataset.cpuMs = (t3 - t2).toFixed(3);
  let diff = null;
  let history = null;
  if (drawn && (runVerify || summary.verify)) {
    progress('verifying…');
    ({ diff, history } = await verify(summary));
    if (mine !== generation) return;
    $('verified').textContent = `GPU vs CPU model on the bench: largest difference ${diff.toExponential(3)}` +
      (diff <= 1e-3 ? ' (within 1e-3)' : ' (MORE than 1e-3)') +
      (history === null ? '' : `: one frame of per-pixel sets ${history.frame_max_abs_diff.toExponential(3)}, ` +
        `the TAA history after ${history.frames} frames ${history.max_abs_diff.toExponential(3)}`);
  } else if (runVerify) {
    $('verified').textContent = 'Nothing to verify: the live render was not drawn on the GPU.';
  }
  progress(null);
  if (!$('timings').dataset.readyMs) $('timings').dataset.readyMs = performance.now().toFixed(1);
  publish({
    ready: true,
    error: summary.ok ? null : summary.error,
    gpu: gpuNote,
    layout: drawn ? (usesBuffer(summary) ? 'buffer' : 'constants') : null,
    accumulate: drawn && summary.frames > 1 ? summary.accumulate : null,
    frames_drawn: drawn ? summary.drawn_frames : null,
    mean_delta_e: stats.mean,
    gpu_cpu_max_abs_diff: diff,
    taa_history: history,
    renders: status.renders + 1,
  });
}

function fail(e) {
  progress(null);
  publish({ ready: true, error: `the page failed: ${e && e.message ? e.message : e}`, renders: status.renders + 1 });
  if (e && e.stack) $('error').dataset.stack = e.stack;
  show('error', status.error);
}

// ------------------------------------------------------------ start

/// Offer `bytes` as a file named `name`.
function download(bytes, type, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([bytes], { type }));
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 0);
}

async function start() {
  progress('loading the library…');
  await init();
  playground = new Playground();
  controls = JSON.parse(Playground.flags());
  buildControls();
  $('split').addEventListener('input', () => {
    $('truth').style.clipPath = `inset(0 0 0 ${$('split').value}%)`;
  });
  $('verify').addEventListener('click', () => refresh({ runVerify: true }).catch(fail));
  $('cancel').addEventListener('click', () => { cancelRequested = true; });
  $('copy').addEventListener('click', () => copyText(new TextDecoder().decode(playground.code_bytes()), 'copy-done'));
  $('copy-command').addEventListener('click', () => copyText($('command').textContent, 'copy-command-done'));
  $('share').addEventListener('click', () => copyText(location.href, 'share-done'));
  $('reset').addEventListener('click', () => {
    if (location.search) history.pushState(null, '', location.pathname);
    refresh({ fromAddress: true }).catch(fail);
  });
  $('download').addEventListener('click', () =>
    download(playground.code_bytes(), 'text/plain', `specgen.${EXTENSION[$('c-format').value] ?? 'txt'}`));
  // The buffer form's numbers, named as the command line shown names them.
  $('download-data').addEventListener('click', () =>
    download(playground.table_data(), 'application/octet-stream', 'specgen-data.bin'));
  // Back and Forward move through settings.
  window.addEventListener('popstate', () => refresh({ fromAddress: true }).catch(fail));
  await refresh({ fromAddress: true });
}

/// The live render read back and compared with the library's CPU model of
/// the shader on the live scene: the largest difference and how many pixels
/// differ by more than 1e-3 (a sample landing within float rounding of a
/// region's edge may fetch the texel beside it). For tests and the curious.
window.specgenLiveAgreement = async () => agreement(await renderer.read(liveScene), playground.live_model());

/// The live render's float target as read back (RGBA f32, rows from the
/// top): for tests that compare two ways of accumulating.
window.specgenLiveImage = async () => renderer.read(liveScene);

/// Compile the current table's shader on this backend without drawing: null
/// when it compiles, else the compiler's words. For tests and for checking
/// what a browser takes past the page's limits.
window.specgenCompileCheck = async () => {
  const summary = JSON.parse(playground.update(location.search));
  try {
    await compile(summary);
    return null;
  } catch (e) {
    if (!(e instanceof ShaderError)) throw e;
    return e.message;
  }
};

/// The library's state, for tests (the download's bytes, for one).
window.specgenPlayground = () => playground;

/// The limits the page refuses tables by (tests raise them to reach the
/// compiler's own refusal).
window.specgenLimits = LIMITS;

/// Lose the GPU device or context, as a driver reset would (for tests).
window.specgenLoseGpu = () => {
  if (!renderer) return false;
  renderer.lose();
  return true;
};

start().catch(fail);
