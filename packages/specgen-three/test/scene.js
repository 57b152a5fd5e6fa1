// @ts-check
// The scene of the equivalence checks, in both three.js renderers: a
// backdrop of coloured bars and thin white lines behind a thin prism of
// strong dispersion and coloured attenuation.
import * as THREE from 'three';

function backdrop() {
  const w = 64;
  const data = new Float32Array(w * w * 4);
  for (let y = 0; y < w; y++) {
    for (let x = 0; x < w; x++) {
      const bar = Math.floor(x / 8) % 4;
      const c = x % 16 === 0 ? [1, 1, 1] : [[0.8, 0.1, 0.1], [0.1, 0.6, 0.2], [0.1, 0.2, 0.9], [0, 0, 0]][bar];
      data.set([...c, 1], (y * w + x) * 4);
    }
  }
  const tex = new THREE.DataTexture(data, w, w, THREE.RGBAFormat, THREE.FloatType);
  tex.needsUpdate = true;
  return tex;
}

/** The prism's material parameters (for a MeshPhysicalMaterial or its node twin). */
export const PRISM = {
  transmission: 1,
  roughness: 0,
  thickness: 1.5,
  ior: 1.5,
  dispersion: 5,
  attenuationColor: new THREE.Color(0.9, 0.8, 0.7),
  attenuationDistance: 2,
};

/** { scene, camera, prism }, the prism with a MeshPhysicalMaterial of {@link PRISM}. */
export function checkScene() {
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
  camera.position.set(0, 0, 3);
  const wall = new THREE.Mesh(new THREE.PlaneGeometry(3, 3), new THREE.MeshBasicMaterial({ map: backdrop() }));
  wall.position.z = -1;
  scene.add(wall);
  const prism = new THREE.Mesh(new THREE.CylinderGeometry(0.6, 0.6, 1.6, 3), new THREE.MeshPhysicalMaterial(PRISM));
  prism.rotation.set(Math.PI / 2, 0, 0.3);
  scene.add(prism);
  return { scene, camera, prism };
}

export function maxDiff(a, b) {
  let m = 0;
  for (let i = 0; i < a.length; i++) if (i % 4 !== 3) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

// three.js's own three samples as a table: K = diag(1,0,0), diag(0,1,0),
// diag(0,0,1) at offsets -1/2, 0, +1/2.
const diag = (c) => [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === c && k === c ? 1 : 0)));
export const stockTable = (order = [0, 1, 2]) => ({
  samples: [-0.5, 0, 0.5].map((offset, i) => ({ offset, matrix: diag(order[i]) })),
});
