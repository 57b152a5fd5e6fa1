// @ts-check
// What both renderers' measurements share: the configurations, the dense
// truth, which prism each pixel shows, and ΔE2000 statistics over the prisms.
import * as THREE from 'three';
import { deltaE2000 } from 'specgen/judge';
import { generate } from 'specgen';
import { DISPERSIONS, IORS } from './scene.js';

export const CONFIGS = [
  { name: 'three.js (stock)', options: null },
  { name: 'specgen default (Filament constants)', options: {} },
  { name: 'spectral N=4', options: { n: 4, method: 'spectral' } },
  { name: 'spectral N=8', options: { n: 8, method: 'spectral' } },
  { name: 'spectral N=16', options: { n: 16, method: 'spectral' } },
  { name: 'spectral N=4, 16 frames, TAA', options: { n: 4, method: 'spectral', frames: 16 }, taa: 16 },
];
export const DENSE = { n: 401, method: 'spectral' };

/**
 * Paints each prism a flat code of its dispersion column and hides the
 * backdrop, for one render that {@link decodeColumns} reads; returns the
 * function that puts the scene back.
 */
export function paintColumns(world) {
  const saved = world.prisms.map((row) => row.map((p) => p.material));
  const wall = world.scene.children[0];
  wall.visible = false;
  world.prisms.forEach((row) =>
    row.forEach((p, column) => (p.material = new THREE.MeshBasicMaterial({ color: new THREE.Color((column + 1) / 8, 0, 0) }))),
  );
  return () => {
    world.prisms.forEach((row, r) => row.forEach((p, c) => (p.material.dispose(), (p.material = saved[r][c]))));
    wall.visible = true;
  };
}

/** Per pixel of a {@link paintColumns} render, the dispersion column (-1: none). */
export function decodeColumns(px) {
  const out = new Int8Array(px.length / 4);
  for (let i = 0; i < out.length; i++) out[i] = Math.round(px[4 * i] * 8) - 1;
  return out;
}

export function stats(values) {
  if (values.length === 0) return { mean: 0, p99: 0, max: 0, pixels: 0 };
  const sorted = Float64Array.from(values).sort();
  const mean = sorted.reduce((a, b) => a + b, 0) / sorted.length;
  const p99 = sorted[Math.min(sorted.length - 1, Math.floor(0.99 * sorted.length))];
  return { mean, p99, max: sorted[sorted.length - 1], pixels: sorted.length };
}

/** ΔE statistics of `image` against `truth`, over the prisms, per column and over all. */
export function score(truth, image, mask) {
  const de = deltaE2000(truth, image);
  const byColumn = {};
  DISPERSIONS.forEach((d, c) => (byColumn[d] = stats(Array.from(de).filter((_, i) => mask[i] === c))));
  return { byColumn, all: stats(Array.from(de).filter((_, i) => mask[i] >= 0)), de };
}


/** Set every prism to `table` (null: stock three.js) through `entry` ({ applySpecgen, specgenOf }). */
export function setTableWith(entry, prisms, table) {
  for (const prism of prisms.flat()) {
    if (table) entry.applySpecgen(prism.material, table);
    else entry.specgenOf(prism.material)?.dispose();
  }
}

export function setFrameWith(entry, prisms, frame) {
  for (const prism of prisms.flat()) entry.specgenOf(prism.material)?.setFrame(frame);
}

// Lets the page answer (DevTools, input) between long renders.
export const breathe = () => new Promise((resolve) => setTimeout(resolve, 0));

/**
 * The measurements of docs/engines.md through `bench`: { entry (the
 * specgen-three entry), read(scene, camera) (linear RGBA floats of one
 * render, or a promise of them), time(renders) (milliseconds per finished
 * frame) }. Every configuration against the dense render, only the pixels
 * behind a prism, per dispersion column; a multi-frame configuration as the
 * mean of its frames (the engine TAA model: its converged history); GPU time
 * as the median of `rounds` rounds, each configuration timed in turn, as a
 * ratio to stock.
 */
export async function measureWith(bench, world, { rounds = 5, renders = 4 } = {}) {
  const { entry } = bench;
  const frameMean = async (frames) => {
    if (frames === 1) return bench.read(world.scene, world.camera);
    let sum;
    for (let f = 0; f < frames; f++) {
      setFrameWith(entry, world.prisms, f);
      const px = await bench.read(world.scene, world.camera);
      sum ??= new Float32Array(px.length);
      px.forEach((v, i) => (sum[i] += v / frames));
    }
    setFrameWith(entry, world.prisms, 0);
    return sum;
  };
  const restore = paintColumns(world);
  const mask = decodeColumns(await bench.read(world.scene, world.camera));
  restore();
  setTableWith(entry, world.prisms, generate(DENSE));
  const truth = await frameMean(1);
  const results = [];
  for (const c of CONFIGS) {
    await breathe();
    const table = c.options && generate(c.options);
    setTableWith(entry, world.prisms, table);
    const image = await frameMean(c.taa ?? 1);
    const { byColumn, all } = score(truth, image, mask);
    results.push({ name: c.name, table, byColumn, all, image, ms: [] });
  }
  for (let round = 0; round < rounds; round++) {
    for (const r of results) {
      await breathe();
      setTableWith(entry, world.prisms, r.table);
      await bench.time(1);
      r.ms.push(await bench.time(renders));
    }
  }
  const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
  const stock = median(results[0].ms);
  return {
    world,
    truth,
    mask,
    results: results.map((r) => ({
      name: r.name,
      byColumn: r.byColumn,
      all: r.all,
      msPerFrame: median(r.ms),
      gpuRatio: median(r.ms) / stock,
      image: r.image,
    })),
    iors: IORS,
    dispersions: DISPERSIONS,
  };
}
