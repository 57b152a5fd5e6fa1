// @ts-check
// The scene of the example page and of the measurements, built in code like
// the Khronos DispersionTest model: a grid of thin prisms, IOR down the rows
// and glTF dispersion across the columns, in front of a backdrop of measured
// colour patches (specgen eval's judging set) and thin white lines on black.
import * as THREE from 'three';

export const IORS = [1.33, 1.5, 1.76, 2.42];
export const DISPERSIONS = [0.5, 1, 2, 5];

// The backdrop, linear sRGB: the upper half the patches in 14 x 14 texel
// cells with a black gap, the lower half black with 1-texel white lines.
function backdrop(patches) {
  const w = 512;
  const h = 256;
  const data = new Float32Array(w * h * 4);
  const count = patches.length / 3;
  const columns = Math.floor(w / 16);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      let c = [0, 0, 0];
      if (y >= h / 2) {
        const cell = Math.floor((y - h / 2) / 16) * columns + Math.floor(x / 16);
        const inside = x % 16 < 14 && (y - h / 2) % 16 < 14;
        if (inside && cell < count) c = Array.from(patches.subarray(3 * cell, 3 * cell + 3));
      } else if (x % 8 === 0 || y % 16 === 0) {
        c = [1, 1, 1];
      }
      data.set([...c, 1], (y * w + x) * 4);
    }
  }
  const tex = new THREE.DataTexture(data, w, h, THREE.RGBAFormat, THREE.FloatType);
  tex.needsUpdate = true;
  return tex;
}

/**
 * { scene, camera, prisms }: prisms[row][column] is the mesh with IOR
 * IORS[row] and dispersion DISPERSIONS[column], each with its own material.
 */
export function buildScene(patches, aspect = 1) {
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, aspect, 0.1, 50);
  camera.position.set(0, 0, 9);
  const wall = new THREE.Mesh(
    new THREE.PlaneGeometry(8, 4),
    new THREE.MeshBasicMaterial({ map: backdrop(patches) }),
  );
  wall.position.z = -2;
  scene.add(wall);
  // A thin triangular prism lying along x, so that it bends the backdrop
  // vertically and spreads it into vertical fringes.
  const geometry = new THREE.CylinderGeometry(0.4, 0.4, 1, 3);
  const prisms = IORS.map((ior, row) =>
    DISPERSIONS.map((dispersion, column) => {
      const material = new THREE.MeshPhysicalMaterial({
        transmission: 1,
        roughness: 0,
        metalness: 0,
        thickness: 0.6,
        ior,
        dispersion,
        specularIntensity: 0,
      });
      const prism = new THREE.Mesh(geometry, material);
      prism.rotation.set(0, 0, Math.PI / 2);
      prism.scale.set(1.3, 1.2, 0.45);
      prism.position.set((column - 1.5) * 1.5, (1.5 - row) * 0.95, 0);
      scene.add(prism);
      return prism;
    }),
  );
  return { scene, camera, prisms };
}
