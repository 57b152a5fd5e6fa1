// @ts-check
// specgen-babylon: renders a Babylon.js PBRMaterial's dispersion with a
// specgen table. Babylon takes three refraction samples, one kept per channel;
// with a table the material takes N, at
//   ior_n = ior + (ior - 1) * (d / 20) * offset_n
// with d the glTF dispersion, each fetched as Babylon fetches its three
// (sampleEnvironmentRefraction, unchanged), and combines them as
// max(sum_n K_n s_n, 0). A MaterialPluginBase plugin does it, for GLSL
// (WebGL2) and WGSL (WebGPU).
import { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine.js';
import { Constants } from '@babylonjs/core/Engines/constants.js';
import { MaterialPluginBase } from '@babylonjs/core/Materials/materialPluginBase.js';
import { RegisterMaterialPlugin, UnregisterMaterialPlugin } from '@babylonjs/core/Materials/materialPluginManager.js';
import { RawTexture } from '@babylonjs/core/Materials/Textures/rawTexture.js';
import { ShaderStore } from '@babylonjs/core/Engines/shaderStore.js';
import { ShaderLanguage } from '@babylonjs/core/Materials/shaderLanguage.js';
// The includes whose dispersion loop is replaced, loaded here so that their
// text can be checked before any material compiles.
import '@babylonjs/core/Shaders/ShadersInclude/pbrBlockSubSurface.js';
import '@babylonjs/core/ShadersWGSL/ShadersInclude/pbrBlockSubSurface.js';

/** The Babylon.js releases whose pbrBlockSubSurface this module patches. */
export const SUPPORTED_BABYLON = '@babylonjs/core 9.37 (tested: 9.37.1)';

const NAME = 'Specgen';

/** @typedef {import('./index.js').SpecgenTable} SpecgenTable */
/** @typedef {import('./index.js').SpecgenOptions} SpecgenOptions */
/** @typedef {import('@babylonjs/core/Materials/material.js').Material} Material */
/** @typedef {import('@babylonjs/core/Materials/uniformBuffer.js').UniformBuffer} UniformBuffer */
/** @typedef {import('@babylonjs/core/Materials/Textures/baseTexture.js').BaseTexture} BaseTexture */
/** @typedef {{ offset: number, matrix: number[][] }} Sample */
/** @typedef {{ n: number, sets: Array<{ samples: Sample[] }>, tile: { width: number, height: number, offsets: number[] } | null }} CheckedTable */
/** @typedef {ReturnType<typeof shape>} Shape */

// A whitespace-tolerant pattern for a piece of shader text: its tokens in
// order, with any whitespace (or none) between them, since Babylon ships its
// shaders minified.
/** @param {string} text */
function anchor(text) {
  const tokens = /** @type {RegExpMatchArray} */ (text.match(/[A-Za-z_][A-Za-z0-9_]*|\d+(?:\.\d*)?|\S/g));
  return tokens.map((t) => t.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')).join('\\s*');
}

// Babylon's dispersion in subSurfaceBlock (pbrBlockSubSurface, 9.37): the
// spread and the loop head over three IORs, and the loop's end that keeps
// channel i of sample i. Between the two, the sampleEnvironmentRefraction
// call stays as it is.
const LOOP = {
  [ShaderLanguage.GLSL]: anchor(
    'float realIOR=1.0/refraction_ior;float iorDispersionSpread=0.04*dispersion*(realIOR-1.0);' +
      'vec3 iors=vec3(1.0/(realIOR-iorDispersionSpread),refraction_ior,1.0/(realIOR+iorDispersionSpread));' +
      'for (int i=0; i<3; i++) {refraction_ior=iors[i];',
  ),
  [ShaderLanguage.WGSL]: anchor(
    'var realIOR: f32=1.0/refraction_ior;var iorDispersionSpread: f32=0.04*dispersion*(realIOR-1.0);' +
      'var iors: vec3f= vec3f(1.0/(realIOR-iorDispersionSpread),refraction_ior,1.0/(realIOR+iorDispersionSpread));' +
      'for (var i: i32=0; i<3; i++) {refraction_ior=iors[i];',
  ),
};
const KEEP = anchor('environmentRefraction[i]=envSample[i];}');
const FETCH = anchor('envSample') + '[^;]*=\\s*sampleEnvironmentRefraction\\s*\\(';

const INCLUDE = 'pbrBlockSubSurface';
const LANGUAGE_NAME = { [ShaderLanguage.GLSL]: 'GLSL', [ShaderLanguage.WGSL]: 'WGSL' };

/** @param {ShaderLanguage} language @param {string} why */
function unsupported(language, why) {
  return new Error(
    `specgen-babylon expects ${SUPPORTED_BABYLON}: this Babylon.js (${AbstractEngine.Version}) ${why} in ${INCLUDE} (${LANGUAGE_NAME[language]}), so its dispersion cannot be patched`,
  );
}

/** Throws unless both languages' pbrBlockSubSurface hold the loop this module replaces, once each. */
export function checkShaders() {
  for (const language of [ShaderLanguage.GLSL, ShaderLanguage.WGSL]) {
    const text = ShaderStore.GetIncludesShadersStore(language)[INCLUDE];
    if (typeof text !== 'string') throw unsupported(language, 'has no include');
    const head = [...text.matchAll(new RegExp(LOOP[language], 'g'))];
    const keep = [...text.matchAll(new RegExp(KEEP, 'g'))];
    if (head.length !== 1) throw unsupported(language, "has another dispersion spread (0.04 * dispersion * (ior - 1), three IORs)");
    if (keep.length !== 1 || /** @type {number} */ (keep[0].index) < /** @type {number} */ (head[0].index)) {
      throw unsupported(language, 'keeps the dispersion samples differently (channel i of sample i)');
    }
    const between = text.slice(/** @type {number} */ (head[0].index) + head[0][0].length, keep[0].index);
    if ([...between.matchAll(new RegExp(FETCH, 'g'))].length !== 1) {
      throw unsupported(language, 'fetches the dispersion samples differently (one sampleEnvironmentRefraction per IOR)');
    }
  }
}

// The table: row m holds set m, sample n in texels 3n..3n+2 (K_n's rows in
// rgb, offset_n in the first texel's alpha); with an interleave tile, row M
// holds the tile's offsets in red, row-major from the window origin of the
// fragment position (bottom left in WebGL2, top left in WebGPU).
const GLSL = {
  CUSTOM_FRAGMENT_DEFINITIONS: `
#ifdef SPECGEN
uniform highp sampler2D specgenTable;
int specgenSet() {
#if SPECGEN_M == 1
	return 0;
#elif SPECGEN_TILE_WIDTH > 0
	ivec2 p = ivec2(gl_FragCoord.xy);
	int i = (p.y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + p.x % SPECGEN_TILE_WIDTH;
	int offset = int(texelFetch(specgenTable, ivec2(i, SPECGEN_M), 0).r);
	return (int(specgenParams.y) + offset) % SPECGEN_M;
#else
	return int(specgenParams.y) % SPECGEN_M;
#endif
}
#endif
`,
  head: `
#ifdef SPECGEN
float specgenIor = 1.0 / refraction_ior;
int specgenRow = specgenSet();
vec3 specgenSum = vec3(0.0);
for (int specgenI = 0; specgenI < SPECGEN_N; specgenI++) {
	vec4 specgenK0 = texelFetch(specgenTable, ivec2(3 * specgenI, specgenRow), 0);
	vec4 specgenK1 = texelFetch(specgenTable, ivec2(3 * specgenI + 1, specgenRow), 0);
	vec4 specgenK2 = texelFetch(specgenTable, ivec2(3 * specgenI + 2, specgenRow), 0);
	refraction_ior = 1.0 / (specgenIor + (specgenIor - 1.0) * (specgenParams.x / 20.0) * specgenK0.w);
#else
$0
#endif
`,
  // Columns are K's rows, so (s * kRows) is K s.
  keep: `
#ifdef SPECGEN
	specgenSum += envSample.rgb * mat3(specgenK0.xyz, specgenK1.xyz, specgenK2.xyz);
}
environmentRefraction.rgb = max(specgenSum, vec3(0.0));
#else
$0
#endif
`,
};

const WGSL = {
  CUSTOM_FRAGMENT_DEFINITIONS: `
#ifdef SPECGEN
var specgenTable: texture_2d<f32>;
fn specgenSet() -> i32 {
#if SPECGEN_M == 1
	return 0;
#elif SPECGEN_TILE_WIDTH > 0
	let p = vec2i(fragmentInputs.position.xy);
	let i = (p.y % SPECGEN_TILE_HEIGHT) * SPECGEN_TILE_WIDTH + p.x % SPECGEN_TILE_WIDTH;
	let offset = i32(textureLoad(specgenTable, vec2i(i, SPECGEN_M), 0).r);
	return (i32(uniforms.specgenParams.y) + offset) % SPECGEN_M;
#else
	return i32(uniforms.specgenParams.y) % SPECGEN_M;
#endif
}
#endif
`,
  head: `
#ifdef SPECGEN
let specgenIor: f32 = 1.0 / refraction_ior;
let specgenRow: i32 = specgenSet();
var specgenSum: vec3f = vec3f(0.0);
for (var specgenI: i32 = 0; specgenI < SPECGEN_N; specgenI++) {
	let specgenK0: vec4f = textureLoad(specgenTable, vec2i(3 * specgenI, specgenRow), 0);
	let specgenK1: vec4f = textureLoad(specgenTable, vec2i(3 * specgenI + 1, specgenRow), 0);
	let specgenK2: vec4f = textureLoad(specgenTable, vec2i(3 * specgenI + 2, specgenRow), 0);
	refraction_ior = 1.0 / (specgenIor + (specgenIor - 1.0) * (uniforms.specgenParams.x / 20.0) * specgenK0.w);
#else
$0
#endif
`,
  keep: `
#ifdef SPECGEN
	specgenSum += envSample.rgb * mat3x3f(specgenK0.xyz, specgenK1.xyz, specgenK2.xyz);
}
environmentRefraction = vec4f(max(specgenSum, vec3f(0.0)), environmentRefraction.a);
#else
$0
#endif
`,
};

/** @param {ShaderLanguage} language */
function customCode(language) {
  const code = language === ShaderLanguage.WGSL ? WGSL : GLSL;
  return {
    CUSTOM_FRAGMENT_DEFINITIONS: code.CUSTOM_FRAGMENT_DEFINITIONS,
    // '!g!' marks a regular expression (flags g) to the plugin manager; $0 is the match.
    [`!g!${LOOP[language]}`]: code.head,
    [`!g!${KEEP}`]: code.keep,
  };
}

/**
 * @param {SpecgenTable['interleave'] | null} interleave
 * @param {number} sets
 * @returns {CheckedTable['tile']}
 */
function tile(interleave, sets) {
  if (interleave === undefined || interleave === null) return null;
  const { width, height } = interleave;
  const offsets = (interleave.offsets ?? []).flat();
  const size = Number.isInteger(width) && Number.isInteger(height) && width > 0 && height > 0;
  if (!size || offsets.length !== width * height || !offsets.every(Number.isInteger)) {
    throw new TypeError('specgen-babylon: the table\'s "interleave" needs integer width, height and width x height integer offsets');
  }
  if (!offsets.every((o) => o >= 0 && o < sets)) {
    throw new RangeError(`specgen-babylon: the "interleave" offsets must lie in 0..${sets - 1}, one per set of the table's ${sets}`);
  }
  return sets === 1 ? null : { width, height, offsets };
}

/**
 * The sets of a table object (`generate` or `specgen -f json`), checked.
 * @param {SpecgenTable} table
 * @returns {CheckedTable}
 */
export function readTable(table) {
  /** @type {CheckedTable['sets']} */
  const sets = Array.isArray(table?.frames) ? table.frames : [/** @type {CheckedTable['sets'][0]} */ (table)];
  const n = sets[0]?.samples?.length;
  if (n === undefined || !Number.isInteger(n) || n < 1) {
    throw new TypeError('specgen-babylon: a table is the object specgen -f json prints (samples, or frames of samples)');
  }
  for (const set of sets) {
    const ok =
      set?.samples?.length === n &&
      set.samples.every(
        (s) =>
          Number.isFinite(s?.offset) &&
          s.matrix?.length === 3 &&
          s.matrix.every((row) => row?.length === 3 && row.every(Number.isFinite)),
      );
    if (!ok) {
      throw new TypeError(`specgen-babylon: every set of the table needs ${n} samples, each a finite offset and a 3x3 matrix of finite numbers`);
    }
  }
  return { n, sets, tile: tile(table.interleave, sets.length) };
}

/** @param {CheckedTable} t */
function layout({ n, sets, tile }) {
  const width = Math.max(3 * n, tile ? tile.width * tile.height : 1);
  const height = sets.length + (tile ? 1 : 0);
  const data = new Float32Array(width * height * 4);
  sets.forEach((set, m) => {
    set.samples.forEach((s, i) => {
      for (let r = 0; r < 3; r++) {
        const at = (m * width + 3 * i + r) * 4;
        data.set(s.matrix[r], at);
        if (r === 0) data[at + 3] = s.offset;
      }
    });
  });
  if (tile) tile.offsets.forEach((o, i) => (data[(sets.length * width + i) * 4] = o));
  return { width, height, data };
}

/** @param {CheckedTable} t */
function shape(t) {
  return {
    SPECGEN_N: t.n,
    SPECGEN_M: t.sets.length,
    SPECGEN_TILE_WIDTH: t.tile ? t.tile.width : 0,
    SPECGEN_TILE_HEIGHT: t.tile ? t.tile.height : 0,
  };
}

/**
 * @param {SpecgenOptions | undefined} options
 * @returns {number | null}
 */
function dispersionOption(options) {
  const d = options?.dispersion;
  if (d === undefined || d === null) return null;
  if (!Number.isFinite(d) || d < 0) {
    throw new RangeError(`specgen-babylon: the dispersion option is glTF's dispersion (20 / Abbe number), a finite number >= 0, not ${d}`);
  }
  return d;
}

/**
 * The plugin on one PBRMaterial. It stays on the material once added (Babylon
 * has no way to take a plugin off); without a table it compiles Babylon's own
 * code, since every replacement keeps the original under `#ifndef SPECGEN`.
 */
export class SpecgenPlugin extends MaterialPluginBase {
  /** @param {Material} material */
  constructor(material) {
    super(material, NAME, 300, { SPECGEN: false, SPECGEN_N: 3, SPECGEN_M: 1, SPECGEN_TILE_WIDTH: 0, SPECGEN_TILE_HEIGHT: 0 });
    this.doNotSerialize = true;
    /** @type {CheckedTable | null} */
    this._table = null;
    /** @type {RawTexture | null} */
    this._texture = null;
    /** @type {Shape | null} */
    this._shape = null;
    /** @type {number | null} */
    this._dispersion = null;
    this.frame = 0;
    this._sets = 1;
    /** @type {number | undefined} */
    this._frameSet = undefined;
  }

  getClassName() {
    return 'SpecgenPlugin';
  }

  /** @param {ShaderLanguage} language */
  isCompatible(language) {
    return language === ShaderLanguage.GLSL || language === ShaderLanguage.WGSL;
  }

  /** The glTF dispersion d the samples are spread with. */
  get dispersion() {
    if (this._dispersion !== null) return this._dispersion;
    // Babylon documents subSurface.dispersion as an Abbe number, and its glTF
    // loader stores 20 / (glTF dispersion) there.
    const abbe = /** @type {import('@babylonjs/core/Materials/PBR/pbrMaterial.js').PBRMaterial} */ (this._material).subSurface.dispersion;
    return abbe > 0 ? 20 / abbe : 0;
  }

  /**
   * Swap in `table` (already read); a same-shape table only rewrites the texture.
   * @param {CheckedTable} t
   * @param {SpecgenOptions} [options]
   */
  _set(t, options) {
    const dispersion = dispersionOption(options);
    const next = layout(t);
    const wanted = shape(t);
    const keys = /** @type {Array<keyof Shape>} */ (Object.keys(wanted));
    const current = this._shape;
    const same = this._texture && keys.every((k) => wanted[k] === /** @type {Shape} */ (current)[k]);
    if (same) {
      /** @type {RawTexture} */ (this._texture).update(next.data);
    } else {
      this._texture?.dispose();
      this._texture = new RawTexture(
        next.data,
        next.width,
        next.height,
        Constants.TEXTUREFORMAT_RGBA,
        this._material.getScene(),
        false,
        false,
        Constants.TEXTURE_NEAREST_SAMPLINGMODE,
        Constants.TEXTURETYPE_FLOAT,
      );
      this._texture.name = 'specgenTable';
      this._shape = wanted;
      this.markAllDefinesAsDirty();
    }
    this._dispersion = dispersion;
    this._sets = t.sets.length;
    this._table = t;
    this._enable(true);
    this.setFrame(this.frame);
  }

  /**
   * The frame counter the app advances; the set is chosen from it per pixel.
   * @param {number} frame
   */
  setFrame(frame) {
    if (!Number.isFinite(frame)) throw new RangeError(`specgen-babylon: setFrame takes a finite frame number, not ${frame}`);
    this.frame = frame;
    this._frameSet = ((Math.trunc(frame) % this._sets) + this._sets) % this._sets;
  }

  /** Back to Babylon's own dispersion (the plugin stays, compiling Babylon's code). */
  dispose() {
    this._texture?.dispose();
    this._texture = null;
    this._table = null;
    this._shape = null;
    this.markAllDefinesAsDirty?.();
  }

  /** @param {Record<string, any>} defines */
  prepareDefines(defines) {
    const on = this._table !== null;
    defines.SPECGEN = on;
    const s = this._shape ?? { SPECGEN_N: 3, SPECGEN_M: 1, SPECGEN_TILE_WIDTH: 0, SPECGEN_TILE_HEIGHT: 0 };
    for (const k of /** @type {Array<keyof Shape>} */ (Object.keys(s))) defines[k] = s[k];
  }

  isReadyForSubMesh() {
    return this._table === null || /** @type {RawTexture} */ (this._texture).isReady();
  }

  /** @param {string[]} samplers */
  getSamplers(samplers) {
    samplers.push('specgenTable');
  }

  /** @param {BaseTexture[]} textures */
  getActiveTextures(textures) {
    if (this._texture) textures.push(this._texture);
  }

  /** @param {BaseTexture} texture */
  hasTexture(texture) {
    return texture === this._texture;
  }

  /** @param {ShaderLanguage} language */
  getUniforms(language) {
    return {
      ubo: [{ name: 'specgenParams', size: 2, type: 'vec2' }],
      fragment: language === ShaderLanguage.WGSL ? '' : 'uniform vec2 specgenParams;',
    };
  }

  /** @param {UniformBuffer} uniformBuffer */
  bindForSubMesh(uniformBuffer) {
    if (this._table === null) return;
    uniformBuffer.updateFloat2('specgenParams', this.dispersion, /** @type {number} */ (this._frameSet));
    uniformBuffer.setTexture('specgenTable', this._texture);
  }

  /** @param {string} shaderType @param {ShaderLanguage} [language] */
  getCustomCode(shaderType, language = ShaderLanguage.GLSL) {
    return shaderType === 'fragment' ? customCode(language) : null;
  }
}

/** @param {any} material */
function isPbr(material) {
  return material?.getClassName?.() === 'PBRMaterial' && material.subSurface !== undefined;
}

/**
 * The plugin on `material`, if it has one.
 * @param {Material} material
 * @returns {SpecgenPlugin | undefined}
 */
export function specgenOf(material) {
  const plugin = material?.pluginManager?.getPlugin(NAME);
  return plugin instanceof SpecgenPlugin ? plugin : undefined;
}

/**
 * Render `material`'s dispersion (a PBRMaterial with subSurface refraction
 * and isDispersionEnabled) with `table`, the object `generate` returns or the
 * JSON `specgen -f json` prints. The spread follows glTF: d =
 * `options.dispersion` when given, else 20 / subSurface.dispersion (Babylon's
 * Abbe number, as its glTF loader sets it). Calling it again swaps the table;
 * where N, the number of sets and the tile are unchanged only the texture
 * changes (no new shader). Returns the plugin (also {@link specgenOf}).
 * @param {Material} material
 * @param {SpecgenTable} table
 * @param {SpecgenOptions} [options]
 * @returns {SpecgenPlugin}
 */
export function applySpecgen(material, table, options = {}) {
  if (!isPbr(material)) throw new TypeError('specgen-babylon: applySpecgen takes a PBRMaterial');
  checkShaders();
  const t = readTable(table);
  dispersionOption(options);
  const plugin = specgenOf(material) ?? new SpecgenPlugin(material);
  plugin._set(t, options);
  return plugin;
}

/**
 * Give every PBRMaterial created from now on (a glTF loader's too) the
 * table: `tableOrFn` is a table, or a function of the material returning a
 * table (or null to leave it stock). `options` as for applySpecgen. Returns a
 * function that stops it for materials created afterwards.
 * @param {SpecgenTable | ((material: Material) => SpecgenTable | null)} tableOrFn
 * @param {SpecgenOptions} [options]
 * @returns {() => void}
 */
export function registerSpecgen(tableOrFn, options = {}) {
  checkShaders();
  const pick = typeof tableOrFn === 'function' ? tableOrFn : () => tableOrFn;
  if (typeof tableOrFn !== 'function') readTable(tableOrFn);
  dispersionOption(options);
  RegisterMaterialPlugin(NAME, (material) => {
    // Called from Material's constructor, before PBRMaterial's own has made
    // subSurface: only the class is known yet (and the name).
    if (material.getClassName() !== 'PBRMaterial') return null;
    const table = pick(material);
    if (!table) return null;
    const plugin = new SpecgenPlugin(material);
    plugin._set(readTable(table), options);
    return plugin;
  });
  return () => UnregisterMaterialPlugin(NAME);
}
