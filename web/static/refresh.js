// @ts-check
// One change of the address, applied: check it, draw on the GPU, score on
// the CPU, verify when asked, and report in #status.

import { $, cut, nextFrame, progress, show } from './dom.js';
import { controlsFromAddress, setInactive } from './controls.js';
import { ShaderError } from './gpu.js';
import { compile, drawLive, refusal, setUpRenderer, usesBuffer, verify } from './live.js';
import { showCode, showCpu, showPlot, showStats } from './panels.js';
import { publish } from './state.js';

/** @typedef {import('./state.js').PageState} PageState */
/** @typedef {import('./types.js').Summary} Summary */
/** @typedef {import('./gpu.js').Renderer} Renderer */

/**
 * What became of the live render: drawn on the GPU; cancelled part-way (what
 * was drawn stays); not drawn (the CPU model is shown, and `note` says why);
 * or superseded by a newer change, which then owns the page.
 * @typedef {{ kind: 'drawn', renderer: Renderer }
 *   | { kind: 'cancelled', note: string }
 *   | { kind: 'cpu', note: string }
 *   | { kind: 'superseded' }} LiveOutcome
 */

/**
 * @typedef {object} RefreshOptions
 * @property {boolean} [runVerify] compare the GPU with the CPU model whatever the address says
 * @property {boolean} [fromAddress] fill the controls from the address (a first load, Back, reset)
 * @property {(which: string, why: string) => void} onLost what a lost GPU device calls
 */

/**
 * Compile and draw the live render of `summary`, if the GPU can.
 * @param {PageState} state
 * @param {Summary} summary
 * @param {number} mine
 * @returns {Promise<LiveOutcome>}
 */
async function drawOnGpu(state, summary, mine) {
  const renderer = state.renderer;
  if (!renderer) {
    return {
      kind: 'cpu',
      note: `The live render needs a GPU interface, but ${state.noGpu}. ` +
        'The code, command line, plot, truth and the CPU model of the shader below still work.',
    };
  }
  const refused = refusal(state, renderer, summary);
  if (refused) return { kind: 'cpu', note: refused };
  progress('compiling the shader…');
  let failure = null;
  try {
    await compile(state, renderer, summary);
  } catch (e) {
    if (!(e instanceof ShaderError)) throw e;
    const line = (e.message.split('\n').find((l) => l.trim()) ?? e.message).trim().slice(0, 200);
    failure = `The ${renderer.name} shader for ${summary.samples} × ${summary.frames} = ${summary.matrices} matrices did not compile ` +
      `(${line}); the table may be too large for shader constants in this browser. ` +
      'The CPU model of the shader is shown instead; the code, plot and truth are complete.';
  }
  if (mine !== state.generation) return { kind: 'superseded' };
  if (failure) return { kind: 'cpu', note: failure };
  progress(summary.frames > 1 ? `drawing: 0 of ${summary.drawnFrames} frames` : 'drawing…');
  const result = await drawLive(state, renderer, summary, mine);
  if (result === 'superseded') return { kind: 'superseded' };
  if (result === 'cancelled') {
    return { kind: 'cancelled', note: `Cancelled after ${$('accumulated').textContent || 'a few frames'}.` };
  }
  return { kind: 'drawn', renderer };
}

/**
 * The verification's line under the form.
 * @param {number} diff
 * @param {import('./types.js').Agreement | null} history
 */
function verifiedText(diff, history) {
  return `GPU vs CPU model on the bench: largest difference ${diff.toExponential(3)}` +
    (diff <= 1e-3 ? ' (within 1e-3)' : ' (MORE than 1e-3)') +
    (history === null ? '' : `: one frame of per-pixel sets ${history.frame_max_abs_diff?.toExponential(3)}, ` +
      `the TAA history after ${history.frames} frames ${history.max_abs_diff.toExponential(3)}`);
}

/**
 * Apply the current address: check it, draw, score, report.
 * @param {PageState} state
 * @param {RefreshOptions} options
 */
export async function refresh(state, { runVerify = false, fromAddress = false, onLost }) {
  const { playground } = state;
  const mine = ++state.generation;
  state.cancelRequested = false;
  publish(state, { ready: false });
  progress('building the table…');
  const t0 = performance.now();
  /** @type {Summary} */
  const summary = JSON.parse(playground.update(location.search));
  show('ignored', summary.ignored.length
    ? `Ignored (not settings of this page): ${summary.ignored.map(cut).join(', ')}`
    : null);
  if (fromAddress) controlsFromAddress(state.controls, summary);
  show('error', summary.ok ? null : `specgen: ${summary.error}`);
  if (!summary.ok && !fromAddress) {
    progress(null);
    publish(state, { ready: true, error: summary.error, renders: state.status.renders + 1 });
    return;
  }
  // A bad first address: the defaults are drawn under the error.
  setInactive(state.controls, summary.inactive);
  await setUpRenderer(state, summary.backend, onLost);
  if (mine !== state.generation) return;
  showCode(playground);
  $('command').textContent = summary.command;
  $('download-data').hidden = !summary.data;
  $('caption').textContent = summary.caption;

  const live = await drawOnGpu(state, summary, mine);
  if (live.kind === 'superseded') return;
  const t1 = performance.now();
  progress('the spectral truth…');
  // Let the live render reach the screen before the CPU's turn.
  await nextFrame();
  if (mine !== state.generation) return;
  const t2 = performance.now();
  const stats = showCpu(playground, summary, live.kind === 'cpu');
  const t3 = performance.now();
  showStats(playground, summary, stats);
  showPlot(playground);
  const note = live.kind === 'drawn' ? null : live.note;
  show('gpu-notice', note);
  const t4 = performance.now();
  const drawn = live.kind === 'drawn' ? live.renderer : null;
  const timings = $('timings');
  timings.textContent = (drawn ? `GPU render ${(t1 - t0).toFixed(1)} ms (${drawn.name}), ` : '') +
    `CPU truth + ΔE ${(t3 - t2).toFixed(1)} ms, plot ${(t4 - t3).toFixed(1)} ms`;
  timings.dataset.gpuMs = drawn ? (t1 - t0).toFixed(3) : '';
  timings.dataset.cpuMs = (t3 - t2).toFixed(3);
  let diff = null;
  let history = null;
  if (drawn && (runVerify || summary.verify)) {
    progress('verifying…');
    ({ diff, history } = await verify(state, drawn, summary));
    if (mine !== state.generation) return;
    $('verified').textContent = verifiedText(diff, history);
  } else if (runVerify) {
    $('verified').textContent = 'Nothing to verify: the live render was not drawn on the GPU.';
  }
  progress(null);
  if (!timings.dataset.readyMs) timings.dataset.readyMs = performance.now().toFixed(1);
  publish(state, {
    ready: true,
    error: summary.ok ? null : summary.error,
    gpu: note,
    layout: drawn ? (usesBuffer(state, drawn, summary) ? 'buffer' : 'constants') : null,
    accumulate: drawn && summary.frames > 1 ? summary.accumulate : null,
    frames_drawn: drawn ? summary.drawnFrames : null,
    mean_delta_e: stats.mean,
    gpu_cpu_max_abs_diff: diff,
    taa_history: history,
    renders: state.status.renders + 1,
  });
}
