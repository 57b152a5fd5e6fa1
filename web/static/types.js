// @ts-check
// The shapes the playground's modules pass each other, as JSDoc types (the
// module exports nothing at run time). The library's objects are JSON from
// the WebAssembly (web/src/lib.rs), camelCase as the exports are.

/**
 * What the library read from an address: `Playground.update()`'s JSON.
 * @typedef {object} Summary
 * @property {boolean} ok
 * @property {string | null} error the line the command line prints after `specgen: `
 * @property {string[]} ignored keys that are neither a flag nor the page's
 * @property {string[]} inactive keys of the settings the method does not read
 * @property {string} command
 * @property {string} format
 * @property {number} samples
 * @property {number} frames
 * @property {string} cmf
 * @property {string | null} material
 * @property {number} ior
 * @property {number} abbe
 * @property {number | null} gltfDispersion
 * @property {number} spreadPx
 * @property {string} medium
 * @property {string} background
 * @property {'auto' | 'webgpu' | 'webgl2'} backend
 * @property {boolean} verify
 * @property {number} size
 * @property {number} benchSize
 * @property {string} caption
 * @property {number} matrices N × frames
 * @property {boolean} data whether the code panel shows the buffer form
 * @property {'taa' | 'box'} accumulate
 * @property {number} alpha
 * @property {number} gamma
 * @property {number} drawnFrames
 * @property {number} tileWidth
 * @property {number} tileHeight
 */

/**
 * One control of the page: an entry of `Playground.flags()`.
 * @typedef {object} Control
 * @property {string} key
 * @property {string | null} flag
 * @property {string} label
 * @property {'int' | 'number' | 'choice' | 'switch' | 'text'} kind
 * @property {string[]} [choices]
 * @property {string | null} default
 * @property {string} help
 * @property {string} doc
 * @property {string} group
 */

/**
 * The CPU render's scores: `Playground.renderCpu()`'s JSON.
 * @typedef {object} Stats
 * @property {number} mean
 * @property {number} p99
 * @property {number} max
 * @property {number} scale
 * @property {number | null} firstFrameMean
 */

/**
 * The library's numbers the renderers share: `Playground.layoutLimits()`.
 * @typedef {object} LayoutLimits
 * @property {{ webgpu: number, webgl2: number }} constantMatrices
 * @property {number} texelsPerRow
 * @property {number} maxTextureWidth
 */

/**
 * How far the GPU is from the CPU model.
 * @typedef {object} Agreement
 * @property {number} max_abs_diff
 * @property {number} pixels_over
 * @property {number} pixels
 * @property {number} [frame_max_abs_diff]
 * @property {number} [frames]
 */

export {};
