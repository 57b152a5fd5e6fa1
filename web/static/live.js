// @ts-check
// The GPU side of one change: the renderer the settings ask for, the
// emitted shader compiled on it, the live render drawn frame by frame, and
// the bench compared with the library's CPU model.

import { $, nextFrame, progress } from './dom.js';
import { publish } from './state.js';
import { WebGl2Renderer } from './webgl2.js';
import { WebGpuRenderer } from './webgpu.js';
import { Playground } from './specgen_web.js';

/** @typedef {import('./state.js').PageState} PageState */
/** @typedef {import('./types.js').Summary} Summary */
/** @typedef {import('./types.js').Agreement} Agreement */
/** @typedef {import('./gpu.js').Renderer} Renderer */
/** @typedef {import('./gpu.js').Accumulation} Accumulation */
/** @typedef {import('./gpu.js').Optics} Optics */

/**
 * How a live render ended: every frame drawn, stopped by the cancel button,
 * or abandoned for a newer change.
 * @typedef {'done' | 'cancelled' | 'superseded'} DrawResult
 */

/** @type {Record<string, string>} */
const OFFERED = { auto: 'WebGPU or WebGL2', webgpu: 'WebGPU', webgl2: 'WebGL2' };

/**
 * Make the renderer the `backend` setting asks for; values were checked
 * before this is called. `onLost` runs once the device is lost.
 * @param {PageState} state
 * @param {string} backend
 * @param {(which: string, why: string) => void} onLost
 */
export async function setUpRenderer(state, backend, onLost) {
  if (state.renderer && state.rendererFor === backend) return;
  if (state.renderer) state.renderer.release();
  /** @type {Renderer | null} */
  let renderer = null;
  state.renderer = null;
  state.liveScene = null;
  state.rendererFor = backend;
  state.noGpu = null;
  try {
    if (backend === 'webgpu' || backend === 'auto') renderer = await WebGpuRenderer.create(onLost, state.layout);
    if (!renderer && backend !== 'webgpu') renderer = WebGl2Renderer.create(onLost, state.layout);
  } catch (e) {
    renderer = null;
    state.noGpu = `the GPU could not be set up (${/** @type {Error} */ (e).message})`;
  }
  if (!renderer && !state.noGpu) state.noGpu = `this browser offers no ${OFFERED[backend] ?? backend}`;
  state.renderer = renderer;
  publish(state, { backend: renderer ? renderer.name : null });
  $('backend').textContent = backendLabel(renderer);
}

/**
 * What the page says it draws with.
 * @param {Renderer | null} renderer
 */
function backendLabel(renderer) {
  if (!renderer) return 'the CPU only (no GPU interface)';
  return renderer.name === 'webgpu' ? 'WebGPU (--format wgsl --snippet)' : 'WebGL2 (--format glsl --snippet)';
}

/**
 * Whether the live render of `summary` reads the table from a buffer.
 * @param {PageState} state
 * @param {Renderer} renderer
 * @param {Summary} summary
 */
export function usesBuffer(state, renderer, summary) {
  return summary.matrices > state.limits[renderer.name].matrices;
}

/**
 * Compile the emitted code for the current settings on `renderer`. Past
 * the compiler's limit for constants the emitted buffer form is compiled
 * instead, with the table's data in a buffer or texture.
 * @param {PageState} state
 * @param {Renderer} renderer
 * @param {Summary} summary
 */
export async function compile(state, renderer, summary) {
  const { playground } = state;
  const buffer = usesBuffer(state, renderer, summary);
  const code = renderer.name === 'webgpu' ? playground.shaderWgsl(buffer) : playground.shaderGlsl(buffer);
  const data = buffer ? playground.tableData() : null;
  await renderer.program(code, summary.samples, summary.frames > 1, optics(summary).gltf, data);
}

/**
 * How the frames of `summary` are accumulated: TAA (per-pixel sets and the
 * engine's history) or the running box average.
 * @param {Summary} summary
 * @returns {Accumulation}
 */
export function accumulation(summary) {
  return {
    taa: summary.accumulate === 'taa' && summary.frames > 1,
    alpha: summary.alpha,
    gamma: summary.gamma,
    sets: summary.frames,
  };
}

/**
 * The library's interleave tile, as the renderers take it.
 * @param {PageState} state
 * @param {Summary} summary
 */
function tile(state, summary) {
  return { width: summary.tileWidth, height: summary.tileHeight, texels: state.playground.tile() };
}

/**
 * @param {Summary} summary
 * @returns {Optics}
 */
function optics(summary) {
  const gltfDispersion = summary.gltfDispersion;
  const gltf = gltfDispersion !== null;
  return { ior: summary.ior, dispersion: gltf ? gltfDispersion : summary.abbe, gltf };
}

/**
 * Why the live render of `summary` is not attempted on `renderer`, or null.
 * @param {PageState} state
 * @param {Renderer} renderer
 * @param {Summary} summary
 */
export function refusal(state, renderer, summary) {
  const limit = state.limits[renderer.name];
  const table = `${summary.samples} × ${summary.frames} = ${summary.matrices} matrices`;
  // On a software rasteriser a frame's time grows with the table's size
  // (the constant arrays are copied for every pixel shaded); read from a
  // buffer, with the samples of a frame.
  const soft = limit.software;
  const perFrame = soft.secondsPerFrame + (usesBuffer(state, renderer, summary)
    ? soft.secondsPerBufferSample * summary.samples
    : soft.secondsPerMatrix * summary.matrices);
  const seconds = summary.drawnFrames * perFrame;
  if (renderer.software && soft.frameSeconds && perFrame > soft.frameSeconds) {
    return `The live render is not drawn: ${renderer.adapter} rasterises on the CPU, and one frame of ${table} ` +
      `would hold the page for about ${perFrame.toFixed(1)} s (${renderer.name} draws on the page's own thread). ` +
      'The CPU model of the shader is shown instead; the code, plot and truth are complete.';
  }
  if (renderer.software && seconds > soft.budgetSeconds) {
    return `The live render is not drawn: ${renderer.adapter} rasterises on the CPU, and ${table} over ${summary.drawnFrames} ` +
      `frames would take about ${Math.round(seconds)} s there. The CPU model of the shader is shown instead; the code, plot and truth are complete.`;
  }
  return null;
}

/**
 * Draw the live render, accumulating the sequence's frames a few per
 * animation frame so the average is seen converging.
 * @param {PageState} state
 * @param {Renderer} renderer
 * @param {Summary} summary
 * @param {number} mine the change this draw belongs to
 * @returns {Promise<DrawResult>}
 */
export async function drawLive(state, renderer, summary, mine) {
  const { playground } = state;
  if (state.liveScene) renderer.destroy(state.liveScene);
  const scene = renderer.scene(playground.backgroundWidth(), summary.size,
    playground.background(), summary.size, playground.view(), tile(state, summary));
  scene.toSrgb = playground.displayMatrix();
  state.liveScene = scene;
  const m = summary.drawnFrames;
  const how = accumulation(summary);
  const kind = how.taa ? `TAA, α = ${how.alpha}, γ = ${how.gamma}` : 'box average';
  const perTick = Math.max(1, Math.ceil(m / 30));
  for (let first = 0; first < m; first += perTick) {
    const count = Math.min(perTick, m - first);
    renderer.frames(scene, optics(summary), first, count, false, how);
    await renderer.show(scene, /** @type {HTMLCanvasElement} */ ($('live')));
    if (mine !== state.generation) return 'superseded';
    $('accumulated').textContent = m > 1 ? `${first + count} of ${m} frames accumulated (${kind})` : '';
    if (m > 1) progress(`drawing: ${first + count} of ${m} frames`);
    if (first + count < m) {
      await nextFrame();
      if (mine !== state.generation) return 'superseded';
      if (state.cancelRequested) return 'cancelled';
    }
  }
  await renderer.finish();
  return mine === state.generation ? 'done' : 'superseded';
}

/**
 * Draw `count` frames of the bench as `how` says and read them back.
 * @param {PageState} state
 * @param {Renderer} renderer
 * @param {Summary} summary
 * @param {number} count
 * @param {Accumulation} how
 */
async function drawBench(state, renderer, summary, count, how) {
  const { playground } = state;
  const size = summary.benchSize;
  const bench = renderer.scene(size, size, playground.benchBackground(), size, playground.benchView(), tile(state, summary));
  try {
    renderer.frames(bench, optics(summary), 0, count, true, how);
    return await renderer.read(bench);
  } finally {
    renderer.destroy(bench);
  }
}

/**
 * How far `gpu` is from `cpu`: the largest difference, and the pixels
 * beyond 1e-3.
 * @param {Float32Array} gpu
 * @param {Float32Array} cpu
 * @returns {Agreement}
 */
export function agreement(gpu, cpu) {
  let over = 0;
  for (let i = 0; i < gpu.length; i += 4) {
    const d = Math.max(Math.abs(gpu[i] - cpu[i]), Math.abs(gpu[i + 1] - cpu[i + 1]), Math.abs(gpu[i + 2] - cpu[i + 2]));
    if (!(d <= 1e-3)) over++;
  }
  return { max_abs_diff: Playground.maxAbsDiff(gpu, cpu), pixels_over: over, pixels: gpu.length / 4 };
}

/**
 * Render the bench on the GPU into a float target and compare it with the
 * library's CPU model of the same shader. Returns the largest difference
 * and, under TAA, what was compared: the last of M frames alone (each pixel
 * its own set, through the resolve pass with α = 1) and the whole history
 * after the frames the live render draws (null otherwise). The largest
 * difference is the larger of the two.
 * @param {PageState} state
 * @param {Renderer} renderer
 * @param {Summary} summary
 * @returns {Promise<{ diff: number, history: Agreement | null }>}
 */
export async function verify(state, renderer, summary) {
  const { playground } = state;
  const how = accumulation(summary);
  if (!how.taa) {
    const gpu = await drawBench(state, renderer, summary, summary.drawnFrames, how);
    return { diff: Playground.maxAbsDiff(gpu, playground.benchModel()), history: null };
  }
  const frame = await drawBench(state, renderer, summary, summary.frames, { ...how, alpha: 1 });
  const frameDiff = Playground.maxAbsDiff(frame, playground.benchFrameModel());
  const history = agreement(await drawBench(state, renderer, summary, summary.drawnFrames, how), playground.benchModel());
  history.frame_max_abs_diff = frameDiff;
  history.frames = summary.drawnFrames;
  return { diff: Math.max(frameDiff, history.max_abs_diff), history };
}
