// @ts-check
// specgen-three/model-viewer: a specgen table for the dispersive materials of
// a <model-viewer> (@google/model-viewer 4.4.0).
//
// model-viewer's usual build bundles its own three.js (r183), which this
// module never imports: every three.js object it touches is one
// model-viewer made (its scene, materials and renderer), and nothing it
// hands three.js is an object of another copy of three.js. So:
// - the table goes into the shader as constants, not as a texture (a
//   DataTexture from another three.js is not one the bundled renderer
//   owns), and the frame counter is a plain `{ value }` uniform;
// - the shader is patched in the text that the bundled three.js passes to
//   WebGL, with its own transmission chunk already in it, because that copy's
//   ShaderChunk is out of reach: the material's onBeforeCompile (three.js's
//   hook, which hands over the renderer) wraps the renderer's WebGL context's
//   shaderSource once, and the wrapper rewrites only fragment shaders whose
//   `#define SPECGEN_TABLE` names a live table. The patch is chunk.js's, on
//   the same whitespace-tolerant anchors as for three.js itself.
import { patchRefraction } from './chunk.js';
import { defines, layoutTable, readTable } from './table.js';

/** @typedef {import('./index.js').SpecgenTable} SpecgenTable */
/** @typedef {import('./table.js').CheckedTable} CheckedTable */
// model-viewer's bundled three.js objects, untyped here.
/** @typedef {any} Three */

/** The model-viewer releases this module is tested with. */
export const SUPPORTED_MODEL_VIEWER = '4.4.0 (its three.js r183)';

// `what`: the model-viewer, or its three.js.
/** @param {string} what @param {string} why */
function unsupported(what, why) {
  return new Error(
    `specgen-three/model-viewer expects model-viewer ${SUPPORTED_MODEL_VIEWER}: this ${what} ${why}, so its dispersion cannot be patched`,
  );
}

/**
 * The three.js scene of a <model-viewer>. model-viewer keeps it (a Scene
 * with queueRender) under a symbol described as 'scene', with no public
 * accessor; throws an Error when it is not there.
 * @param {any} element
 * @returns {Three}
 */
export function modelViewerScene(element) {
  if (typeof element !== 'object' || element === null || element.localName !== 'model-viewer') {
    throw new TypeError('specgen-three/model-viewer: applySpecgenToModelViewer takes a <model-viewer> element');
  }
  for (let o = element; o !== null; o = Object.getPrototypeOf(o)) {
    for (const key of Object.getOwnPropertySymbols(o)) {
      if (key.description !== 'scene') continue;
      const scene = element[key];
      if (scene?.isScene === true && typeof scene.queueRender === 'function' && typeof scene.traverse === 'function') {
        return scene;
      }
    }
  }
  if (globalThis.customElements?.get('model-viewer') === undefined) {
    throw new Error('specgen-three/model-viewer: <model-viewer> is not defined yet; call this once customElements.whenDefined("model-viewer") has resolved');
  }
  throw unsupported('model-viewer', "keeps no three.js scene under its 'scene' symbol");
}

// GLSL float literals that give back the float32 values.
const literal = (/** @type {number} */ v) => {
  const text = Number(v).toPrecision(9);
  return text.includes('.') || text.includes('e') ? text : `${text}.0`;
};

/**
 * The GLSL that declares specgenTexel over the table's texels, as constants.
 * @param {CheckedTable} t
 */
function constants(t) {
  const { width, height, data } = layoutTable(t);
  /** @type {string[]} */
  const texels = [];
  for (let i = 0; i < width * height; i++) {
    texels.push(`vec4( ${Array.from(data.subarray(4 * i, 4 * i + 4), literal).join(', ')} )`);
  }
  return `	const highp vec4 specgenTexels[ ${width * height} ] = vec4[ ${width * height} ](
		${texels.join(',\n\t\t')} );
	vec4 specgenTexel( int x, int y ) {
		return specgenTexels[ y * ${width} + x ];
	}
`;
}

/**
 * A whole fragment shader (the text three.js passes to WebGL) with the
 * N-sample dispersion for `table`; throws the Error the helper throws when
 * the text is not the three.js it knows.
 * @param {string} source
 * @param {SpecgenTable} table
 * @returns {string}
 */
export function patchFragment(source, table) {
  const result = patchRefraction(source, constants(readTable(table)));
  if (result.why) throw unsupported("model-viewer's three.js", result.why);
  return /** @type {string} */ (result.text);
}

// Table id -> { storage, controller }, for the shaderSource wrapper.
/** @type {Map<number, { storage: string, controller: ModelViewerController }>} */
const tables = new Map();
let nextTable = 1;
const TABLE = /^#define SPECGEN_TABLE (\d+)$/m;
/** @type {WeakSet<WebGL2RenderingContext>} */
const wrapped = new WeakSet();

/** @param {WebGL2RenderingContext} gl */
function wrapShaderSource(gl) {
  if (wrapped.has(gl)) return;
  wrapped.add(gl);
  const shaderSource = gl.shaderSource;
  /** @param {WebGLShader} shader @param {string} source @this {WebGL2RenderingContext} */
  gl.shaderSource = function (shader, source) {
    const id = TABLE.exec(source);
    const entry = id === null ? undefined : tables.get(Number(id[1]));
    if (entry === undefined || gl.getShaderParameter(shader, gl.SHADER_TYPE) !== gl.FRAGMENT_SHADER) {
      return shaderSource.call(this, shader, source);
    }
    const result = patchRefraction(source, entry.storage);
    if (result.why) {
      // Drawn stock from the next frame on, and said once, not every frame.
      const error = unsupported("model-viewer's three.js", result.why);
      entry.controller.fail(error);
      throw error;
    }
    return shaderSource.call(this, shader, /** @type {string} */ (result.text));
  };
}

const KEYS = ['SPECGEN_N', 'SPECGEN_M', 'SPECGEN_TILE_WIDTH', 'SPECGEN_TILE_HEIGHT', 'SPECGEN_TABLE'];

class ModelViewerController {
  /** @param {any} element @param {Three} scene @param {CheckedTable} t */
  constructor(element, scene, t) {
    this.element = element;
    this.scene = scene;
    this.sets = t.sets.length;
    /** @type {Error | null} */
    this.error = null;
    this.disposed = false;
    this.frame = 0;
    this.id = nextTable++;
    this.defines = { ...defines(t), SPECGEN_TABLE: this.id };
    this.uniform = { value: 0 };
    // Material -> its own onBeforeCompile, for dispose().
    /** @type {Map<Three, Three>} */
    this.patched = new Map();
    tables.set(this.id, { storage: constants(t), controller: this });
    this.onLoad = () => this.refresh();
    element.addEventListener('load', this.onLoad);
    if (element.loaded) this.refresh();
  }

  /** The dispersive MeshPhysicalMaterials of the model now shown. */
  dispersive() {
    /** @type {Set<Three>} */
    const found = new Set();
    this.scene.traverse((/** @type {Three} */ o) => {
      if (!o.isMesh) return;
      for (const m of Array.isArray(o.material) ? o.material : [o.material]) {
        if (m?.isMeshPhysicalMaterial && m.dispersion > 0) found.add(m);
      }
    });
    return found;
  }

  /** The materials the table is applied to now. */
  get materials() {
    return [...this.patched.keys()];
  }

  /**
   * Apply the table to every dispersive material of the model now shown (done
   * on each `load` event; call it after swapping materials yourself, for
   * example after a variant change) and ask model-viewer for a redraw.
   */
  refresh() {
    if (this.disposed) return;
    const now = this.dispersive();
    for (const m of this.patched.keys()) if (!now.has(m)) this.restore(m);
    for (const m of now) if (!this.patched.has(m)) this.patch(m);
    this.scene.queueRender();
  }

  /** @param {Three} material */
  patch(material) {
    const previous = material.onBeforeCompile;
    const uniform = this.uniform;
    this.patched.set(material, previous);
    material.defines = { ...(material.defines ?? {}), ...this.defines };
    /** @param {any} shader @param {any} renderer @this {Three} */
    material.onBeforeCompile = function (shader, renderer) {
      previous.call(this, shader, renderer);
      shader.uniforms.specgenFrame = uniform;
      wrapShaderSource(renderer.getContext());
    };
    material.needsUpdate = true;
  }

  /** @param {Three} material */
  restore(material) {
    material.onBeforeCompile = this.patched.get(material);
    for (const k of KEYS) delete material.defines?.[k];
    material.needsUpdate = true;
    this.patched.delete(material);
  }

  /**
   * The frame counter of a multi-frame table; model-viewer redraws for it.
   * @param {number} frame
   */
  setFrame(frame) {
    this.frame = frame;
    this.uniform.value = ((Math.trunc(frame) % this.sets) + this.sets) % this.sets;
    this.scene.queueRender();
  }

  /** @param {Error} error */
  fail(error) {
    this.error = error;
    this.dispose();
  }

  /** Back to model-viewer's own dispersion, now and after later loads. */
  dispose() {
    if (this.disposed) return;
    this.disposed = true;
    this.element.removeEventListener('load', this.onLoad);
    for (const m of [...this.patched.keys()]) this.restore(m);
    tables.delete(this.id);
    this.scene.queueRender();
  }
}

/** @type {WeakMap<object, ModelViewerController>} */
const controllers = new WeakMap();

/**
 * Render the dispersion of every dispersive MeshPhysicalMaterial of the
 * model `element` shows (glTF's KHR_materials_dispersion) with `table`, now
 * if the model is loaded and again after each `load` (a new `src`), and ask
 * model-viewer for a redraw. Calling it again for the same element replaces
 * the table (a new shader). Returns the element's controller.
 * @param {any} element
 * @param {SpecgenTable} table
 * @returns {ModelViewerController}
 */
export function applySpecgenToModelViewer(element, table) {
  const scene = modelViewerScene(element);
  const t = readTable(table);
  controllers.get(element)?.dispose();
  const controller = new ModelViewerController(element, scene, t);
  controllers.set(element, controller);
  return controller;
}
