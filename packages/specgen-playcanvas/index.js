// @ts-check
// specgen-playcanvas: renders a PlayCanvas StandardMaterial's dispersion
// with a specgen table. PlayCanvas takes three refraction samples in its
// refractionDynamicPS chunk, one kept per channel; with a table the material
// takes N, at ior_n = ior + (ior - 1) * (dispersion / 20) * offset_n with
// dispersion the glTF value (material.dispersion, which PlayCanvas's glTF
// parser copies from KHR_materials_dispersion), each fetched as PlayCanvas
// fetches its three, and combines them as max(sum_n K_n s_n, 0).
//
// PlayCanvas's material.refractionIndex is 1 / ior (the ratio refract()
// takes; its glTF parser stores 1 / KHR_materials_ior.ior there), so the
// chunk's own `refractionIndex` argument is inverted before the spread is
// applied and each sample's IOR inverted back for refract().
import {
  ADDRESS_CLAMP_TO_EDGE,
  FILTER_NEAREST,
  PIXELFORMAT_RGBA32F,
  SHADERLANGUAGE_GLSL,
  SHADERLANGUAGE_WGSL,
  ShaderChunks,
  StandardMaterial,
  Texture,
  version,
} from 'playcanvas';

/** The PlayCanvas releases whose refraction chunk this module patches. */
/**
 * A table: the object `generate` returns or `specgen -f json` prints (the
 * same shape as specgen-three's and specgen-babylon's SpecgenTable).
 * @typedef {object} SpecgenTable
 * @property {Array<{ offset: number, matrix: number[][] }>} [samples]
 * @property {Array<{ samples: Array<{ offset: number, matrix: number[][] }> }>} [frames]
 * @property {{ width: number, height: number, offsets: number[] | number[][] }} [interleave]
 *   per-pixel choice of set: set = (frame + offsets[y mod height][x mod width]) mod M
 */

/**
 * A table's shape, checked ({@link readTable}).
 * @typedef {{ n: number, sets: Array<{ samples: Array<{ offset: number, matrix: number[][] }> }>, tile: { width: number, height: number, offsets: number[] } | null }} TableShape
 */

export const SUPPORTED_PLAYCANVAS = '2.x (tested: 2.24.3)';

const CHUNK = 'refractionDynamicPS';

// Short anchors in the stock chunk, whitespace-tolerant. What each one
// guarantees about the code the replacement is written against:
const ANCHORS = {
  glsl: {
    // the function that adds the refracted light, and where the helpers go;
    function: /void\s+addRefraction\s*\(/,
    // `refraction`, the centre sample, fetched by evalRefractionColor from
    // `refractionVector` (offset by `scale`, the thickness times the model's scale);
    centre: /vec3\s+refraction\s*=\s*evalRefractionColor\s*\(\s*refractionVector\s*,\s*gloss\s*,\s*refractionIndex\s*\)\s*;/,
    scale: /vec3\s+scale\s*=\s*thickness\s*\*\s*vModelScale\s*;/,
  },
  wgsl: {
    function: /fn\s+addRefraction\s*\(/,
    centre: /var\s+refraction(\s*:\s*vec3f)?\s*=\s*evalRefractionColor\s*\(\s*refractionVector\s*,\s*gloss\s*,\s*refractionIndex\s*\)\s*;/,
    scale: /let\s+scale(\s*:\s*vec3f)?\s*=\s*thickness\s*\*\s*vModelScale\s*;/,
  },
  // The dispersion block (the first #endif after its #ifdef: it nests none),
  // which spreads 1 / ior by (1 / refractionIndex - 1) * 0.025 * dispersion,
  // red below and blue above: what docs/engines.md describes as stock.
  block: /#ifdef\s+LIT_DISPERSION\b[\s\S]*?#endif/,
  spread: /halfSpread(\s*:\s*f32)?\s*=\s*\(\s*1\.0\s*\/\s*refractionIndex\s*-\s*1\.0\s*\)\s*\*\s*0\.025\s*\*\s*dispersion\s*;/,
  red: /refractionIndexR(\s*:\s*f32)?\s*=\s*refractionIndex\s*-\s*halfSpread\s*;/,
  blue: /refractionIndexB(\s*:\s*f32)?\s*=\s*refractionIndex\s*\+\s*halfSpread\s*;/,
  // and the result is mixed in as refraction * transmittance.
  combine: /refraction\s*\*\s*transmittance\s*\*\s*fresnel/,
};

/** @param {string} why */
function unsupported(why) {
  return new Error(
    `specgen-playcanvas expects PlayCanvas ${SUPPORTED_PLAYCANVAS}: this PlayCanvas (${version}) ${why}, so its dispersion cannot be patched`,
  );
}

// The table's texture: row m holds set m, sample n in texels 3n..3n+2 (K_n's
// rows in rgb, offset_n in the first texel's alpha); with an interleave tile,
// row M holds the tile's offsets in red, row-major from the fragment
// position's origin (bottom left in WebGL2, top left in WebGPU).
/** @param {TableShape} t */
function helpersGlsl({ n, sets, tile }) {
  const m = sets.length;
  let set;
  if (m === 1) set = 'return 0;';
  else if (tile) {
    set = `ivec2 p = ivec2(gl_FragCoord.xy);
		int i = (p.y % ${tile.height}) * ${tile.width} + p.x % ${tile.width};
		int offset = int(texelFetch(specgenTable, ivec2(i, ${m}), 0).r);
		return (specgenFrame + offset) % ${m};`;
  } else set = `return specgenFrame % ${m};`;
  return `
#ifdef LIT_DISPERSION
	uniform highp sampler2D specgenTable;
	uniform int specgenFrame;
	int specgenSet() {
		${set}
	}
	// The N samples of set specgenSet() summed through K_n: ior_n from the
	// glTF spread around ior = 1 / refractionIndex, each fetched at the
	// ratio 1 / ior_n as PlayCanvas fetches its own.
	vec3 specgenRefraction(vec3 viewDir, vec3 worldNormal, vec3 scale, float gloss, float refractionIndex, float dispersion) {
		int row = specgenSet();
		float ior = 1.0 / refractionIndex;
		vec3 sum = vec3(0.0);
		for (int i = 0; i < ${n}; i++) {
			vec4 k0 = texelFetch(specgenTable, ivec2(3 * i, row), 0);
			vec4 k1 = texelFetch(specgenTable, ivec2(3 * i + 1, row), 0);
			vec4 k2 = texelFetch(specgenTable, ivec2(3 * i + 2, row), 0);
			float sampleRatio = 1.0 / (ior + (ior - 1.0) * (dispersion / 20.0) * k0.w);
			vec3 sampleVector = normalize(refract(-viewDir, worldNormal, sampleRatio)) * scale;
			// Columns are K's rows, so (s * kRows) is K s.
			sum += evalRefractionColor(sampleVector, gloss, sampleRatio) * mat3(k0.xyz, k1.xyz, k2.xyz);
		}
		return max(sum, vec3(0.0));
	}
#endif
`;
}

/** @param {TableShape} t */
function helpersWgsl({ n, sets, tile }) {
  const m = sets.length;
  let set;
  if (m === 1) set = 'return 0;';
  else if (tile) {
    set = `let p = vec2i(pcPosition.xy);
		let i = (p.y % ${tile.height}) * ${tile.width} + p.x % ${tile.width};
		let offset = i32(textureLoad(specgenTable, vec2i(i, ${m}), 0).r);
		return (uniform.specgenFrame + offset) % ${m};`;
  } else set = `return uniform.specgenFrame % ${m};`;
  return `
#ifdef LIT_DISPERSION
	var specgenTable: texture_2d<uff>;
	uniform specgenFrame: i32;
	fn specgenSet() -> i32 {
		${set}
	}
	fn specgenRefraction(viewDir: vec3f, worldNormal: vec3f, scale: vec3f, gloss: f32, refractionIndex: f32, dispersion: f32) -> vec3f {
		let row = specgenSet();
		let ior = 1.0 / refractionIndex;
		var sum = vec3f(0.0);
		for (var i: i32 = 0; i < ${n}; i++) {
			let k0 = textureLoad(specgenTable, vec2i(3 * i, row), 0);
			let k1 = textureLoad(specgenTable, vec2i(3 * i + 1, row), 0);
			let k2 = textureLoad(specgenTable, vec2i(3 * i + 2, row), 0);
			let sampleRatio = 1.0 / (ior + (ior - 1.0) * (dispersion / 20.0) * k0.w);
			let sampleVector = normalize(refract(-viewDir, worldNormal, sampleRatio)) * scale;
			sum += evalRefractionColor(sampleVector, gloss, sampleRatio) * mat3x3f(k0.xyz, k1.xyz, k2.xyz);
		}
		return max(sum, vec3f(0.0));
	}
#endif
`;
}

// The refracted light is the table's sum; `refractionVector` stays the centre
// sample's, so an attenuation distance uses the centre path (stock leaves the
// blue sample's there).
const BLOCK = `#ifdef LIT_DISPERSION
		refraction = specgenRefraction(viewDir, worldNormal, scale, gloss, refractionIndex, dispersion);
	#endif`;

/**
 * PlayCanvas's refractionDynamicPS `stock` text (`language`: 'glsl' or
 * 'wgsl') with the N-sample dispersion for the table shape `t` (what
 * {@link readTable} returns). Throws an Error naming the supported versions
 * when an anchor is missing.
 * @param {string} stock
 * @param {string} language
 * @param {TableShape} t
 * @returns {string}
 */
export function patchChunk(stock, language, t) {
  const own = language === 'glsl' || language === 'wgsl' ? ANCHORS[language] : undefined;
  if (own === undefined) throw new TypeError(`specgen-playcanvas: a chunk's language is 'glsl' or 'wgsl', not '${language}'`);
  const name = language.toUpperCase();
  if (typeof stock !== 'string') throw unsupported(`has no ${CHUNK} chunk (${name})`);
  const fn = stock.search(own.function);
  if (fn < 0) throw unsupported(`has no addRefraction function in ${CHUNK} (${name})`);
  const body = stock.slice(fn);
  for (const anchor of /** @type {const} */ (['centre', 'scale'])) {
    if (!own[anchor].test(body)) throw unsupported(`fetches the refraction differently in ${CHUNK} (${name})`);
  }
  const block = body.match(ANCHORS.block);
  if (block === null) throw unsupported(`has no LIT_DISPERSION block in addRefraction (${name})`);
  for (const anchor of /** @type {const} */ (['spread', 'red', 'blue'])) {
    if (!ANCHORS[anchor].test(block[0])) throw unsupported(`spreads its dispersion differently in ${CHUNK} (${name})`);
  }
  const at = /** @type {number} */ (block.index);
  if (!ANCHORS.combine.test(body.slice(at + block[0].length))) {
    throw unsupported(`combines the refracted light differently in ${CHUNK} (${name})`);
  }
  const helpers = language === 'glsl' ? helpersGlsl(t) : helpersWgsl(t);
  const start = fn + at;
  return stock.slice(0, fn) + helpers + stock.slice(fn, start) + BLOCK + stock.slice(start + block[0].length);
}

/**
 * @param {SpecgenTable['interleave'] | null} interleave
 * @param {number} sets
 * @returns {TableShape['tile']}
 */
function tile(interleave, sets) {
  if (interleave === undefined || interleave === null || sets === 1) return null;
  const { width, height } = interleave;
  const offsets = (interleave.offsets ?? []).flat();
  const size = Number.isInteger(width) && Number.isInteger(height) && width > 0 && height > 0;
  if (!size || offsets.length !== width * height || !offsets.every(Number.isInteger)) {
    throw new TypeError('specgen-playcanvas: the table\'s "interleave" needs integer width, height and width x height integer offsets');
  }
  if (!offsets.every((o) => o >= 0 && o < sets)) {
    throw new TypeError(`specgen-playcanvas: the table's "interleave" offsets must lie in 0..${sets - 1}, one per set of its ${sets} frames`);
  }
  return { width, height, offsets };
}

/**
 * The sets of a table object (`generate` or `specgen -f json`), checked:
 * `{ n, sets, tile }`. Throws a TypeError naming what is wrong.
 * @param {SpecgenTable} table
 * @returns {TableShape}
 */
export function readTable(table) {
  /** @type {TableShape['sets']} */
  const sets = Array.isArray(table?.frames) ? table.frames : [/** @type {TableShape['sets'][0]} */ (table)];
  const n = sets[0]?.samples?.length;
  if (n === undefined || !Number.isInteger(n) || n < 1) {
    throw new TypeError('specgen-playcanvas: a table is the object specgen -f json prints (samples, or frames of samples)');
  }
  for (const set of sets) {
    if (set?.samples?.length !== n) {
      throw new TypeError(`specgen-playcanvas: every set of the table needs ${n} samples`);
    }
    for (const s of set.samples) {
      if (!(s?.matrix?.length === 3 && s.matrix.every((row) => row?.length === 3 && row.every(Number.isFinite)))) {
        throw new TypeError('specgen-playcanvas: every sample of the table needs a 3x3 matrix of finite numbers');
      }
      if (!Number.isFinite(s.offset)) {
        throw new TypeError('specgen-playcanvas: every sample of the table needs a finite offset');
      }
    }
  }
  return { n, sets, tile: tile(table.interleave, sets.length) };
}

/** @param {TableShape} t */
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

const shape = (/** @type {TableShape} */ t) => `${t.n}/${t.sets.length}/${t.tile ? `${t.tile.width}x${t.tile.height}` : '-'}`;

/**
 * @param {import('playcanvas').GraphicsDevice} device
 * @param {{ width: number, height: number, data: Float32Array }} laidOut
 */
function texture(device, { width, height, data }) {
  return new Texture(device, {
    name: 'specgenTable',
    width,
    height,
    format: PIXELFORMAT_RGBA32F,
    mipmaps: false,
    minFilter: FILTER_NEAREST,
    magFilter: FILTER_NEAREST,
    addressU: ADDRESS_CLAMP_TO_EDGE,
    addressV: ADDRESS_CLAMP_TO_EDGE,
    levels: [data],
  });
}

/** @param {import('playcanvas').GraphicsDevice} device */
function stockChunks(device) {
  if (Number.parseInt(String(version), 10) !== 2) throw unsupported('is not a 2.x release');
  return {
    glsl: ShaderChunks.get(device, SHADERLANGUAGE_GLSL).get(CHUNK),
    wgsl: ShaderChunks.get(device, SHADERLANGUAGE_WGSL).get(CHUNK),
  };
}

/** @type {WeakMap<StandardMaterial, Controller>} */
const controllers = new WeakMap();

/**
 * The controller applySpecgen gave `material`, if any.
 * @param {StandardMaterial} material
 */
export function specgenOf(material) {
  return controllers.get(material);
}

/**
 * Render `material`'s dispersion (a StandardMaterial with dispersion > 0 and
 * dynamic refraction) with `table` (the object `generate` returns, or the
 * JSON `specgen -f json` prints), on `device` (the app's graphicsDevice).
 * Calling it again swaps the table; where N, the number of sets and the
 * interleave tile's size are unchanged, only the texture changes (no new
 * shader). Returns the material's controller (also {@link specgenOf}).
 * @param {StandardMaterial} material
 * @param {SpecgenTable} table
 * @param {import('playcanvas').GraphicsDevice} device checked at run time
 *   to be one (its createTextureImpl is not in PlayCanvas's types)
 */
export function applySpecgen(material, table, device) {
  if (!(material instanceof StandardMaterial)) {
    throw new TypeError('specgen-playcanvas: applySpecgen takes a StandardMaterial');
  }
  if (typeof /** @type {any} */ (device)?.createTextureImpl !== 'function') {
    throw new TypeError("specgen-playcanvas: applySpecgen's third argument is the GraphicsDevice (app.graphicsDevice)");
  }
  const stock = stockChunks(device);
  const t = readTable(table);
  const chunks = { glsl: patchChunk(stock.glsl, 'glsl', t), wgsl: patchChunk(stock.wgsl, 'wgsl', t) };
  const state = controllers.get(material);
  if (state !== undefined) {
    state.swap(t, chunks);
    return state;
  }
  const controller = new Controller(material, device, t, chunks);
  controllers.set(material, controller);
  return controller;
}

/** @typedef {{ glsl: string, wgsl: string }} Chunks */

class Controller {
  /**
   * @param {StandardMaterial} material
   * @param {import('playcanvas').GraphicsDevice} device
   * @param {TableShape} t
   * @param {Chunks} chunks
   */
  constructor(material, device, t, chunks) {
    this.material = material;
    this.device = device;
    this.frame = 0;
    this.previous = {
      glsl: material.getShaderChunks(SHADERLANGUAGE_GLSL).get(CHUNK),
      wgsl: material.getShaderChunks(SHADERLANGUAGE_WGSL).get(CHUNK),
    };
    this.install(t, chunks);
  }

  /** @param {TableShape} t @param {Chunks} chunks */
  install(t, chunks) {
    this.shape = shape(t);
    this.sets = t.sets.length;
    this.table = texture(this.device, layout(t));
    // Both languages: a material with only GLSL chunks is compiled from GLSL on WebGPU too.
    this.material.getShaderChunks(SHADERLANGUAGE_GLSL).set(CHUNK, chunks.glsl);
    this.material.getShaderChunks(SHADERLANGUAGE_WGSL).set(CHUNK, chunks.wgsl);
    this.material.setParameter('specgenTable', this.table);
    this.setFrame(this.frame);
    this.material.clearVariants();
    this.material.update();
  }

  /** @param {TableShape} t @param {Chunks} chunks */
  swap(t, chunks) {
    const next = layout(t);
    // install() has run: the constructor calls it.
    const table = /** @type {Texture} */ (this.table);
    if (shape(t) === this.shape) {
      const texels = table.lock();
      texels.set(next.data);
      table.unlock();
      this.setFrame(this.frame);
    } else {
      table.destroy();
      this.install(t, chunks);
    }
  }

  /**
   * The frame counter the app advances; the set is chosen from it per pixel.
   * @param {number} frame
   */
  setFrame(frame) {
    this.frame = frame;
    const sets = /** @type {number} */ (this.sets);
    this.material.setParameter('specgenFrame', ((Math.trunc(frame) % sets) + sets) % sets);
  }

  /** Back to PlayCanvas's own dispersion. */
  dispose() {
    const m = this.material;
    for (const [language, lang] of /** @type {const} */ ([['glsl', SHADERLANGUAGE_GLSL], ['wgsl', SHADERLANGUAGE_WGSL]])) {
      const map = m.getShaderChunks(lang);
      if (this.previous[language] === undefined) map.delete(CHUNK);
      else map.set(CHUNK, this.previous[language]);
    }
    m.deleteParameter('specgenTable');
    m.deleteParameter('specgenFrame');
    /** @type {Texture} */ (this.table).destroy();
    controllers.delete(m);
    m.clearVariants();
    m.update();
  }
}
