// @ts-check
// The measurement scene in three.js's WebGPURenderer, on WebGPU or on its
// WebGL2 fallback: a float target without tone mapping (linear sRGB), read
// back as floats, and the wall time of finished renders.
import * as THREE from 'three/webgpu';
import { patches } from 'specgen/judge';
import { applySpecgen, specgenOf } from '../webgpu.js';
import { buildScene } from './scene.js';

export const ENTRY = { applySpecgen, specgenOf };

/** `backend`: 'webgpu' or 'webgl2' (the renderer's forceWebGL fallback). */
export async function makeWebGPU(size, backend) {
  const renderer = new THREE.WebGPURenderer({ antialias: false, forceWebGL: backend === 'webgl2' });
  await renderer.init();
  renderer.setPixelRatio(1);
  renderer.setSize(size, size);
  renderer.toneMapping = THREE.NoToneMapping;
  const target = new THREE.RenderTarget(size, size, { type: THREE.FloatType });
  return { renderer, target, size, backend: renderer.backend.isWebGPUBackend ? 'webgpu' : 'webgl2' };
}

/** The measurement scene, lit for WebGPURenderer. */
export function buildWebGPUScene() {
  const world = buildScene(patches());
  // WebGPURenderer runs the lighting model, where the transmission is, only
  // in a lit scene; a light of no intensity changes nothing else.
  world.scene.add(new THREE.AmbientLight(0xffffff, 0));
  return world;
}

export async function readWebGPU({ renderer, target, size }, scene, camera) {
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  const px = await renderer.readRenderTargetPixelsAsync(target, 0, 0, size, size);
  renderer.setRenderTarget(null);
  return Float32Array.from(px);
}

/** Milliseconds per finished frame: each render waits for a one-pixel read-back. */
export async function timeWebGPU({ renderer, target }, world, renders) {
  const start = performance.now();
  for (let i = 0; i < renders; i++) {
    renderer.setRenderTarget(target);
    renderer.render(world.scene, world.camera);
    await renderer.readRenderTargetPixelsAsync(target, 0, 0, 1, 1);
  }
  renderer.setRenderTarget(null);
  return (performance.now() - start) / renders;
}
