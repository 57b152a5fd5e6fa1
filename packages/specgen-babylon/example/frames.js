// @ts-check
// Diagnostic (not pinned; open frames.html under `cargo xtask babylon`, the
// result is in #status): does averaging a frame set's sets approach the dense
// render, and the 64 samples of its 16 sets as one table (docs/engines.md)?
import { generate } from 'specgen';
import { patches } from 'specgen/judge';
import { buildScene, makeEngine, read } from './scene.js';
import { columns, score, setFrame, setTable } from './measure.js';

export async function measureFrames({ size = 256 } = {}) {
  const engine = await makeEngine(size, 'webgl2');
  const world = buildScene(engine, patches(), size);
  const mask = await columns(world);
  setTable(world, generate({ n: 401, method: 'spectral' }));
  const truth = await read(world);
  const out = {};
  const sc = (img) => { const s = score(truth, img, mask); return { all: +s.all.mean.toFixed(4), p99: +s.all.p99.toFixed(3), d1: +s.byColumn[1].mean.toFixed(4), d5: +s.byColumn[5].mean.toFixed(4) }; };
  for (const n of [4, 8, 16, 64]) {
    setTable(world, generate({ n, method: 'spectral' }));
    out[`N=${n}`] = sc(await read(world));
  }
  const tiled = generate({ n: 4, method: 'spectral', frames: 16 });
  const { interleave, ...whole } = tiled;
  const mean = async (table) => {
    setTable(world, table);
    let sum = null;
    for (let f = 0; f < 16; f++) {
      setFrame(world, f);
      const px = await read(world);
      sum ??= new Float32Array(px.length);
      px.forEach((v, i) => (sum[i] += v / 16));
    }
    setFrame(world, 0);
    return sum;
  };
  out.wholeMean = sc(await mean(whole));
  out.tiledMean = sc(await mean(tiled));
  // Each set as its own one-set table, averaged here.
  let sum = null;
  const perSet = [];
  for (const set of tiled.frames) {
    setTable(world, { samples: set.samples });
    const px = await read(world);
    perSet.push(sc(px).all);
    sum ??= new Float32Array(px.length);
    px.forEach((v, i) => (sum[i] += v / 16));
  }
  out.jsMean = sc(sum);
  out.perSet = perSet;
  // The 64 samples of the 16 sets as one table (K / 16).
  const all = tiled.frames.flatMap((s) => s.samples.map((x) => ({ offset: x.offset, matrix: x.matrix.map((r) => r.map((v) => v / 16)) })));
  setTable(world, { samples: all });
  out.union64 = sc(await read(world));
  engine.dispose();
  return { size, ...out };
}
