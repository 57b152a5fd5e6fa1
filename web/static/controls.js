// @ts-check
// The settings form, built from the library's description of its flags
// (Playground.flags()), and the address it stands for.

import { $, input } from './dom.js';

/** @typedef {import('./types.js').Control} Control */
/** @typedef {import('./types.js').Summary} Summary */

/** @type {Record<string, string>} */
const GROUPS = { constants: 'Constants', output: 'Code panel', scene: 'Scene', frames: 'Accumulating frames', page: 'Page' };
/** @type {Record<string, string>} */
const EMPTY_CHOICE = { cmf: "(the method's)", material: '(none: the model)', medium: "(the material's)" };
/** @type {Record<string, string>} */
const PLACEHOLDER = {
  ior: "(the medium's)", abbe: "(the medium's)", 'gltf-dispersion': '(use Abbe)',
  primaries: 'xr,yr,xg,yg,xb,yb', white: '0.3127,0.3290',
};
/** @type {Record<string, string>} */
const INPUT_TYPE = { int: 'number', number: 'number', switch: 'checkbox', text: 'text' };

/** @param {Control} c */
const element = (c) => input(`c-${c.key}`);

/**
 * The form element of control `c`.
 * @param {Control} c
 * @returns {HTMLSelectElement | HTMLInputElement}
 */
function field(c) {
  if (c.kind === 'choice') {
    const select = document.createElement('select');
    const values = c.default === null ? ['', ...(c.choices ?? [])] : (c.choices ?? []);
    for (const v of values) {
      const option = document.createElement('option');
      option.value = v;
      option.textContent = v === '' ? (EMPTY_CHOICE[c.key] ?? '(default)') : v;
      select.append(option);
    }
    return select;
  }
  const el = document.createElement('input');
  el.type = INPUT_TYPE[c.kind] ?? 'text';
  if (c.kind === 'int') el.step = '1';
  if (c.kind === 'number') el.step = 'any';
  if (c.kind !== 'switch') {
    el.placeholder = PLACEHOLDER[c.key] ?? (c.default ?? '');
    el.autocomplete = 'off';
    el.spellcheck = false;
  }
  return el;
}

/**
 * One row of the form: label, field and a link to the control's docs.
 * @param {Control} c
 * @param {() => void} onChange
 */
function row(c, onChange) {
  const div = document.createElement('div');
  div.className = `control ${c.kind === 'switch' ? 'switch' : ''}`;
  div.dataset.key = c.key;
  const label = document.createElement('label');
  label.htmlFor = `c-${c.key}`;
  label.title = c.help;
  const el = field(c);
  el.id = `c-${c.key}`;
  el.name = c.key;
  el.title = c.help;
  const doc = document.createElement('a');
  doc.className = 'doc';
  doc.href = `docs/${c.doc}`;
  doc.target = '_blank';
  doc.rel = 'noopener';
  doc.textContent = '?';
  doc.title = `${c.help} (docs/${c.doc.split('#')[0]})`;
  doc.setAttribute('aria-label', `${c.label}: documentation`);
  if (c.kind === 'switch') {
    label.append(el, ` ${c.label}`);
    div.append(label, doc);
  } else {
    label.textContent = c.label;
    div.append(label, el, doc);
  }
  el.addEventListener('change', onChange);
  return div;
}

/**
 * Build the form's groups of controls; `onChange` runs after any edit.
 * @param {Control[]} controls
 * @param {() => void} onChange
 */
export function buildControls(controls, onChange) {
  /** @type {Record<string, HTMLFieldSetElement>} */
  const groups = {};
  for (const [id, title] of Object.entries(GROUPS)) {
    const fieldset = document.createElement('fieldset');
    const legend = document.createElement('legend');
    legend.textContent = title;
    fieldset.append(legend);
    groups[id] = fieldset;
  }
  for (const c of controls) (groups[c.group] ?? groups.page).append(row(c, onChange));
  $('groups').replaceChildren(...Object.values(groups).filter((g) => g.children.length > 1));
}

/**
 * The address the controls describe: defaults, and controls the method does
 * not read, left out.
 * @param {Control[]} controls
 */
export function queryFromControls(controls) {
  const params = new URLSearchParams();
  for (const c of controls) {
    const el = element(c);
    if (el.disabled) continue;
    if (c.kind === 'switch') {
      if (el.checked) params.append(c.key, '');
      continue;
    }
    const value = el.value.trim();
    if (value === '' || value === c.default) continue;
    params.append(c.key, value);
  }
  // Switches read best bare: `&snippet`, not `&snippet=`.
  return params.toString().replace(/=(&|$)/g, '$1');
}

/**
 * Fill the controls from the address; what the library read (the observer,
 * a material's catalogue name) is shown as it read it.
 * @param {Control[]} controls
 * @param {Summary} summary
 */
export function controlsFromAddress(controls, summary) {
  const params = new URLSearchParams(location.search);
  for (const c of controls) {
    const el = element(c);
    const value = params.get(c.key);
    if (c.kind === 'switch') {
      el.checked = value !== null && !['0', 'false'].includes(value);
    } else {
      el.value = value ?? (c.default ?? '');
    }
  }
  if (summary.ok) {
    if (['cmf', 'lut', 'analytic'].some((k) => params.has(k))) input('c-cmf').value = summary.cmf;
    if (params.has('material')) input('c-material').value = summary.material ?? '';
    if (params.has('samples') && !params.has('n')) input('c-n').value = String(summary.samples);
  }
}

/**
 * Grey out the controls the method shown does not read.
 * @param {Control[]} controls
 * @param {string[]} inactive
 */
export function setInactive(controls, inactive) {
  for (const c of controls) {
    const el = element(c);
    const off = inactive.includes(c.key);
    el.disabled = off;
    el.closest('.control')?.classList.toggle('disabled', off);
    el.title = off ? `${c.help} (not read by this method)` : c.help;
  }
}
