// The three.js renderers the GLTFLoader checks draw with, by kind: each
// returns { kind, render(scene, camera) -> Promise of linear RGBA floats (no
// tone mapping), apply(material, table or null), shaderErrors }. Only
// WebGLRenderer is here; three.js's WebGPURenderer goes in RENDERERS as
// `webgpu` with its own applySpecgen, and gltf.html?renderer=webgpu runs the
// same checks with it.
import * as THREE from 'three';
import { applySpecgen, specgenOf } from '../index.js';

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

export const RENDERERS = { webgl };

export function makeRenderer(kind, size) {
  const make = RENDERERS[kind];
  if (make === undefined) throw new Error(`no renderer "${kind}" here; known: ${Object.keys(RENDERERS).join(', ')}`);
  return make(size);
}
