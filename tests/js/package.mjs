// @ts-check
// Reads cases on stdin, [{ options, format?, stdout?, refusal?, tolerance? }],
// runs each through the specgen package and prints one JSON line per case:
// { ok: true, largest } or { ok: false, why }. `format` absent: generate(),
// compared with JSON.parse(stdout) structurally, numbers a and b equal or
// |a - b| <= tolerance * max(1, |a|, |b|) (`largest`: the largest such
// difference seen); present: emit(), compared as text.
import { isDeepStrictEqual } from 'node:util';
import { readFileSync } from 'node:fs';

const packageUrl = new URL('../../packages/specgen/index.js', import.meta.url);
const { generate, emit } = await import(packageUrl.href);

// The first difference beyond `tolerance` (null if none); `seen.max` collects
// the largest scaled difference of the numbers that differ.
/**
 * @param {any} a
 * @param {any} b
 * @param {number} tolerance
 * @param {{ max: number }} seen
 * @param {string} [path]
 * @returns {string | null}
 */
function firstDifference(a, b, tolerance, seen, path = '') {
  if (isDeepStrictEqual(a, b)) return null;
  if (typeof a === 'number' && typeof b === 'number' && Number.isFinite(a) && Number.isFinite(b)) {
    const d = Math.abs(a - b) / Math.max(1, Math.abs(a), Math.abs(b));
    seen.max = Math.max(seen.max, d);
    if (d <= tolerance) return null;
  }
  const objects = a && b && typeof a === 'object' && typeof b === 'object';
  if (objects && Array.isArray(a) === Array.isArray(b)) {
    for (const key of new Set([...Object.keys(a), ...Object.keys(b)])) {
      const d = firstDifference(a[key], b[key], tolerance, seen, `${path}.${key}`);
      if (d) return d;
    }
    return null;
  }
  return `${path || '(root)'}: package ${JSON.stringify(a)}, command line ${JSON.stringify(b)}`;
}

for (const c of JSON.parse(readFileSync(0, 'utf8'))) {
  let result;
  try {
    const got = c.format === undefined ? generate(c.options) : emit(c.options, c.format);
    if (c.refusal !== undefined) {
      result = { ok: false, why: `not refused; expected: ${c.refusal}` };
    } else if (c.format === undefined) {
      const seen = { max: 0 };
      const why = firstDifference(got, JSON.parse(c.stdout), c.tolerance ?? 0, seen);
      result = why ? { ok: false, why } : { ok: true, largest: seen.max };
    } else {
      result = got === c.stdout ? { ok: true } : { ok: false, why: 'emitted text differs' };
    }
  } catch (e) {
    const ok = c.refusal !== undefined && e instanceof Error && e.message === c.refusal;
    result = ok ? { ok: true } : { ok: false, why: `threw ${e}; expected: ${c.refusal ?? 'no error'}` };
  }
  console.log(JSON.stringify(result));
}
