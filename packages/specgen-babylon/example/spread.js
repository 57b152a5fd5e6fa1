// @ts-check
// The F–C spread in pixels of each prism, in Babylon's scene and in
// specgen-three's: the backdrop becomes a linear ramp (red: the height on the
// wall, green: the width), filtered linearly, and the prisms render it with
// one-sample tables at the F and C offsets (+0.5 and -0.5: glTF's
// n_F - n_C = (ior - 1) · d / 20). Where a pixel's ramp value moves between
// the two is the F–C displacement of the backdrop, in pixels of `size`.
// Needs specgen-three's pinned three.js (npm ci in packages/specgen-three).
import * as THREE from 'three';
import { Matrix } from '@babylonjs/core/Maths/math.vector.js';
import { Constants } from '@babylonjs/core/Engines/constants.js';
import { RawTexture } from '@babylonjs/core/Materials/Textures/rawTexture.js';
import { patches } from 'specgen/judge';
import { applySpecgen as applyThree } from '../../specgen-three/index.js';
import { buildScene as buildThree } from '../../specgen-three/example/scene.js';
import { columns as columnsThree, makeRenderer, read as readThree } from '../../specgen-three/example/measure.js';
import { DISPERSIONS, IORS, buildScene, makeEngine, read } from './scene.js';
import { columns, setTable, stats } from './measure.js';

const single = (offset) => ({ samples: [{ offset, matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }] });
const W = 512;
const H = 256;
function ramp() {
  const data = new Float32Array(W * H * 4);
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) data.set([(y + 0.5) / H, (x + 0.5) / W, 1, 1], (y * W + x) * 4);
  return data;
}

// Pixels of the wall's height per unit of the ramp: the wall is 4 high at
// distance 11 from the camera, whose view is 2 · 11 · tan(17.5°) high.
const pixelsPerRamp = (size) => (4 * size) / (2 * 11 * Math.tan((17.5 * Math.PI) / 180));

// Per dispersion column, over its prisms' pixels: the F–C displacement's
// median, mean and p90 in pixels, and per prism (row by the pixel's height)
// its mean.
function spreads(f, c, mask, size) {
  const byPrism = IORS.map(() => DISPERSIONS.map(() => []));
  const byColumn = DISPERSIONS.map(() => []);
  for (let i = 0; i < mask.length; i++) {
    if (mask[i] < 0) continue;
    const y = Math.floor(i / size);
    // Rows are 0.95 apart at distance 9, row 0 at the top (rows read back bottom first).
    const world = ((y + 0.5) / size - 0.5) * 2 * 9 * Math.tan((17.5 * Math.PI) / 180);
    const row = Math.min(3, Math.max(0, Math.round((1.425 - world) / 0.95)));
    const dy = Math.abs(f[4 * i] - c[4 * i]) * pixelsPerRamp(size);
    byPrism[row][mask[i]].push(dy);
    byColumn[mask[i]].push(dy);
  }
  const round = (v) => Math.round(v * 1000) / 1000;
  const at = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
  return {
    byColumn: Object.fromEntries(DISPERSIONS.map((d, k) => {
      const v = Float64Array.from(byColumn[k]).sort();
      return [d, { median: round(at(v, 0.5)), mean: round(stats(v).mean), p90: round(at(v, 0.9)), max: round(stats(v).max), pixels: v.length }];
    })),
    meanByPrism: byPrism.map((r) => r.map((v) => round(stats(v).mean))),
    // How many backdrop pixels one screen pixel spans vertically through
    // the prisms (at the C offset): above 1 the prism shrinks the backdrop.
    scale: (() => {
      const v = [];
      for (let i = size; i < mask.length; i++) {
        if (mask[i] >= 0 && mask[i - size] === mask[i]) v.push(Math.abs(c[4 * i] - c[4 * (i - size)]) * pixelsPerRamp(size));
      }
      const sorted = Float64Array.from(v).sort();
      return { median: round(at(sorted, 0.5)), p10: round(at(sorted, 0.1)), p90: round(at(sorted, 0.9)) };
    })(),
  };
}

// `unturned`: Babylon's cylinder as its builder makes it (first edge on +x),
// for comparison.
async function babylon(size, unturned) {
  const engine = await makeEngine(size, 'webgl2');
  const world = buildScene(engine, patches(), size);
  if (unturned) for (const p of world.prisms.flat()) p.bakeTransformIntoVertices(Matrix.RotationY(Math.PI / 2));
  const mask = await columns(world);
  /** @type {import('@babylonjs/core/Materials/standardMaterial.js').StandardMaterial} */ (world.wall.material).emissiveTexture = new RawTexture(ramp(), W, H, Constants.TEXTUREFORMAT_RGBA, world.scene, false, false,
    Constants.TEXTURE_BILINEAR_SAMPLINGMODE, Constants.TEXTURETYPE_FLOAT);
  setTable(world, single(0.5));
  const f = await read(world);
  setTable(world, single(-0.5));
  const c = await read(world);
  engine.dispose();
  return spreads(f, c, mask, size);
}

function three(size) {
  const ctx = makeRenderer(size);
  const world = buildThree(patches());
  const mask = columnsThree(ctx, world);
  const tex = new THREE.DataTexture(ramp(), W, H, THREE.RGBAFormat, THREE.FloatType);
  tex.magFilter = tex.minFilter = THREE.LinearFilter;
  tex.needsUpdate = true;
  world.scene.children[0].material.map = tex;
  world.scene.children[0].material.needsUpdate = true;
  for (const p of world.prisms.flat()) applyThree(p.material, single(0.5));
  const f = readThree(ctx, world.scene, world.camera);
  for (const p of world.prisms.flat()) applyThree(p.material, single(-0.5));
  const c = readThree(ctx, world.scene, world.camera);
  return spreads(f, c, mask, size);
}

export async function measureSpread({ size = 256 } = {}) {
  return { size, three: three(size), babylon: await babylon(size, false), babylonUnturned: await babylon(size, true) };
}
