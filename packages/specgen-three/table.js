// @ts-check
// A specgen table as both three.js entries upload it: checked once, then laid
// out in one float texture so that a same-size table swaps without a new
// shader and a dense table (401 samples) fits in one pass.

/** @typedef {import('./index.js').SpecgenTable} SpecgenTable */
/** @typedef {{ offset: number, matrix: number[][] }} Sample */

/**
 * A checked table: N, its sets of N samples, and the interleave tile (null
 * for a single set or a whole-screen cycle).
 * @typedef {{ n: number, sets: Array<{ samples: Sample[] }>, tile: { width: number, height: number, offsets: number[] } | null }} CheckedTable
 */

/** Where a table is malformed: the one line the Error carries. */
/** @param {string} what */
function malformed(what) {
  return new TypeError(`specgen-three: ${what}`);
}

/**
 * @param {SpecgenTable['interleave'] | null} interleave
 * @param {number} sets
 * @returns {CheckedTable['tile']}
 */
function tile(interleave, sets) {
  if (interleave === undefined || interleave === null || sets === 1) return null;
  const { width, height } = interleave;
  const offsets = (interleave.offsets ?? []).flat();
  const size = Number.isInteger(width) && Number.isInteger(height) && width > 0 && height > 0;
  if (!size || offsets.length !== width * height || !offsets.every(Number.isInteger)) {
    throw malformed('the table\'s "interleave" needs integer width, height and width x height integer offsets');
  }
  // An offset at or past M belongs to a tile made for more sets than the table has.
  if (!offsets.every((o) => o >= 0 && o < sets)) {
    throw malformed(`the table's "interleave" offsets must be 0 to ${sets - 1}, one per set of its ${sets} frames`);
  }
  return { width, height, offsets };
}

/**
 * The sets of a table object (`generate` or `specgen -f json`), checked:
 * `{ n, sets, tile }`, `tile` null for a single set or a whole-screen cycle.
 * @param {SpecgenTable} table
 * @returns {CheckedTable}
 */
export function readTable(table) {
  /** @type {CheckedTable['sets']} */
  const sets = Array.isArray(table?.frames) ? table.frames : [/** @type {CheckedTable['sets'][0]} */ (table)];
  const n = sets[0]?.samples?.length;
  if (sets.length === 0 || !Number.isInteger(n) || n < 1) {
    throw malformed('a table is the object specgen -f json prints (samples, or frames of samples)');
  }
  for (const set of sets) {
    const ok =
      set?.samples?.length === n &&
      set.samples.every(
        (s) =>
          Number.isFinite(s?.offset) &&
          s.matrix?.length === 3 &&
          s.matrix.every((row) => row?.length === 3 && row.every(Number.isFinite)),
      );
    if (!ok) throw malformed(`every set of the table needs ${n} sample${n === 1 ? "" : "s"}, each a finite offset and a finite 3x3 matrix`);
  }
  return { n, sets, tile: tile(table.interleave, sets.length) };
}

/**
 * The texels of a checked table, RGBA floats: row m holds set m, sample n in
 * texels 3n..3n+2 (K_n's rows in rgb, offset_n in the first texel's alpha);
 * with a tile, row M holds its offsets in red, row-major.
 * @param {CheckedTable} t
 * @returns {{ width: number, height: number, data: Float32Array }}
 */
export function layoutTable({ n, sets, tile }) {
  const width = Math.max(3 * n, tile ? tile.width * tile.height : 1);
  const height = sets.length + (tile ? 1 : 0);
  const data = new Float32Array(width * height * 4);
  sets.forEach((set, m) => {
    set.samples.forEach((s, i) => {
      for (let r = 0; r < 3; r++) {
        const at = (m * width + 3 * i + r) * 4;
        data.set(s.matrix[r], at);
        if (r === 0) data[at + 3] = s.offset;
      }
    });
  });
  if (tile) tile.offsets.forEach((o, i) => (data[(sets.length * width + i) * 4] = o));
  return { width, height, data };
}

/**
 * What needs a new shader when it changes: N, M and the tile's size.
 * @param {CheckedTable} t
 */
export function tableShape(t) {
  return {
    n: t.n,
    sets: t.sets.length,
    tileWidth: t.tile ? t.tile.width : 0,
    tileHeight: t.tile ? t.tile.height : 0,
  };
}

/**
 * The material `#define`s the patched GLSL reads for a checked table.
 * @param {CheckedTable} t
 */
export function defines(t) {
  const shape = tableShape(t);
  return {
    SPECGEN_N: shape.n,
    SPECGEN_M: shape.sets,
    SPECGEN_TILE_WIDTH: shape.tileWidth,
    SPECGEN_TILE_HEIGHT: shape.tileHeight,
  };
}
