// specgen/judge: the helpers that judge a render made elsewhere as `specgen eval` does.

/** Linear sRGB of the measured patches `specgen eval` judges with: r, g, b per patch. */
export function patches(): Float32Array;

/**
 * Per-pixel CIEDE2000 between two images of linear sRGB RGBA pixels (alpha
 * ignored), as `specgen eval` judges. Throws an Error when the two are not
 * RGBA images of one size.
 */
export function deltaE2000(truth: Float32Array, approx: Float32Array): Float32Array;
