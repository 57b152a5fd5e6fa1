// @ts-check
// The three.js renderers the GLTFLoader checks draw with, by kind: each
// resolves to { kind, render(scene, camera) -> Promise of linear RGBA floats
// (no tone mapping), apply(material, table or null), shaderErrors }, with the
// specgen-three entry that renderer takes. The pages compare pictures from one
// renderer only, so the row order of each renderer's read-back does not matter.
import * as THREE from 'three';
import { WebGPURenderer, RenderTarget, AmbientLight } from 'three/webgpu';
import { applySpecgen, specgenOf } from '../index.js';
import { applySpecgen as applyNode, specgenOf as nodeSpecgenOf } from '../webgpu.js';

function webgl(size) {
  const renderer = new THREE.WebGLRenderer({ antialias: false });
  renderer.setSize(size, size);
  renderer.toneMapping = THREE.NoToneMapping;
  const target = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType });
  const shaderErrors = [];
  renderer.debug.onShaderError = (gl, program) => shaderErrors.push(gl.getProgramInfoLog(program) || 'shader error');
  return {
    kind: 'webgl',
    shaderErrors,
    async render(scene, camera) {
      renderer.setRenderTarget(target);
      renderer.render(scene, camera);
      const px = new Float32Array(size * size * 4);
      renderer.readRenderTargetPixels(target, 0, 0, size, size, px);
      renderer.setRenderTarget(null);
      return px;
    },
    apply(material, table) {
      if (table) applySpecgen(material, table);
      else specgenOf(material)?.dispose();
    },
  };
}

// WebGPURenderer on WebGPU: materials converted to node materials, and
// specgen-three/webgpu's hook on their lighting model.
async function webgpu(size) {
  const renderer = new WebGPURenderer({ antialias: false });
  await renderer.init();
  if (!renderer.backend.isWebGPUBackend) throw new Error('WebGPURenderer fell back to WebGL2: no WebGPU in this browser');
  renderer.setPixelRatio(1);
  renderer.setSize(size, size);
  renderer.toneMapping = THREE.NoToneMapping;
  const target = new RenderTarget(size, size, { type: THREE.FloatType });
  const lit = new WeakSet();
  return {
    kind: 'webgpu',
    // Errors of WGSL compilation reach the console, which the test reads.
    shaderErrors: [],
    async render(scene, camera) {
      // The renderer runs the lighting model, where the transmission is,
      // only in a lit scene; a light of no intensity changes nothing else.
      if (!lit.has(scene)) {
        scene.add(new AmbientLight(0xffffff, 0));
        lit.add(scene);
      }
      renderer.setRenderTarget(target);
      renderer.render(scene, camera);
      const px = await renderer.readRenderTargetPixelsAsync(target, 0, 0, size, size);
      renderer.setRenderTarget(null);
      return Float32Array.from(px);
    },
    apply(material, table) {
      if (table) applyNode(material, table);
      else nodeSpecgenOf(material)?.dispose();
    },
  };
}

export const RENDERERS = { webgl, webgpu };

export async function makeRenderer(kind, size) {
  const make = RENDERERS[kind];
  if (make === undefined) throw new Error(`no renderer "${kind}" here; known: ${Object.keys(RENDERERS).join(', ')}`);
  return make(size);
}
