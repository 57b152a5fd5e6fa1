// @ts-check
// specgen-three: renders a three.js MeshPhysicalMaterial's dispersion with a
// specgen table (chunk.js says how), in the three.js this module imports:
// the table in a float texture, patched into ShaderChunk's transmission chunk.
import { DataTexture, FloatType, NearestFilter, REVISION, RGBAFormat, ShaderChunk } from 'three';
import { patchRefraction } from './chunk.js';
import { defines, layoutTable, readTable } from './table.js';

/** @typedef {import('./index.js').SpecgenTable} SpecgenTable */
/** @typedef {import('./table.js').CheckedTable} CheckedTable */
/** @typedef {ReturnType<typeof defines>} Defines */
// three.js ships no declarations, so its materials and textures are `any`.
/** @typedef {any} Material */

/** The three.js releases whose transmission chunk this module patches. */
export const SUPPORTED_THREE = 'r164 to r187 (tested: 0.164.0 and 0.187.0)';

// The float texture that holds the table, read by texel.
const STORAGE = `	uniform highp sampler2D specgenTable;
	vec4 specgenTexel( int x, int y ) {
		return texelFetch( specgenTable, ivec2( x, y ), 0 );
	}
`;

/** @param {string} why */
function unsupported(why) {
  return new Error(
    `specgen-three expects three.js ${SUPPORTED_THREE}: this three.js (r${REVISION}) ${why}, so its dispersion cannot be patched`,
  );
}

/** @type {string | undefined} */
let patched;
// Not in userData, which material.clone() copies through JSON.
/** @type {WeakMap<Material, Controller>} */
const controllers = new WeakMap();

/**
 * The controller applySpecgen gave `material`, if any.
 * @param {Material} material
 */
export function specgenOf(material) {
  return controllers.get(material);
}

/** three.js's transmission_pars_fragment with the N-sample dispersion. */
export function patchedChunk() {
  if (patched !== undefined) return patched;
  const result = patchRefraction(ShaderChunk.transmission_pars_fragment, STORAGE);
  if (result.why) throw unsupported(result.why);
  // Without `why`, patchRefraction returned the patched text.
  patched = /** @type {string} */ (result.text);
  return patched;
}

/** @param {{ width: number, height: number, data: Float32Array }} laidOut */
function texture({ width, height, data }) {
  const tex = new DataTexture(data, width, height, RGBAFormat, FloatType);
  tex.minFilter = tex.magFilter = NearestFilter;
  tex.generateMipmaps = false;
  tex.needsUpdate = true;
  return tex;
}

/**
 * Render `material`'s dispersion with `table` (the object `generate` returns,
 * or the JSON `specgen -f json` prints). Calling it again swaps the table;
 * where N, the number of sets and the interleave tile's size are unchanged,
 * only the constants change (no new shader). Returns the material's
 * controller (also {@link specgenOf}(material)).
 * @param {Material} material
 * @param {SpecgenTable} table
 * @returns {Controller}
 */
export function applySpecgen(material, table) {
  if (!material?.isMeshPhysicalMaterial) {
    throw new TypeError('specgen-three: applySpecgen takes a MeshPhysicalMaterial');
  }
  const chunk = patchedChunk();
  const t = readTable(table);
  const wanted = defines(t);
  const state = controllers.get(material);
  if (state !== undefined) {
    state.swap(t, wanted);
    return state;
  }
  const controller = new Controller(material, t, wanted, chunk);
  controllers.set(material, controller);
  return controller;
}

class Controller {
  /**
   * @param {Material} material
   * @param {CheckedTable} t
   * @param {Defines} wanted
   * @param {string} chunk
   */
  constructor(material, t, wanted, chunk) {
    this.material = material;
    this.uniforms = {
      specgenTable: { value: texture(layoutTable(t)) },
      specgenFrame: { value: 0 },
    };
    this.sets = t.sets.length;
    this.defines = wanted;
    this.frame = 0;
    this.previous = material.onBeforeCompile;
    const uniforms = this.uniforms;
    const previous = this.previous;
    material.defines = { ...(material.defines ?? {}), ...wanted };
    /** @param {any} shader @param {any} renderer @this {Material} */
    material.onBeforeCompile = function (shader, renderer) {
      previous.call(this, shader, renderer);
      Object.assign(shader.uniforms, uniforms);
      shader.fragmentShader = shader.fragmentShader.replace('#include <transmission_pars_fragment>', chunk);
    };
    material.needsUpdate = true;
  }

  /** @param {CheckedTable} t @param {Defines} wanted */
  swap(t, wanted) {
    const keys = /** @type {Array<keyof Defines>} */ (Object.keys(wanted));
    const same = keys.every((k) => wanted[k] === this.defines[k]);
    const next = layoutTable(t);
    const current = this.uniforms.specgenTable.value;
    if (same) {
      current.image.data.set(next.data);
      current.needsUpdate = true;
    } else {
      current.dispose();
      this.uniforms.specgenTable.value = texture(next);
      this.material.defines = { ...this.material.defines, ...wanted };
      this.defines = wanted;
      this.sets = t.sets.length;
      this.material.needsUpdate = true;
    }
    this.setFrame(this.frame);
  }

  /**
   * The frame counter the app advances; the set is chosen from it per pixel.
   * @param {number} frame
   */
  setFrame(frame) {
    this.frame = frame;
    this.uniforms.specgenFrame.value = ((Math.trunc(frame) % this.sets) + this.sets) % this.sets;
  }

  /** Back to three.js's own dispersion. */
  dispose() {
    const m = this.material;
    m.onBeforeCompile = this.previous;
    for (const k of Object.keys(this.defines)) delete m.defines[k];
    this.uniforms.specgenTable.value.dispose();
    controllers.delete(m);
    m.needsUpdate = true;
  }
}
