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
import { DENSE, breathe, decodeColumns, paintColumns, score, setFrameWith, setTableWith } from './scoring.js';

export const TRAA_CONFIGS = [
  { name: 'three.js (stock)', options: null },
  { name: 'spectral N=4', options: { n: 4, method: 'spectral' } },
  { name: 'spectral N=8', options: { n: 8, method: 'spectral' } },
  { name: 'spectral N=4 x 16 frames', options: { n: 4, method: 'spectral', frames: 16 } },
  { name: 'spectral N=8 x 16 frames', options: { n: 8, method: 'spectral', frames: 16 } },
];

/**
 * A TRAA pipeline for `world` on `ctx` (webgpu-bench's renderer), drawing
 * into ctx.target. `jitter: false` keeps TRAA but pins its camera offsets at
 * zero (a diagnostic: what the sub-pixel jitter does to the sets).
 */
export function traaPipeline(ctx, world, { jitter = true } = {}) {
  const scenePass = pass(world.scene, world.camera);
  scenePass.setMRT(mrt({ output, velocity }));
  const node = traa(
    scenePass.getTextureNode('output'),
    scenePass.getTextureNode('depth'),
    scenePass.getTextureNode('velocity'),
    world.camera,
  );
  const pipeline = new THREE.RenderPipeline(ctx.renderer);
  pipeline.outputColorTransform = false;
  pipeline.outputNode = node;
  if (!jitter) {
    const camera = world.camera;
    camera.setViewOffset = (fullWidth, fullHeight, x, y, width, height) =>
      THREE.PerspectiveCamera.prototype.setViewOffset.call(camera, fullWidth, fullHeight, 0, 0, width, height);
  }
  return {
    node,
    async frame(read) {
      ctx.renderer.setRenderTarget(ctx.target);
      pipeline.render();
      ctx.renderer.setRenderTarget(null);
      if (!read) return null;
      const { size } = ctx;
      return Float32Array.from(await ctx.renderer.readRenderTargetPixelsAsync(ctx.target, 0, 0, size, size));
    },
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
    if (f % 16 === 15) await breathe();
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
export async function measureTraa(ctx, world, { frames = 256, window = 4, configs = TRAA_CONFIGS, jitter = true, screenWide = false } = {}) {
  if (frames % 32 !== 0) throw new Error('frames must be a multiple of 32, the jitter cycle');
  const checkpoints = [frames / 2, (3 * frames) / 4, frames];
  const restore = paintColumns(world);
  ctx.renderer.setRenderTarget(ctx.target);
  ctx.renderer.render(world.scene, world.camera);
  ctx.renderer.setRenderTarget(null);
  const mask = decodeColumns(Float32Array.from(await ctx.renderer.readRenderTargetPixelsAsync(ctx.target, 0, 0, ctx.size, ctx.size)));
  restore();
  const traaRun = traaPipeline(ctx, world, { jitter });
  const options = { frames, window, checkpoints };
  const truth = await run(traaRun, world, generate(DENSE), options);
  const flickerOf = (images) => {
    const values = [];
    for (let i = 1; i < images.length; i++) values.push(score(images[i - 1], images[i], mask).all.mean);
    return meanOf(values);
  };
  const results = [];
  for (const c of configs) {
    const table = c.options && generate(c.options);
    // screenWide: the sets cycled over the whole screen, without the tile.
    const used = table && screenWide && table.frames ? { ...table, interleave: undefined } : table;
    const r = await run(traaRun, world, used, options);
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
    });
  }
  return { results, truthFlicker: flickerOf(truth.last), frames, window, jitter, screenWide };
}
