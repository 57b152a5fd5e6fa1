// @ts-check
// The panels the CPU fills: the code, the plot, the truth and heat map
// with their scores.

import { $, bytes, canvas, putImage } from './dom.js';

/** @typedef {import('./specgen_web.js').Playground} Playground */
/** @typedef {import('./types.js').Summary} Summary */
/** @typedef {import('./types.js').Stats} Stats */

/** The code panel shows at most this many bytes; the download has it all. */
const CODE_PANEL_MAX_BYTES = 2 * 1024 * 1024;

/** @param {Playground} playground */
export function showCode(playground) {
  const total = playground.codeLen();
  const code = $('code');
  if (total <= CODE_PANEL_MAX_BYTES) {
    code.textContent = playground.codeHead(total);
    delete code.dataset.truncated;
    $('code-size').textContent = '';
  } else {
    code.textContent = playground.codeHead(CODE_PANEL_MAX_BYTES);
    code.dataset.truncated = String(total);
    $('code-size').textContent = `The panel shows the first ${bytes(CODE_PANEL_MAX_BYTES)} of ${bytes(total)}; download has it all.`;
  }
}

/**
 * The plot's SVG, parsed as XML and adopted: no markup goes through
 * innerHTML. While it is drawn, the plotting library measures its labels on
 * a hidden element whose style it sets as an attribute, at sizes that follow
 * the table; the page's policy allows style attributes for it (index.html).
 * @param {Playground} playground
 */
export function showPlot(playground) {
  const doc = new DOMParser().parseFromString(playground.plotSvg(), 'image/svg+xml');
  const svg = doc.documentElement;
  if (svg.nodeName !== 'svg' || doc.getElementsByTagName('parsererror').length) {
    $('plot').replaceChildren();
    return;
  }
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', 'specgen plot: the samples, their weights and matrices');
  $('plot').replaceChildren(document.importNode(svg, true));
}

/**
 * The CPU's pictures: the truth, the heat map and, when the GPU did not
 * draw it, the CPU model of the shader in the live render's place.
 * @param {Playground} playground
 * @param {Summary} summary
 * @param {boolean} cpuModel whether the live canvas shows the CPU model
 *   (else the GPU's render, whole or cancelled part-way, stays)
 * @returns {Stats}
 */
export function showCpu(playground, summary, cpuModel) {
  /** @type {Stats} */
  const stats = JSON.parse(playground.renderCpu());
  putImage(canvas('truth'), playground.truthRgba(), summary.size, summary.size);
  putImage(canvas('heat'), playground.heatRgba(), summary.size, summary.size);
  if (cpuModel) putImage(canvas('live'), playground.approximationRgba(), summary.size, summary.size);
  $('label-live').textContent = cpuModel ? 'CPU model' : 'GPU render';
  $('left-is').textContent = cpuModel ? 'the CPU model of the shader' : 'the GPU';
  $('live').setAttribute('aria-label', `${cpuModel ? 'the CPU model of the shader' : 'the live GPU render'}: ${summary.caption}`);
  return stats;
}

/**
 * @param {Playground} playground
 * @param {Summary} summary
 * @param {Stats} stats
 */
export function showStats(playground, summary, stats) {
  $('stats').textContent = `CIEDE2000 truth vs approximation: mean ${stats.mean.toFixed(3)}, ` +
    `p99 ${stats.p99.toFixed(3)}, max ${stats.max.toFixed(3)}` +
    (stats.firstFrameMean === null ? '' :
      `; frame 0 alone: mean ${stats.firstFrameMean.toFixed(3)}, the ${summary.frames}-frame average: ${stats.mean.toFixed(3)}`);
  $('scale').textContent = `0 … ${stats.scale}+`;
  $('tick-mid').textContent = String(stats.scale / 2);
  $('tick-max').textContent = `${stats.scale}+`;
  putImage(canvas('bar'), playground.heatBarRgba(256), 256, 1);
  $('heat').setAttribute('aria-label', `CIEDE2000 heat map: mean ${stats.mean.toFixed(3)}, p99 ${stats.p99.toFixed(3)}, max ${stats.max.toFixed(3)}`);
  $('truth').setAttribute('aria-label', `the spectral truth: ${summary.caption ? 'a prism' : ''} seen through ${summary.medium}`);
}
