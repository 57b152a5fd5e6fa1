// @ts-check
// The scene of the measurements, in PlayCanvas: the layout of specgen-three's
// (packages/specgen-three/example/scene.js), a grid of thin prisms, IOR down
// the rows and glTF dispersion across the columns, in front of a backdrop of
// measured colour patches (specgen eval's judging set) and thin white lines
// on black. PlayCanvas refracts into its scene colour map: the backdrop is
// opaque, drawn before the grab, and the prisms blend after it, as its glTF
// parser sets up a transmissive material.
import * as pc from 'playcanvas';

// The grid of specgen-three's scene (its scene.js imports three.js, so the
// two lists are repeated here rather than imported).
export const IORS = [1.33, 1.5, 1.76, 2.42];
export const DISPERSIONS = [0.5, 1, 2, 5];

// Headless Chromium on SwiftShader cannot present WebGPU to a canvas: with
// the canvas context configured the device is lost (reason `destroyed`,
// seen first as the first read-back's mapAsync failing). There the canvas's 'webgpu' context
// hands PlayCanvas plain GPU textures as its back buffer; everything read
// back renders into this app's own float target, never the back buffer.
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
          viewFormats: config.viewFormats ?? [],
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
 * A PlayCanvas app on a fresh canvas of `size` pixels ('webgl2' or
 * 'webgpu'), drawing into a float target without tone mapping or gamma;
 * `headless`: WebGPU without presenting to the canvas.
 * Resolves to { app, device, camera, target, size }.
 */
export async function makeApp(size, backend = 'webgl2', { headless = /HeadlessChrome/.test(navigator.userAgent) } = {}) {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  document.body.append(canvas);
  if (backend === 'webgpu' && headless) offscreenWebGpu(canvas);
  const deviceTypes = [backend === 'webgpu' ? pc.DEVICETYPE_WEBGPU : pc.DEVICETYPE_WEBGL2];
  const device = await pc.createGraphicsDevice(canvas, { deviceTypes, antialias: false, alpha: false });
  if (device.deviceType !== deviceTypes[0]) throw new Error(`specgen-playcanvas example: no ${backend} device`);
  const app = new pc.Application(canvas, { graphicsDevice: device });
  app.setCanvasFillMode(pc.FILLMODE_NONE);
  app.setCanvasResolution(pc.RESOLUTION_FIXED, size, size);
  app.scene.ambientLight = new pc.Color(0, 0, 0);
  const color = new pc.Texture(device, {
    name: 'output',
    width: size,
    height: size,
    format: pc.PIXELFORMAT_RGBA32F,
    mipmaps: false,
    minFilter: pc.FILTER_NEAREST,
    magFilter: pc.FILTER_NEAREST,
  });
  const target = new pc.RenderTarget({ colorBuffer: color, depth: true });
  const camera = new pc.Entity('camera');
  camera.addComponent('camera', {
    clearColor: new pc.Color(0, 0, 0, 1),
    fov: 35,
    nearClip: 0.1,
    farClip: 50,
    toneMapping: pc.TONEMAP_NONE,
    gammaCorrection: pc.GAMMA_NONE,
    renderTarget: target,
  });
  camera.setPosition(0, 0, 9);
  app.root.addChild(camera);
  // What the prisms refract: the opaque layer as this camera drew it.
  camera.camera.requestSceneColorMap(true);
  return { app, device, camera, target, color, size, backend };
}

/** A float texture of linear rgb `data` (w x h, row 0 at the bottom, as glTF's v goes up). */
export function floatTexture(device, data, w, h) {
  return new pc.Texture(device, {
    name: 'backdrop',
    width: w,
    height: h,
    format: pc.PIXELFORMAT_RGBA32F,
    mipmaps: false,
    minFilter: pc.FILTER_NEAREST,
    magFilter: pc.FILTER_NEAREST,
    addressU: pc.ADDRESS_CLAMP_TO_EDGE,
    addressV: pc.ADDRESS_CLAMP_TO_EDGE,
    levels: [data],
  });
}

// The backdrop, linear sRGB: the upper half the patches in 14 x 14 texel
// cells with a black gap, the lower half black with 1-texel white lines.
// PlayCanvas's textures put the first row at v = 1 (the top), so rows are
// written top-down here.
function backdrop(device, patches) {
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
      data.set([...c, 1], ((h - 1 - y) * w + x) * 4);
    }
  }
  return floatTexture(device, data, w, h);
}

/** An unlit material showing `texture` (or the colour `rgb`) as it is. */
export function unlit(texture, rgb = [0, 0, 0]) {
  const m = new pc.StandardMaterial();
  m.useLighting = false;
  m.useSkybox = false;
  m.useFog = false;
  m.diffuse = new pc.Color(0, 0, 0);
  m.specular = new pc.Color(0, 0, 0);
  if (texture) {
    m.emissive = new pc.Color(1, 1, 1);
    m.emissiveMap = texture;
  } else {
    m.emissive = new pc.Color(...rgb);
  }
  m.update();
  return m;
}

/**
 * A prism material as PlayCanvas's glTF parser makes one for
 * KHR_materials_transmission + volume + ior + dispersion: dynamic refraction,
 * blended after the colour grab, refractionIndex = 1 / ior.
 */
export function prismMaterial(ior, dispersion, thickness = 0.6) {
  const m = new pc.StandardMaterial();
  m.diffuse = new pc.Color(1, 1, 1);
  m.useMetalness = true;
  m.metalness = 0;
  m.gloss = 1;
  m.useSkybox = false;
  m.useFog = false;
  m.blendType = pc.BLEND_NORMAL;
  m.useDynamicRefraction = true;
  m.refraction = 1;
  m.refractionIndex = 1 / ior;
  m.thickness = thickness;
  m.dispersion = dispersion;
  m.update();
  return m;
}

/** An entity drawing `geometry` with `material` (added to the app's root). */
export function meshEntity(app, geometry, material, name) {
  const mesh = pc.Mesh.fromGeometry(app.graphicsDevice, geometry);
  const entity = new pc.Entity(name);
  entity.addComponent('render', { meshInstances: [new pc.MeshInstance(mesh, material)] });
  app.root.addChild(entity);
  return entity;
}

/** The material an entity of {@link meshEntity} draws with; `set` swaps it. */
export const materialOf = (entity) => entity.render.meshInstances[0].material;
export function setMaterial(entity, material) {
  entity.render.meshInstances[0].material = material;
}

/**
 * { ...ctx, wall, prisms }: prisms[row][column] is the entity with IOR
 * IORS[row] and dispersion DISPERSIONS[column], each with its own material.
 */
export function buildScene(ctx, patches) {
  const { app, device } = ctx;
  const wall = meshEntity(app, new pc.PlaneGeometry({ halfExtents: new pc.Vec2(4, 2), widthSegments: 1, lengthSegments: 1 }), unlit(backdrop(device, patches)), 'wall');
  // PlayCanvas's plane lies in xz facing +y: stand it up to face the camera.
  wall.setEulerAngles(90, 0, 0);
  wall.setPosition(0, 0, -2);
  // A thin triangular prism lying along x, so that it bends the backdrop
  // vertically and spreads it into vertical fringes.
  const geometry = new pc.CylinderGeometry({ radius: 0.4, height: 1, heightSegments: 1, capSegments: 3 });
  const prisms = IORS.map((ior, row) =>
    DISPERSIONS.map((dispersion, column) => {
      const prism = meshEntity(app, geometry, prismMaterial(ior, dispersion), `prism-${row}-${column}`);
      prism.setEulerAngles(0, 0, 90);
      prism.setLocalScale(1.3, 1.2, 0.45);
      prism.setPosition((column - 1.5) * 1.5, (1.5 - row) * 0.95, 0);
      return prism;
    }),
  );
  return { ...ctx, wall, prisms };
}

/** One frame into the float target, read back as linear rgba per pixel. */
export async function read(ctx) {
  ctx.app.render();
  const px = await ctx.color.read(0, 0, ctx.size, ctx.size, { renderTarget: ctx.target, immediate: true });
  return px instanceof Float32Array ? px : new Float32Array(px.buffer);
}
