// @ts-check
// Diagnostic (not pinned; filter.html under `cargo xtask babylon`, needs
// specgen-three's npm ci): specgen-three's measurements with three.js's transmission
// sample taken bilinearly at its LOD instead of through its cubic B-spline.
import * as THREE from 'three';
import { measure } from '../../specgen-three/example/measure.js';

export async function measureFilter({ size = 256, bilinear = true } = {}) {
  const chunk = THREE.ShaderChunk.transmission_pars_fragment;
  const from = 'return textureBicubic( transmissionSamplerMap, fragCoord.xy, lod );';
  if (!chunk.includes(from)) throw new Error('no textureBicubic in transmission_pars_fragment');
  if (bilinear) THREE.ShaderChunk.transmission_pars_fragment = chunk.replace(from, 'return textureLod( transmissionSamplerMap, fragCoord.xy, lod );');
  const m = await measure({ size, rounds: 1, renders: 1 });
  return { bilinear, results: m.results.map((r) => ({ name: r.name, all: r.all.mean, d1: r.byColumn[1].mean, d5: r.byColumn[5].mean, p99: r.all.p99 })) };
}
