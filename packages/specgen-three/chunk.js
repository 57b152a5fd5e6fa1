// @ts-check
// The text of specgen's dispersion for three.js's WebGL transmission code:
// where it goes in `getIBLVolumeRefraction` (chunk transmission_pars_fragment,
// three.js r164 to r187; model-viewer 4.4.0's r183 has the same branch) and
// what replaces the stock three-sample branch. It knows nothing of three.js's
// objects, so that it patches whichever copy of three.js compiles the shader.
//
// With a table, the material takes N samples, at
// ior_n = ior + (ior - 1) * (dispersion / 20) * offset_n, each fetched and
// attenuated as three.js fetches and attenuates its three, and combines them
// as max(sum_n K_n s_n, 0).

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

// The table is read through specgenTexel(x, y), which the caller declares
// (a float texture, or constants): row m holds set m, sample n in texels
// 3n..3n+2 (K_n's rows in rgb, offset_n in the first texel's alpha); with an
// interleave tile, row M holds the tile's offsets in red, row-major from
// gl_FragCoord's origin (bottom left).
const SET = `
	uniform int specgenFrame;
	int specgenSet() {
		#if SPECGEN_M == 1
			return 0;
		#elif SPECGEN_TILE_WIDTH > 0
			ivec2 p = ivec2( gl_FragCoord.xy );
			int i = ( p.y % SPECGEN_TILE_HEIGHT ) * SPECGEN_TILE_WIDTH + p.x % SPECGEN_TILE_WIDTH;
			int offset = int( specgenTexel( i, SPECGEN_M ).r );
			return ( specgenFrame + offset ) % SPECGEN_M;
		#else
			return specgenFrame % SPECGEN_M;
		#endif
	}
`;

const BRANCH = `#ifdef USE_DISPERSION
			int specgenRow = specgenSet();
			vec3 specgenColor = vec3( 0.0 );
			transmittance = vec3( 0.0 );
			transmittedLight = vec4( 0.0 );
			for ( int i = 0; i < SPECGEN_N; i ++ ) {
				vec4 k0 = specgenTexel( 3 * i, specgenRow );
				vec4 k1 = specgenTexel( 3 * i + 1, specgenRow );
				vec4 k2 = specgenTexel( 3 * i + 2, specgenRow );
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

/**
 * `text` without comments, its whitespace runs one space: what the anchors match.
 * @param {string} text
 */
export function collapse(text) {
  return text.replace(/\/\/[^\n]*/g, '').replace(/\s+/g, ' ').trim();
}

/**
 * `text` (the transmission chunk, or a whole fragment shader that holds it)
 * with the N-sample dispersion, `storage` (GLSL declaring
 * `vec4 specgenTexel( int x, int y )`) declared before the function:
 * `{ text }`, or `{ why }` when the text is not three.js's.
 * @param {string} text
 * @param {string} storage
 * @returns {{ text: string, why?: undefined } | { why: string, text?: undefined }}
 */
export function patchRefraction(text, storage) {
  if (typeof text !== 'string') return { why: 'has no transmission_pars_fragment chunk' };
  const fn = text.indexOf(FUNCTION);
  const start = text.indexOf('#ifdef USE_DISPERSION', fn);
  const end = text.indexOf('#else', start);
  if (fn < 0 || start < 0 || end < 0 || collapse(text.slice(start, end + 5)) !== STOCK_BRANCH) {
    return { why: 'has another dispersion branch in getIBLVolumeRefraction' };
  }
  const colour = text.indexOf(STOCK_COLOUR, end);
  if (colour < 0 || text.indexOf(STOCK_COLOUR, colour + 1) >= 0) {
    return { why: 'combines the transmitted light differently' };
  }
  const declarations = `\n#ifdef USE_DISPERSION\n${storage}${SET}#endif\n`;
  return {
    text:
      text.slice(0, fn) +
      declarations +
      text.slice(fn, start) +
      BRANCH +
      text.slice(end + 5, colour) +
      COLOUR +
      text.slice(colour + STOCK_COLOUR.length),
  };
}
