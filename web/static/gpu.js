// @ts-check
// The playground's two renderers (webgpu.js, webgl2.js). Both compile the constants and helpers
// specgen emits (WGSL for WebGPU, GLSL ES 3.00 for WebGL2) into one fragment
// shader that, per pixel and per sample n, takes the IOR from the emitted
// helper, deflects the ray through the prism by that IOR, fetches the
// background where it lands and combines the N fetches with the emitted
// combination (the K_n, clamped at 0). Frames of a temporal sequence are
// accumulated into a float target, by default as an engine's TAA does: each
// pixel draws its own set, (frame + tile[y % H][x % W]) % M with the library's
// interleave tile, into a target of its own, and a resolve pass keeps an
// exponential history clipped toward each pixel's 3x3 neighbourhood in YCoCg
// (specgen::judge::taa's model, the picture wrapped at its edges); or, with
// `box`, as a running average of frames 0 .. M-1, the whole screen drawing
// one set per frame.
//
// This module holds what both share: the Renderer interface the page
// programs against, the limits, and small helpers; webgpu.js and webgl2.js
// implement it, shaders-wgsl.js and shaders-glsl.js hold the page's shaders.

/** A row-major 3 × 3 identity: the display matrix of linear sRGB. */
export const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/**
 * The texture size that holds `height` rows `rowWidth` wide, folded as the
 * library folds them into textures at most `maxWidth` wide.
 * @param {number} rowWidth
 * @param {number} height
 * @param {number} maxWidth
 * @returns {[number, number]}
 */
export function folded(rowWidth, height, maxWidth) {
  const w = Math.min(rowWidth, maxWidth);
  return [w, height * Math.ceil(rowWidth / w)];
}

/** @typedef {import('./types.js').LayoutLimits} LayoutLimits */

/**
 * The refraction a frame is drawn with: the medium's IOR and its dispersion
 * (glTF's `dispersion` when `gltf`, else the Abbe number).
 * @typedef {object} Optics
 * @property {number} ior
 * @property {number} dispersion
 * @property {boolean} gltf
 */

/**
 * How frames are accumulated: TAA (per-pixel sets of `sets`, the history's
 * weight `alpha`, its clip box `gamma`) or the running box average.
 * @typedef {object} Accumulation
 * @property {boolean} taa
 * @property {number} alpha
 * @property {number} gamma
 * @property {number} sets
 */

/**
 * The interleave tile: `width` × `height` offsets, one per texel.
 * @typedef {{ width: number, height: number, texels: Float32Array }} Tile
 */

/**
 * A scene's textures (`T`: each backend's texture) and sizes.
 * @template T
 * @typedef {object} SceneOf
 * @property {number} width
 * @property {number} height
 * @property {number} rowWidth
 * @property {T} background
 * @property {T} view
 * @property {T} tile
 * @property {[T, T]} targets the running picture, drawn into alternately
 * @property {T} current the frame being drawn, under TAA
 * @property {number} latest which of `targets` holds the picture
 * @property {Float32Array} [toSrgb] the display matrix, row-major
 */

/** @typedef {SceneOf<any>} Scene */

/**
 * What the page asks of a renderer; WebGpuRenderer and WebGl2Renderer
 * implement it, each on its own interface to the GPU.
 * @typedef {object} Renderer
 * @property {'webgpu' | 'webgl2'} name the backend, a key of Limits
 * @property {string} adapter the adapter's or renderer's own description
 * @property {boolean} software whether it rasterises on the CPU
 * @property {(constants: string, n: number, framed: boolean, gltf: boolean, data?: Uint8Array | null) => Promise<void>} program
 *   compile the emitted code (`constants`; the buffer form with `data`, the
 *   table's bytes) into the page's shader; throws ShaderError
 * @property {(rowWidth: number, height: number, background: Float32Array, width: number, view: Float32Array, tile: Tile) => Scene} scene
 *   make a scene: the background rows `rowWidth` wide, the view and the tile
 * @property {(scene: Scene | null) => void} destroy free a scene's textures
 * @property {(scene: Scene, optics: Optics, first: number, count: number, linear: boolean, how: Accumulation) => void} frames
 *   accumulate frames `first` .. `first + count - 1` of the sequence
 * @property {(scene: Scene, canvas: HTMLCanvasElement) => Promise<void> | void} show
 *   show the picture on `canvas`, sRGB-encoded
 * @property {() => Promise<void>} finish wait for the GPU's work
 * @property {(scene: Scene) => Promise<Float32Array>} read the picture, RGBA f32, rows from the top
 * @property {() => void} release drop the device on purpose
 * @property {() => void} lose lose the device as a driver reset would
 */

/** A shader that failed to compile, with the compiler's words. */
export class ShaderError extends Error {}

/**
 * What a software rasteriser takes, measured on SwiftShader, 512 × 512: a
 * frame costs about `secondsPerFrame` plus `secondsPerMatrix` for each
 * matrix of the table in constants, or `secondsPerBufferSample` for each
 * sample of a frame in the buffer form. A live render estimated past
 * `budgetSeconds` is refused before any work, and on WebGL2, which draws on
 * the page's own thread, so is a frame estimated past `frameSeconds`.
 * @typedef {object} SoftwareLimits
 * @property {number} secondsPerFrame
 * @property {number} secondsPerMatrix
 * @property {number} secondsPerBufferSample
 * @property {number} budgetSeconds
 * @property {number} [frameSeconds]
 */

/**
 * What one backend's shader compiler takes: the table's N × frames matrices
 * are one constant array, and past `matrices` the compile fails, so past it
 * the page compiles the buffer form (specgen::emit::buffer's, as `--layout
 * buffer` writes it) instead.
 * @typedef {object} BackendLimits
 * @property {string} compiler
 * @property {number} matrices
 * @property {SoftwareLimits} software
 */

/** @typedef {{ webgpu: BackendLimits, webgl2: BackendLimits }} Limits */

/**
 * Each backend's limits, with the compilers' from the library
 * (`Playground.layoutLimits()`, measured in Chromium 156; see
 * docs/playground.md, "Limits").
 * @param {LayoutLimits} layout
 * @returns {Limits}
 */
export function limitsOf(layout) {
  const software = { secondsPerFrame: 0.2, secondsPerMatrix: 0.0026, secondsPerBufferSample: 0.025, budgetSeconds: 20 };
  return {
    webgpu: {
      compiler: "Chromium's WebGPU shader compiler (Tint: 65536 bytes per array, 48 per mat3x3<f32>)",
      matrices: layout.constantMatrices.webgpu,
      software,
    },
    webgl2: {
      compiler: "Chromium's WebGL2 shader compiler (ANGLE: 65536 bytes per array, 36 per mat3)",
      matrices: layout.constantMatrices.webgl2,
      software: { ...software, frameSeconds: 2 },
    },
  };
}

/**
 * Whether an adapter or renderer string names a CPU rasteriser.
 * @param {string | null | undefined} text
 */
export function isSoftware(text) {
  return /swiftshader|llvmpipe|softpipe|software|basic render driver|warp/i.test(text ?? '');
}
