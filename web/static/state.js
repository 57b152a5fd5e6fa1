// @ts-check
// The page's one mutable state, made once by app.js and passed to every
// function that reads or changes it, and the #status contract it publishes
// (docs/playground.md).

import { $ } from './dom.js';

/** @typedef {import('./types.js').Control} Control */
/** @typedef {import('./types.js').Agreement} Agreement */
/** @typedef {import('./gpu.js').Renderer} Renderer */
/** @typedef {import('./gpu.js').Limits} Limits */
/** @typedef {import('./gpu.js').Scene} Scene */
/** @typedef {import('./specgen_web.js').Playground} Playground */

/**
 * What #status says (see docs/playground.md); its keys are the page's
 * published contract, which tests and tools read.
 * @typedef {object} Status
 * @property {boolean} ready
 * @property {string | null} backend
 * @property {string | null} error
 * @property {string | null} gpu
 * @property {'buffer' | 'constants' | null} layout
 * @property {string | null} accumulate
 * @property {number | null} frames_drawn
 * @property {number | null} mean_delta_e
 * @property {number | null} gpu_cpu_max_abs_diff
 * @property {Agreement | null} taa_history
 * @property {number} renders
 */

/**
 * @typedef {object} PageState
 * @property {Playground} playground the library's state
 * @property {Control[]} controls `Playground.flags()`
 * @property {Limits} limits what each backend's compiler takes (tests raise them)
 * @property {import('./types.js').LayoutLimits} layout the library's texture layout
 * @property {Renderer | null} renderer
 * @property {string | null} rendererFor the backend setting the renderer was made for
 * @property {string | null} noGpu why there is no renderer
 * @property {Scene | null} liveScene
 * @property {number} generation the change being drawn; a newer one supersedes older work
 * @property {boolean} cancelRequested
 * @property {boolean} recovering a lost GPU is being set up again
 * @property {Status} status
 */

/**
 * The state before the first address is read.
 * @param {Playground} playground
 * @param {Control[]} controls
 * @param {Limits} limits
 * @param {import('./types.js').LayoutLimits} layout
 * @returns {PageState}
 */
export function createState(playground, controls, limits, layout) {
  return {
    playground,
    controls,
    limits,
    layout,
    renderer: null,
    rendererFor: null,
    noGpu: null,
    liveScene: null,
    generation: 0,
    cancelRequested: false,
    recovering: false,
    status: {
      ready: false,
      backend: null,
      error: null,
      gpu: null,
      layout: null,
      accumulate: null,
      frames_drawn: null,
      mean_delta_e: null,
      gpu_cpu_max_abs_diff: null,
      taa_history: null,
      renders: 0,
    },
  };
}

/**
 * Change #status and show it.
 * @param {PageState} state
 * @param {Partial<Status>} changes
 */
export function publish(state, changes) {
  Object.assign(state.status, changes);
  $('status').textContent = JSON.stringify(state.status);
}
