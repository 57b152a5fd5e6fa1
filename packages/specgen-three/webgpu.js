// @ts-check
// specgen-three/webgpu: the same N-sample dispersion for three.js's
// WebGPURenderer (on WebGPU and on its WebGL2 fallback), which draws
// MeshPhysicalNodeMaterial, and MeshPhysicalMaterial converted to it, through
// its TSL lighting model instead of ShaderChunk. There, three.js's
// PhysicalLightingModel.start() makes the transmitted backdrop
// (getIBLVolumeRefraction: three samples at ior ∓ (ior − 1)·0.025·dispersion,
// channel i from sample i). A material given a table gets a lighting model
// whose start() makes that backdrop from N samples at
// ior_n = ior + (ior − 1)·(dispersion / 20)·offset_n, each fetched and
// attenuated as three.js fetches and attenuates its three, combined as
// max(Σ K_n s_n, 0), and then runs three.js's own start() for the rest.
import {
  BackSide,
  DataTexture,
  FloatType,
  MeshPhysicalNodeMaterial,
  NearestFilter,
  PhysicalLightingModel,
  REVISION,
  RGBAFormat,
  StandardNodeLibrary,
} from 'three/webgpu';
import {
  EnvironmentBRDF,
  Loop,
  attenuationColor,
  attenuationDistance,
  cameraPosition,
  cameraProjectionMatrix,
  cameraViewMatrix,
  cameraViewport,
  clamp,
  diffuseColor,
  diffuseContribution,
  dispersion,
  exp,
  float,
  int,
  ior,
  ivec2,
  length,
  log,
  log2,
  max,
  mix,
  modelWorldMatrix,
  normalWorld,
  normalize,
  positionWorld,
  refract,
  roughness,
  screenCoordinate,
  screenSize,
  specularColorBlended,
  specularF90,
  texture,
  textureBicubicLevel,
  thickness,
  transmission,
  uniform,
  vec2,
  vec3,
  vec4,
  viewportMipTexture,
  viewportOpaqueMipTexture,
} from 'three/tsl';
import { layoutTable, readTable, tableShape } from './table.js';

/** @typedef {import('./index.js').SpecgenTable} SpecgenTable */
/** @typedef {import('./table.js').CheckedTable} CheckedTable */
/** @typedef {ReturnType<typeof tableShape>} Shape */
// three.js ships no declarations: its materials, nodes and builders are `any`.
/** @typedef {any} Three */

/** The three.js releases whose node lighting model this module extends. */
export const SUPPORTED_THREE = 'r187 (tested: 0.187.0)';
const REVISIONS = ['187'];

/** @param {string} why */
function unsupported(why) {
  return new Error(
    `specgen-three/webgpu expects three.js ${SUPPORTED_THREE}: this three.js (r${REVISION}) ${why}, so its dispersion cannot be replaced`,
  );
}

// What the replacement relies on, checked by shape rather than by text where
// a minifier would rename: the lighting model keeps its transmission and
// dispersion flags as the 5th and 6th constructor arguments, its start()
// makes context.backdrop and context.backdropAlpha under
// `this.transmission`, passing the dispersion only under `this.dispersion`,
// and the node library converts a MeshPhysicalMaterial by copying every
// enumerable property onto a fresh MeshPhysicalNodeMaterial (which is how a
// hook set on the material reaches the converted one).
let checked = false;
function checkThree() {
  if (checked) return;
  if (!REVISIONS.includes(REVISION)) throw unsupported('is another release');
  const start = PhysicalLightingModel?.prototype?.start;
  if (typeof start !== 'function' || typeof MeshPhysicalNodeMaterial?.prototype?.setupLightingModel !== 'function') {
    throw unsupported('has no PhysicalLightingModel.start or MeshPhysicalNodeMaterial.setupLightingModel');
  }
  const model = new PhysicalLightingModel(false, false, false, false, true, true);
  if (model.transmission !== true || model.dispersion !== true) {
    throw unsupported('takes the lighting model\'s transmission and dispersion flags in another order');
  }
  const source = start.toString();
  const anchors = [
    /if\s*\(\s*this\.transmission\s*(===\s*(true|!0)\s*)?\)/,
    /\.backdrop\s*=/,
    /\.backdropAlpha\s*=/,
    /this\.dispersion\s*\?/,
  ];
  if (!anchors.every((a) => a.test(source))) {
    throw unsupported('makes the transmitted backdrop elsewhere than PhysicalLightingModel.start');
  }
  const fromMaterial = Object.getPrototypeOf(StandardNodeLibrary.prototype)?.fromMaterial;
  if (typeof fromMaterial !== 'function' || !/for\s*\(\s*(const|let|var)\s+\w+\s+in\s+\w+\s*\)/.test(fromMaterial.toString())) {
    throw unsupported('converts a MeshPhysicalMaterial to a node material another way');
  }
  checked = true;
}

// For back-side materials three.js samples a viewport copy that includes the
// transmissive objects drawn so far; front-side ones sample the shared
// opaque copy, which viewportOpaqueMipTexture returns.
const backSideViewport = viewportMipTexture();

/**
 * Which set this pixel shows: row of the table texture (an int node).
 * @param {Controller} state
 * @returns {Three}
 */
function setRow(state) {
  const { sets, tileWidth, tileHeight } = state.shape;
  if (sets === 1) return int(0);
  if (tileWidth === 0) return state.frame;
  // screenCoordinate counts rows from the top; the tile counts them from the
  // bottom, as gl_FragCoord does in the WebGL entry, so that a pixel shows
  // the same set in both renderers.
  const x = int(screenCoordinate.x).mod(int(tileWidth));
  const y = int(screenSize.y.sub(screenCoordinate.y)).mod(int(tileHeight));
  const offset = int(state.table.load(ivec2(y.mul(int(tileWidth)).add(x), int(sets))).r);
  return state.frame.add(offset).mod(int(sets));
}

/**
 * The backdrop three.js's getIBLVolumeRefraction returns, from the table's N samples.
 * @param {Controller} state
 * @param {Three} builder
 * @returns {Three}
 */
function backdrop(state, builder) {
  const v = cameraPosition.sub(positionWorld).normalize();
  const n = normalWorld;
  const viewport = builder.material.side === BackSide ? (/** @type {Three} */ uv) => backSideViewport.sample(uv) : viewportOpaqueMipTexture;
  const row = setRow(state).toVar('specgenSet');
  const light = vec3(0).toVar('specgenLight');
  const transmitted = vec3(0).toVar('specgenTransmittance');
  const alpha = float(0).toVar('specgenAlpha');
  // The thickness is in model space; a ray through the volume is scaled by
  // the model matrix's column lengths, as three.js scales its three.
  const modelScale = vec3(
    length(modelWorldMatrix.element(0).xyz),
    length(modelWorldMatrix.element(1).xyz),
    length(modelWorldMatrix.element(2).xyz),
  );
  Loop(state.shape.n, (/** @type {{ i: Three }} */ { i }) => {
    const k0 = state.table.load(ivec2(i.mul(int(3)), row));
    const k1 = state.table.load(ivec2(i.mul(int(3)).add(int(1)), row));
    const k2 = state.table.load(ivec2(i.mul(int(3)).add(int(2)), row));
    const sampleIor = ior.add(ior.sub(1).mul(dispersion.div(20)).mul(k0.w)).toVar();
    const ray = normalize(refract(v.negate(), normalize(n), float(1).div(sampleIor))).mul(thickness.mul(modelScale)).toVar();
    const ndc = cameraProjectionMatrix.mul(cameraViewMatrix.mul(vec4(positionWorld.add(ray), 1)));
    const coords = ndc.xy.div(ndc.w).add(1).div(2);
    // Normalised device y points up, texture v down.
    const uv = vec2(coords.x, coords.y.oneMinus());
    const screen = viewport(uv.mul(cameraViewport.zw).add(cameraViewport.xy).div(screenSize));
    // Rougher and denser surfaces blur the backdrop: a mip level from the
    // roughness, scaled to nothing at IOR 1 and fully from IOR 1.5 up.
    const lod = log2(cameraViewport.z).mul(roughness.mul(clamp(sampleIor.mul(2).sub(2), 0, 1)));
    const s = textureBicubicLevel(screen, lod).toVar();
    // Beer's law over the ray's length; no attenuation at distance 0.
    const beer = exp(log(attenuationColor).mul(length(ray).div(attenuationDistance)));
    const t = diffuseContribution.mul(attenuationDistance.notEqual(0).select(beer, vec3(1))).toVar();
    const weigh = (/** @type {Three} */ c) => vec3(k0.xyz.dot(c), k1.xyz.dot(c), k2.xyz.dot(c));
    light.addAssign(weigh(t.mul(s.rgb)));
    // What the opacity below reads: for a per-channel table, three.js's own transmittance.
    transmitted.addAssign(weigh(t));
    alpha.addAssign(s.a);
  });
  const colour = max(light, 0);
  const transmittance = max(transmitted, 0);
  const specular = vec3(
    EnvironmentBRDF({ dotNV: n.dot(v).clamp(), specularColor: specularColorBlended, specularF90, roughness }),
  );
  // Less transmitted light, more opacity: three.js's approximation, with the mean alpha of the samples.
  const factor = transmittance.r.add(transmittance.g, transmittance.b).div(3);
  return vec4(specular.oneMinus().mul(colour), alpha.div(state.shape.n).oneMinus().mul(factor).oneMinus());
}

/**
 * `model` (three.js's, for this material) with the table's backdrop.
 * @param {Three} model
 * @param {Controller} state
 * @returns {Three}
 */
function replaceBackdrop(model, state) {
  const start = model.start;
  /** @param {Three} builder @this {Three} */
  model.start = function (builder) {
    const context = builder.context;
    context.backdrop = backdrop(state, builder);
    context.backdropAlpha = transmission;
    diffuseColor.a.mulAssign(mix(1, context.backdrop.a, transmission));
    // three.js's start() without its own backdrop: everything else it sets up.
    this.transmission = false;
    try {
      start.call(this, builder);
    } finally {
      this.transmission = true;
    }
  };
  return model;
}

/** @param {{ width: number, height: number, data: Float32Array }} laidOut */
function tableTexture({ width, height, data }) {
  const tex = new DataTexture(data, width, height, RGBAFormat, FloatType);
  tex.minFilter = tex.magFilter = NearestFilter;
  tex.generateMipmaps = false;
  tex.needsUpdate = true;
  return tex;
}

// Not in userData, which material.clone() copies through JSON.
/** @type {WeakMap<Three, Controller>} */
const controllers = new WeakMap();

/**
 * The controller applySpecgen gave `material`, if any.
 * @param {Three} material
 */
export function specgenOf(material) {
  return controllers.get(material);
}

/**
 * Render `material`'s dispersion with `table` (the object `generate`
 * returns, or the JSON `specgen -f json` prints) in WebGPURenderer.
 * `material` is a MeshPhysicalNodeMaterial or a MeshPhysicalMaterial.
 * Calling it again swaps the table; where N, the number of sets and the
 * interleave tile's size are unchanged, only the constants change (no new
 * shader). Returns the material's controller (also {@link specgenOf}(material)).
 * @param {Three} material
 * @param {SpecgenTable} table
 * @returns {Controller}
 */
export function applySpecgen(material, table) {
  if (!(material?.isMeshPhysicalNodeMaterial || material?.isMeshPhysicalMaterial)) {
    throw new TypeError('specgen-three/webgpu: applySpecgen takes a MeshPhysicalNodeMaterial or a MeshPhysicalMaterial');
  }
  checkThree();
  const t = readTable(table);
  const state = controllers.get(material);
  if (state !== undefined) {
    state.swap(t);
    return state;
  }
  const controller = new Controller(material, t);
  controllers.set(material, controller);
  return controller;
}

// The hooks live as own properties of the material: a node material's own
// method overrides its prototype's, and three.js's conversion of a
// MeshPhysicalMaterial copies them onto the MeshPhysicalNodeMaterial it builds.
// specgenFrameNode is there because three.js refreshes a material's uniforms
// and textures on every draw only when one of its properties is a node
// (NodeMaterialObserver); without it a new frame or a same-size table would
// not reach the GPU.
const HOOKS = ['setupLightingModel', 'customProgramCacheKey', 'specgenFrameNode'];

class Controller {
  /** @param {Three} material @param {CheckedTable} t */
  constructor(material, t) {
    this.material = material;
    this.shape = tableShape(t);
    this.table = texture(tableTexture(layoutTable(t)));
    this.frame = uniform(0, 'int');
    this.sets = this.shape.sets;
    this.frameNumber = 0;
    /** @type {Record<string, Function>} */
    this.previous = Object.fromEntries(HOOKS.filter((k) => Object.hasOwn(material, k)).map((k) => [k, material[k]]));
    const state = this;
    const previous = this.previous;
    /** @param {Three} builder @this {Three} */
    material.setupLightingModel = function (builder) {
      const own = previous.setupLightingModel ?? Object.getPrototypeOf(this).setupLightingModel;
      const model = own.call(this, builder);
      if (!(model instanceof PhysicalLightingModel)) {
        throw unsupported('gives this material a lighting model that is not a PhysicalLightingModel');
      }
      return model.transmission === true && model.dispersion === true ? replaceBackdrop(model, state) : model;
    };
    /** @this {Three} */
    material.customProgramCacheKey = function () {
      const own = previous.customProgramCacheKey ?? Object.getPrototypeOf(this).customProgramCacheKey;
      const { n, sets, tileWidth, tileHeight } = state.shape;
      return `${own.call(this)}|specgen ${n} ${sets} ${tileWidth}x${tileHeight}`;
    };
    material.specgenFrameNode = this.frame;
    material.needsUpdate = true;
  }

  /** @param {CheckedTable} t */
  swap(t) {
    const shape = tableShape(t);
    const keys = /** @type {Array<keyof Shape>} */ (Object.keys(shape));
    const same = keys.every((k) => shape[k] === this.shape[k]);
    const next = layoutTable(t);
    const current = this.table.value;
    if (same) {
      current.image.data.set(next.data);
      current.needsUpdate = true;
    } else {
      current.dispose();
      this.table.value = tableTexture(next);
      this.shape = shape;
      this.sets = shape.sets;
      this.material.needsUpdate = true;
    }
    this.setFrame(this.frameNumber);
  }

  /**
   * The frame counter the app advances; the set is chosen from it per pixel.
   * @param {number} frame
   */
  setFrame(frame) {
    this.frameNumber = frame;
    this.frame.value = ((Math.trunc(frame) % this.sets) + this.sets) % this.sets;
  }

  /** Back to three.js's own dispersion. */
  dispose() {
    const m = this.material;
    for (const k of HOOKS) {
      if (k in this.previous) m[k] = this.previous[k];
      else delete m[k];
    }
    this.table.value.dispose();
    controllers.delete(m);
    m.needsUpdate = true;
  }
}
