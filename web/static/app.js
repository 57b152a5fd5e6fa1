// @ts-check
// The playground page: reads the address, asks the library (compiled to
// WebAssembly) for everything numeric, draws the live render with the
// shader code the library emits, and reports in #status.
//
// Every value is checked by the library before any GPU work; the controls
// are built from the library's own description of them (Playground.flags());
// what the page cannot draw on the GPU it says in a visible notice and shows
// the library's CPU model of the shader instead.
//
// The page's state is one object (state.js) made here and passed to every
// function that reads or changes it: controls.js builds the form, live.js
// drives the GPU (gpu.js), panels.js fills what the CPU computes, and
// refresh.js applies one change of the address.

import init, { Playground } from './specgen_web.js';
import { ShaderError, limitsOf } from './gpu.js';
import { $, copyText, download, input, show, progress } from './dom.js';
import { buildControls, queryFromControls } from './controls.js';
import { agreement, compile, setUpRenderer } from './live.js';
import { refresh } from './refresh.js';
import { createState, publish } from './state.js';

/** @typedef {import('./state.js').PageState} PageState */
/** @typedef {import('./types.js').Summary} Summary */

/** @type {Record<string, string>} */
const EXTENSION = { text: 'txt', glsl: 'glsl', cpp: 'hpp', json: 'json', wgsl: 'wgsl', hlsl: 'hlsl', msl: 'metal', rust: 'rs' };

/**
 * Show a failure of the page itself in #error and #status.
 * @param {PageState | null} state
 * @param {any} e
 */
function fail(state, e) {
  progress(null);
  const error = `the page failed: ${e && e.message ? e.message : e}`;
  if (state) publish(state, { ready: true, error, renders: state.status.renders + 1 });
  else $('status').textContent = JSON.stringify({ ready: true, error });
  if (e && e.stack) $('error').dataset.stack = e.stack;
  show('error', error);
}

/**
 * Apply the address, reporting a failure instead of throwing.
 * @param {PageState} state
 * @param {{ runVerify?: boolean, fromAddress?: boolean }} [options]
 */
function apply(state, options = {}) {
  /** @param {string} which @param {string} why */
  const onLost = (which, why) => lost(state, which, why);
  refresh(state, { ...options, onLost }).catch((e) => fail(state, e));
}

/**
 * A lost device or context: drop it, make a new one, draw again.
 * @param {PageState} state
 * @param {string} which
 * @param {string} why
 */
function lost(state, which, why) {
  if (state.recovering) return;
  state.recovering = true;
  const wanted = state.rendererFor ?? 'auto';
  state.renderer = null;
  state.liveScene = null;
  state.rendererFor = null;
  show('gpu-notice', `The ${which} device was lost (${why}); setting it up again…`);
  (async () => {
    await setUpRenderer(state, wanted, (w, y) => lost(state, w, y));
    state.recovering = false;
    apply(state);
  })().catch((e) => fail(state, e));
}

/**
 * A change of a control: the address follows, then the page.
 * @param {PageState} state
 */
function onControlChange(state) {
  const query = queryFromControls(state.controls);
  const url = query ? `?${query}` : location.pathname;
  if (`?${query}` !== location.search && !(query === '' && location.search === '')) {
    history.pushState(null, '', url);
  }
  apply(state);
}

/** @param {PageState} state */
function listen(state) {
  const { playground } = state;
  input('split').addEventListener('input', () => {
    $('truth').style.clipPath = `inset(0 0 0 ${input('split').value}%)`;
  });
  $('verify').addEventListener('click', () => apply(state, { runVerify: true }));
  $('cancel').addEventListener('click', () => { state.cancelRequested = true; });
  $('copy').addEventListener('click', () => copyText(new TextDecoder().decode(playground.codeBytes()), 'copy-done'));
  $('copy-command').addEventListener('click', () => copyText($('command').textContent ?? '', 'copy-command-done'));
  $('share').addEventListener('click', () => copyText(location.href, 'share-done'));
  $('reset').addEventListener('click', () => {
    if (location.search) history.pushState(null, '', location.pathname);
    apply(state, { fromAddress: true });
  });
  $('download').addEventListener('click', () =>
    download(playground.codeBytes(), 'text/plain', `specgen.${EXTENSION[input('c-format').value] ?? 'txt'}`));
  // The buffer form's numbers, named as the command line shown names them.
  $('download-data').addEventListener('click', () =>
    download(playground.tableData(), 'application/octet-stream', 'specgen-data.bin'));
  // Back and Forward move through settings.
  window.addEventListener('popstate', () => apply(state, { fromAddress: true }));
}

/**
 * What tests and the curious reach from the console.
 * @param {PageState} state
 */
function expose(state) {
  const hooks = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (window));
  const scene = () => {
    if (!state.renderer || !state.liveScene) throw new Error('no live render is drawn');
    return { renderer: state.renderer, scene: state.liveScene };
  };
  // The live render read back and compared with the library's CPU model of
  // the shader on the live scene: the largest difference and how many pixels
  // differ by more than 1e-3 (a sample landing within float rounding of a
  // region's edge may fetch the texel beside it).
  hooks.specgenLiveAgreement = async () => {
    const { renderer, scene: live } = scene();
    return agreement(await renderer.read(live), state.playground.liveModel());
  };
  // The live render's float target as read back (RGBA f32, rows from the
  // top): for tests that compare two ways of accumulating.
  hooks.specgenLiveImage = async () => {
    const { renderer, scene: live } = scene();
    return renderer.read(live);
  };
  // Compile the current table's shader on this backend without drawing: null
  // when it compiles, else the compiler's words (for checking what a browser
  // takes past the page's limits).
  hooks.specgenCompileCheck = async () => {
    /** @type {Summary} */
    const summary = JSON.parse(state.playground.update(location.search));
    if (!state.renderer) throw new Error('no GPU renderer');
    try {
      await compile(state, state.renderer, summary);
      return null;
    } catch (e) {
      if (!(e instanceof ShaderError)) throw e;
      return e.message;
    }
  };
  // The library's state (the download's bytes, for one).
  hooks.specgenPlayground = () => state.playground;
  // The limits the page refuses tables by (tests raise them to reach the
  // compiler's own refusal).
  hooks.specgenLimits = state.limits;
  // Lose the GPU device or context, as a driver reset would.
  hooks.specgenLoseGpu = () => {
    if (!state.renderer) return false;
    state.renderer.lose();
    return true;
  };
}

async function start() {
  progress('loading the library…');
  await init();
  const playground = new Playground();
  const layout = JSON.parse(Playground.layoutLimits());
  const state = createState(playground, JSON.parse(Playground.flags()), limitsOf(layout), layout);
  expose(state);
  buildControls(state.controls, () => onControlChange(state));
  listen(state);
  apply(state, { fromAddress: true });
}

start().catch((e) => fail(null, e));
