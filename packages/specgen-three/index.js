// specgen-three: renders a three.js MeshPhysicalMaterial's dispersion with a
// specgen table. three.js takes three samples, one IOR per channel; with a
// table the material takes N, at ior_n = ior + (ior - 1) * (dispersion / 20) * offset_n,
// each fetched and attenuated as three.js fetches and attenuates its three,
// and combines them as max(sum_n K_n s_n, 0).
import { DataTexture, FloatType, NearestFilter, REVISION, RGBAFormat, ShaderChunk } from 'three';
import { layoutTable, readTable, tableShape } from './table.js';

/** The three.js releases whose transmission chunk this module patches. */
export const SUPPORTED_THREE = 'r164 to r187 (tested: 0.164.0 and 0.187.0)';

// Whitespace-collapsed, the dispersion branch of getIBLVolumeRefraction in
// three.js r164 to r187 (src/renderers/shaders/ShaderChunk/transmission_pars_fragment.glsl.js).
const STOCK_BRANCH = collapse(`#ifdef USE_DISPERSION
  float halfSpread = ( ior - 1.0 ) * 0.025 * dispersion;
  vec3 iors = vec3( ior - halfSpread, ior, ior + halfSpread );
  for ( int i = 0; i < 3; i ++ ) {
    vec3 transmissionRay = getVolumeTransmissionRay( n, v, thickness, iors[ i ], modelMatrix );
    vec3 refractedRayExit = position + transmissionRay;
    // Project refracted vector on the framebuffer, while mapping to normalized device coordinates.
    vec4 ndcPos = projMatrix * viewMatrix * vec4( refractedRayExit, 1.0 );
    vec2 refractionCoords = ndcPos.xy / ndcPos.w;
    refractionCoords += 1.0;
    refractionCoords /= 2.0;
    // Sample framebuffer to get pixel the refracted ray hits.
    vec4 transmissionSample = getTransmissionSample( refractionCoords, roughness, iors[ i ] );
    transmittedLight[ i ] = transmissionSample[ i ];
    transmittedLight.a += transmissionSample.a;
    transmittance[ i ] = diffuseColor[ i ] * volumeAttenuation( length( transmissionRay ), attenuationColor, attenuationDistance )[ i ];
  }
  transmittedLight.a /= 3.0;
#else`);

const STOCK_COLOUR = 'vec3 attenuatedColor = transmittance * transmittedLight.rgb;';
const FUNCTION = 'vec4 getIBLVolumeRefraction(';

// The table: row m holds set m, sample n in texels 3n..3n+2 (K_n's rows in
// rgb, offset_n in the first texel's alpha); with an interleave tile, row M
// holds the tile's offsets in red, row-major from gl_FragCoord's origin
// (bottom left).
const DECLARATIONS = `
#ifdef USE_DISPERSION
	uniform highp sampler2D specgenTable;
	uniform int specgenFrame;
	int specgenSet() {
		#if SPECGEN_M == 1
			return 0;
		#elif SPECGEN_TILE_WIDTH > 0
			ivec2 p = ivec2( gl_FragCoord.xy );
			int i = ( p.y % SPECGEN_TILE_HEIGHT ) * SPECGEN_TILE_WIDTH + p.x % SPECGEN_TILE_WIDTH;
			int offset = int( texelFetch( specgenTable, ivec2( i, SPECGEN_M ), 0 ).r );
			return ( specgenFrame + offset ) % SPECGEN_M;
		#else
			return specgenFrame % SPECGEN_M;
		#endif
	}
#endif
`;

const BRANCH = `#ifdef USE_DISPERSION
			int specgenRow = specgenSet();
			vec3 specgenColor = vec3( 0.0 );
			transmittance = vec3( 0.0 );
			transmittedLight = vec4( 0.0 );
			for ( int i = 0; i < SPECGEN_N; i ++ ) {
				vec4 k0 = texelFetch( specgenTable, ivec2( 3 * i, specgenRow ), 0 );
				vec4 k1 = texelFetch( specgenTable, ivec2( 3 * i + 1, specgenRow ), 0 );
				vec4 k2 = texelFetch( specgenTable, ivec2( 3 * i + 2, specgenRow ), 0 );
				// Columns are K's rows, so (s * kRows) is K s.
				mat3 kRows = mat3( k0.xyz, k1.xyz, k2.xyz );
				float sampleIor = ior + ( ior - 1.0 ) * ( dispersion / 20.0 ) * k0.w;
				vec3 transmissionRay = getVolumeTransmissionRay( n, v, thickness, sampleIor, modelMatrix );
				vec3 refractedRayExit = position + transmissionRay;
				vec4 ndcPos = projMatrix * viewMatrix * vec4( refractedRayExit, 1.0 );
				vec2 refractionCoords = ndcPos.xy / ndcPos.w;
				refractionCoords += 1.0;
				refractionCoords /= 2.0;
				vec4 transmissionSample = getTransmissionSample( refractionCoords, roughness, sampleIor );
				vec3 sampleTransmittance = diffuseColor * volumeAttenuation( length( transmissionRay ), attenuationColor, attenuationDistance );
				specgenColor += ( sampleTransmittance * transmissionSample.rgb ) * kRows;
				// What the opacity below reads: for a per-channel table, three.js's own transmittance.
				transmittance += sampleTransmittance * kRows;
				transmittedLight.a += transmissionSample.a;
			}
			specgenColor = max( specgenColor, 0.0 );
			transmittance = max( transmittance, 0.0 );
			transmittedLight.rgb = specgenColor;
			transmittedLight.a /= float( SPECGEN_N );
		#else`;

const COLOUR = `#ifdef USE_DISPERSION
			vec3 attenuatedColor = specgenColor;
		#else
			${STOCK_COLOUR}
		#endif`;

function collapse(text) {
  return text.replace(/\/\/[^\n]*/g, '').replace(/\s+/g, ' ').trim();
}

function unsupported(why) {
  return new Error(
    `specgen-three expects three.js ${SUPPORTED_THREE}: this three.js (r${REVISION}) ${why}, so its dispersion cannot be patched`,
  );
}

let patched;
// Not in userData, which material.clone() copies through JSON.
const controllers = new WeakMap();

/** The controller applySpecgen gave `material`, if any. */
export function specgenOf(material) {
  return controllers.get(material);
}

/** three.js's transmission_pars_fragment with the N-sample dispersion. */
export function patchedChunk() {
  if (patched !== undefined) return patched;
  const chunk = ShaderChunk.transmission_pars_fragment;
  if (typeof chunk !== 'string') throw unsupported('has no transmission_pars_fragment chunk');
  const fn = chunk.indexOf(FUNCTION);
  const start = chunk.indexOf('#ifdef USE_DISPERSION', fn);
  const end = chunk.indexOf('#else', start);
  if (fn < 0 || start < 0 || end < 0 || collapse(chunk.slice(start, end + 5)) !== STOCK_BRANCH) {
    throw unsupported("has another dispersion branch in getIBLVolumeRefraction");
  }
  const colour = chunk.indexOf(STOCK_COLOUR, end);
  if (colour < 0 || chunk.indexOf(STOCK_COLOUR, colour + 1) >= 0) {
    throw unsupported('combines the transmitted light differently');
  }
  patched =
    chunk.slice(0, fn) +
    DECLARATIONS +
    chunk.slice(fn, start) +
    BRANCH +
    chunk.slice(end + 5, colour) +
    COLOUR +
    chunk.slice(colour + STOCK_COLOUR.length);
  return patched;
}

function defines(t) {
  const shape = tableShape(t);
  return {
    SPECGEN_N: shape.n,
    SPECGEN_M: shape.sets,
    SPECGEN_TILE_WIDTH: shape.tileWidth,
    SPECGEN_TILE_HEIGHT: shape.tileHeight,
  };
}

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
    material.onBeforeCompile = function (shader, renderer) {
      previous.call(this, shader, renderer);
      Object.assign(shader.uniforms, uniforms);
      shader.fragmentShader = shader.fragmentShader.replace('#include <transmission_pars_fragment>', chunk);
    };
    material.needsUpdate = true;
  }

  swap(t, wanted) {
    const same = Object.keys(wanted).every((k) => wanted[k] === this.defines[k]);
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

  /** The frame counter the app advances; the set is chosen from it per pixel. */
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
