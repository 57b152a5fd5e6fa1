// @ts-check
// The scene of the example page and of the measurements, in Babylon.js: the
// layout of specgen-three's (packages/specgen-three/example/scene.js), a grid
// of thin prisms, IOR down the rows and glTF dispersion across the columns,
// in front of a backdrop of measured colour patches (specgen eval's judging
// set) and thin white lines on black. Babylon refracts into a texture of what
// is behind: the prisms sample a float render of the backdrop, as the glTF
// loader's transmission helper sets up.
import { Engine } from '@babylonjs/core/Engines/engine.js';
import { WebGPUEngine } from '@babylonjs/core/Engines/webgpuEngine.js';
import { Constants } from '@babylonjs/core/Engines/constants.js';
import { Scene } from '@babylonjs/core/scene.js';
import { FreeCamera } from '@babylonjs/core/Cameras/freeCamera.js';
import { Matrix, Vector3 } from '@babylonjs/core/Maths/math.vector.js';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color.js';
import { CreatePlane } from '@babylonjs/core/Meshes/Builders/planeBuilder.js';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder.js';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial.js';
import { PBRMaterial } from '@babylonjs/core/Materials/PBR/pbrMaterial.js';
import { RawTexture } from '@babylonjs/core/Materials/Textures/rawTexture.js';
import { RenderTargetTexture } from '@babylonjs/core/Materials/Textures/renderTargetTexture.js';

// The grid of specgen-three's scene (its scene.js imports three.js, so the
// two lists are repeated here rather than imported).
export const IORS = [1.33, 1.5, 1.76, 2.42];
export const DISPERSIONS = [0.5, 1, 2, 5];

// Headless Chromium on SwiftShader cannot present WebGPU to a canvas (it has
// no shared-image backing for a swap chain, and loses the device): there the
// canvas's 'webgpu' context hands out plain GPU textures instead. Everything
// measured renders into Babylon's own render targets, not the canvas.
function offscreenWebGpu(canvas) {
  const real = canvas.getContext.bind(canvas);
  let config = null;
  let texture = null;
  const context = {
    canvas,
    configure(c) {
      config = c;
      texture?.destroy();
      texture = null;
    },
    unconfigure() {
      config = null;
    },
    getConfiguration: () => config,
    getCurrentTexture() {
      if (!texture || texture.width !== canvas.width || texture.height !== canvas.height) {
        texture?.destroy();
        texture = config.device.createTexture({
          size: [canvas.width, canvas.height],
          format: config.format,
          // GPUTextureUsage.RENDER_ATTACHMENT | COPY_SRC | COPY_DST | TEXTURE_BINDING
          usage: (config.usage ?? 0) | 0x10 | 0x01 | 0x02 | 0x04,
        });
      }
      return texture;
    },
  };
  canvas.getContext = (type, options) => (type === 'webgpu' ? context : real(type, options));
}

/**
 * A Babylon engine on `canvas` (default: a fresh one of `size` pixels),
 * 'webgl2' or 'webgpu'; `headless`: WebGPU without presenting to the canvas.
 */
export async function makeEngine(size, backend = 'webgl2', { canvas = null, headless = /HeadlessChrome/.test(navigator.userAgent) } = {}) {
  if (!canvas) {
    canvas = document.createElement('canvas');
    canvas.width = canvas.height = size;
    document.body.append(canvas);
  }
  if (backend === 'webgpu') {
    if (headless) offscreenWebGpu(canvas);
    const engine = new WebGPUEngine(canvas, { antialias: false });
    await engine.initAsync();
    return engine;
  }
  const engine = new Engine(canvas, false, { preserveDrawingBuffer: true, stencil: false, disableWebGL2Support: false });
  if (engine.webGLVersion !== 2) throw new Error('specgen-babylon example: no WebGL2');
  return engine;
}

// The backdrop, linear sRGB: the upper half the patches in 14 x 14 texel
// cells with a black gap, the lower half black with 1-texel white lines
// (row 0 at the bottom, as texture rows go up in three.js's DataTexture).
function backdropData(patches) {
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
  return { data, w, h };
}

/** An unlit material showing `texture` as it is (no lighting, no image processing). */
export function unlit(name, scene, texture, color = new Color3(0, 0, 0)) {
  const m = new StandardMaterial(name, scene);
  m.disableLighting = true;
  // Seen from either side: Babylon's plane faces -z.
  m.backFaceCulling = false;
  // Unlit, a StandardMaterial still adds its diffuse colour.
  m.diffuseColor = new Color3(0, 0, 0);
  m.specularColor = new Color3(0, 0, 0);
  // and adds an emissive texture to the emissive colour.
  m.emissiveColor = texture ? new Color3(0, 0, 0) : color;
  if (texture) m.emissiveTexture = texture;
  return m;
}

/**
 * A prism material: Babylon's refraction with dispersion. `abbe` is what
 * goes into subSurface.dispersion (Babylon's glTF loader writes 20 / glTF
 * dispersion there).
 */
export function prismMaterial(name, scene, ior, abbe, refraction) {
  const m = new PBRMaterial(name, scene);
  m.metallic = 0;
  m.roughness = 0;
  m.albedoColor = new Color3(1, 1, 1);
  m.subSurface.isRefractionEnabled = true;
  m.subSurface.refractionIntensity = 1;
  m.subSurface.indexOfRefraction = ior;
  m.subSurface.refractionTexture = refraction;
  // As the glTF loader sets KHR_materials_volume's thicknessFactor (0.6, the
  // three.js scene's thickness): the refracted ray is followed that far.
  m.subSurface.useThicknessAsDepth = true;
  m.subSurface.minimumThickness = 0;
  m.subSurface.maximumThickness = 0.6;
  m.subSurface.isDispersionEnabled = abbe > 0;
  m.subSurface.dispersion = abbe;
  return m;
}

/**
 * { scene, camera, wall, prisms, output }: prisms[row][column] is the mesh
 * with IOR IORS[row] and glTF dispersion DISPERSIONS[column], each with its
 * own PBRMaterial (subSurface.dispersion = 20 / d, as loaded from glTF);
 * the camera draws into `output`, a float target of `size` pixels without
 * tone mapping or any image processing. `flat`: flat-shaded prisms.
 */
export function buildScene(engine, patches, size, { flat = false } = {}) {
  const scene = new Scene(engine);
  scene.useRightHandedSystem = true;
  scene.clearColor = new Color4(0, 0, 0, 1);
  scene.imageProcessingConfiguration.isEnabled = false;
  scene.skipFrustumClipping = true;
  const camera = new FreeCamera('camera', new Vector3(0, 0, 9), scene);
  camera.setTarget(Vector3.Zero());
  camera.fov = (35 * Math.PI) / 180;
  camera.minZ = 0.1;
  camera.maxZ = 50;

  const { data, w, h } = backdropData(patches);
  const texture = new RawTexture(data, w, h, Constants.TEXTUREFORMAT_RGBA, scene, false, false,
    Constants.TEXTURE_NEAREST_SAMPLINGMODE, Constants.TEXTURETYPE_FLOAT);
  const wall = CreatePlane('wall', { width: 8, height: 4 }, scene);
  wall.position.z = -2;
  wall.material = unlit('wall', scene, texture);

  // What the prisms refract: the backdrop as the camera sees it, in half
  // floats as the glTF loader's transmission helper renders it (filterable
  // in WebGPU too, where 32-bit float textures are not).
  const refraction = new RenderTargetTexture('behind', size, scene, {
    generateMipMaps: false,
    type: Constants.TEXTURETYPE_HALF_FLOAT,
  });
  refraction.renderList = [wall];
  refraction.clearColor = new Color4(0, 0, 0, 1);
  scene.customRenderTargets.push(refraction);

  const output = new RenderTargetTexture('output', size, scene, {
    generateMipMaps: false,
    type: Constants.TEXTURETYPE_FLOAT,
  });
  output.clearColor = new Color4(0, 0, 0, 1);
  camera.outputRenderTarget = output;

  // A thin triangular prism lying along x, so that it bends the backdrop
  // vertically and spreads it into vertical fringes.
  const prisms = IORS.map((ior, row) =>
    DISPERSIONS.map((d, column) => {
      const prism = CreateCylinder(`prism-${row}-${column}`, { diameter: 0.8, height: 1, tessellation: 3 }, scene);
      // Babylon puts a cylinder's first edge on +x, three.js on +z: turned a
      // quarter about its axis, the cross-section is three.js's (an edge
      // towards the camera, a flat face at the back), not an edge pointing
      // up over a face turned to the floor, whose normals bend the backdrop
      // far more.
      prism.bakeTransformIntoVertices(Matrix.RotationY(-Math.PI / 2));
      // Babylon's cylinder, like three.js's, has radial normals; `flat`
      // gives it a prism's flat faces instead.
      if (flat) prism.convertToFlatShadedMesh();
      prism.material = prismMaterial(`prism-${row}-${column}`, scene, ior, 20 / d, refraction);
      prism.rotation.set(0, 0, Math.PI / 2);
      prism.scaling.set(1.3, 1.2, 0.45);
      prism.position.set((column - 1.5) * 1.5, (1.5 - row) * 0.95, 0);
      return prism;
    }),
  );
  return { scene, camera, wall, prisms, output, refraction, texture };
}

/** Resolves once every material of `scene` is compiled (rejects after `ms`). */
export function ready(scene, ms = 240000) {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`the scene was not ready after ${ms} ms (a shader did not compile?)`)), ms);
    scene.executeWhenReady(() => {
      clearTimeout(timer);
      resolve();
    });
  });
}

/** One frame into `world.output`, read back as linear floats (rgba per pixel). */
export async function read(world) {
  await ready(world.scene);
  world.scene.render();
  const px = await world.output.readPixels();
  return px instanceof Float32Array ? px : new Float32Array(px.buffer);
}
