// @ts-check
// The measurement scene under three.js's own TAA, TRAANode
// (three/addons/tsl/display/TRAANode.js, with its defaults: Halton camera
// jitter over 32 frames, variance clipping, a current-frame weight of at
// least 0.05, flicker reduction), in WebGPURenderer with a still camera.
// Each configuration runs `frames` frames (a multiple of 32, so that every
// configuration ends on the same jitter phase) from the previous one's
// history; its last `window` frames are compared, frame by frame, with the
// dense render's last frames under the same TRAA (ΔE2000 over the prisms),
// and with each other (the flicker: mean ΔE between consecutive frames).
import * as THREE from 'three/webgpu';
import { mrt, output, pass, velocity } from 'three/tsl';
import { traa } from 'three/addons/tsl/display/TRAANode.js';
import { generate } from 'specgen';
import { ENTRY } from './webgpu-bench.js';
import { DENSE, decodeColumns, paintColumns, score, setFrameWith, setTableWith } from './scoring.js';

// The truth under TRAA: 401 samples cost SwiftShader seconds a frame over
// hundreds of frames, so the TRAA runs take 64 (every 4.7 nm), whose own ΔE
// against the 401-sample render, both without TRAA, the page reports.
export const TRAA_TRUTH = { n: 64, method: 'spectral' };

export const TRAA_CONFIGS = [
  { name: 'three.js (stock)', options: null },
  { name: 'spectral N=4', options: { n: 4, method: 'spectral' } },
  { name: 'spectral N=8', options: { n: 8, method: 'spectral' } },
  { name: 'spectral N=4 x 16 frames', options: { n: 4, method: 'spectral', frames: 16 } },
  { name: 'spectral N=8 x 16 frames', options: { n: 8, method: 'spectral', frames: 16 } },
];

/**
 * How the app may advance a multi-frame table's counter from the frame
 * number f (what it passes to setFrame): every frame, or held so that the
 * sets do not keep step with TRAA's 32-frame jitter cycle.
 */
export const ADVANCES = {
  'every frame': (f) => f,
  'every 2nd frame': (f) => Math.floor(f / 2),
  'one more each jitter cycle': (f) => f + Math.floor(f / 32),
  'one more each half cycle': (f) => f + Math.floor(f / 16),
};

/**
 * A TRAA pipeline for `world` on `ctx` (webgpu-bench's renderer), drawing
 * into ctx.target. `jitter: false` keeps TRAA but pins its camera offsets at
 * zero (a diagnostic: what the sub-pixel jitter does to the sets).
 */
export function traaPipeline(ctx, world, { jitter = true, depthThreshold = null } = {}) {
  const scenePass = pass(world.scene, world.camera);
  scenePass.setMRT(mrt({ output, velocity }));
  const node = traa(
    scenePass.getTextureNode('output'),
    scenePass.getTextureNode('depth'),
    scenePass.getTextureNode('velocity'),
    world.camera,
  );
  // TRAA reads it when it builds its shader: set before the first frame.
  if (depthThreshold !== null) node.depthThreshold = depthThreshold;
  const pipeline = new THREE.RenderPipeline(ctx.renderer);
  pipeline.outputColorTransform = false;
  pipeline.outputNode = node;
  if (!jitter) {
    const camera = world.camera;
    camera.setViewOffset = (fullWidth, fullHeight, x, y, width, height) =>
      THREE.PerspectiveCamera.prototype.setViewOffset.call(camera, fullWidth, fullHeight, 0, 0, width, height);
  }
  // TRAA resolves once per renderer frame (its updateBefore is per
  // NodeFrame frame, which the renderer's animation loop advances), so each
  // measured frame is drawn from the loop.
  let pending = null;
  ctx.renderer.setAnimationLoop(() => {
    if (pending === null) return;
    const { read, resolve, reject } = pending;
    pending = null;
    ctx.renderer.setRenderTarget(ctx.target);
    pipeline.render();
    ctx.renderer.setRenderTarget(null);
    if (!read) return resolve(null);
    const { size } = ctx;
    ctx.renderer
      .readRenderTargetPixelsAsync(ctx.target, 0, 0, size, size)
      .then((px) => resolve(Float32Array.from(px)), reject);
  });
  return {
    node,
    /** The next frame; its output (linear floats) when `read`. */
    frame(read) {
      return new Promise((resolve, reject) => (pending = { read, resolve, reject }));
    },
    stop: () => ctx.renderer.setAnimationLoop(null),
  };
}

/**
 * Runs `frames` frames of `table` (null: stock), the set counter advanced
 * once per frame (`frameIndex(f)`, the counter the app passes to setFrame),
 * and returns the outputs of the checkpoints' last frames: { at: {frame: px},
 * last: [px of the last `window` frames] }.
 */
async function run(traaRun, world, table, { frames, window, checkpoints, frameIndex = (f) => f }) {
  setTableWith(ENTRY, world.prisms, table);
  const at = {};
  const last = [];
  for (let f = 0; f < frames; f++) {
    setFrameWith(ENTRY, world.prisms, frameIndex(f));
    const isLast = f >= frames - window;
    const px = await traaRun.frame(isLast || checkpoints.includes(f + 1));
    if (checkpoints.includes(f + 1)) at[f + 1] = px;
    if (isLast) last.push(px);
  }
  return { at, last };
}

const meanOf = (a) => a.reduce((x, y) => x + y, 0) / a.length;

/**
 * Every configuration under TRAA, against the dense render under the same
 * TRAA: per dispersion the mean ΔE over the last `window` frames (each
 * against the dense render's frame of the same jitter phase), all prisms'
 * mean/p99/max of the last frame, the flicker, and the mean ΔE at
 * `checkpoints` (frame counts) to show the history has converged.
 */
export async function measureTraa(ctx, world, { frames = 256, window = 4, configs = TRAA_CONFIGS, jitter = true, screenWide = false, depthThreshold = null } = {}) {
  if (frames % 32 !== 0) throw new Error('frames must be a multiple of 32, the jitter cycle');
  // Multiples of 32: the same jitter phase as the last frame.
  const checkpoints = [...Array(frames / 32).keys()].map((k) => 32 * (k + 1)).slice(-3);
  const restore = paintColumns(world);
  ctx.renderer.setRenderTarget(ctx.target);
  ctx.renderer.render(world.scene, world.camera);
  ctx.renderer.setRenderTarget(null);
  const mask = decodeColumns(Float32Array.from(await ctx.renderer.readRenderTargetPixelsAsync(ctx.target, 0, 0, ctx.size, ctx.size)));
  restore();
  const still = async (table) => {
    setTableWith(ENTRY, world.prisms, table);
    ctx.renderer.setRenderTarget(ctx.target);
    ctx.renderer.render(world.scene, world.camera);
    ctx.renderer.setRenderTarget(null);
    return Float32Array.from(await ctx.renderer.readRenderTargetPixelsAsync(ctx.target, 0, 0, ctx.size, ctx.size));
  };
  const truthError = score(await still(generate(DENSE)), await still(generate(TRAA_TRUTH)), mask).all;
  const traaRun = traaPipeline(ctx, world, { jitter, depthThreshold });
  const options = { frames, window, checkpoints };
  let clock = performance.now();
  const lap = () => {
    const now = performance.now();
    const seconds = (now - clock) / 1000;
    clock = now;
    return seconds;
  };
  const runs = [];
  // The first configuration once more before it counts, from an empty history.
  for (const c of [configs[0], ...configs]) {
    const table = c.options && generate(c.options);
    // screenWide: the sets cycled over the whole screen, without the tile.
    const used = table && screenWide && table.frames ? { ...table, interleave: undefined } : table;
    const frameIndex = ADVANCES[c.advance ?? 'every frame'];
    runs.push({ c, table, r: await run(traaRun, world, used, { ...options, frameIndex }), seconds: lap() });
  }
  runs.shift();
  // Last, from the history of the last configuration (close to it), so
  // that it converges in as many frames as they do.
  const truth = await run(traaRun, world, generate(TRAA_TRUTH), options);
  const truthSeconds = lap();
  const flickerOf = (images) => {
    const values = [];
    for (let i = 1; i < images.length; i++) values.push(score(images[i - 1], images[i], mask).all.mean);
    return meanOf(values);
  };
  const results = [];
  for (const { c, table, r, seconds } of runs) {
    const scores = r.last.map((px, i) => score(truth.last[i], px, mask));
    const byColumn = {};
    for (const d of Object.keys(scores[0].byColumn)) byColumn[d] = { mean: meanOf(scores.map((s) => s.byColumn[d].mean)) };
    const lastAll = scores[scores.length - 1].all;
    const converged = {};
    for (const k of checkpoints) converged[k] = score(truth.at[frames], r.at[k], mask).all.mean;
    results.push({
      name: c.name,
      tile: table?.interleave ? `${table.interleave.width}x${table.interleave.height}` : null,
      byColumn,
      all: { mean: meanOf(scores.map((s) => s.all.mean)), p99: lastAll.p99, max: lastAll.max },
      flicker: flickerOf(r.last),
      converged,
      seconds,
    });
  }
  const truthConverged = {};
  for (const k of checkpoints) truthConverged[k] = score(truth.at[frames], truth.at[k], mask).all.mean;
  traaRun.stop();
  return { depthThreshold: traaRun.node.depthThreshold, results, truthError, truthConverged, truthFlicker: flickerOf(truth.last), truthSeconds, frames, window, jitter, screenWide };
}
