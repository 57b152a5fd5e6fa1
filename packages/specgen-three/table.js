// A specgen table (the object `generate` returns, or the JSON `specgen -f
// json` prints) checked and laid out as the shader reads it: one row of
// texels per set (sample n in texels 3n..3n+2: K_n's rows in rgb, offset_n in
// the first texel's alpha), and with an interleave tile one more row holding
// the tile's set offsets in red.

function tile(interleave, sets) {
  if (interleave === undefined || interleave === null || sets === 1) return null;
  const { width, height } = interleave;
  const offsets = (interleave.offsets ?? []).flat();
  const size = Number.isInteger(width) && Number.isInteger(height) && width > 0 && height > 0;
  if (!size || offsets.length !== width * height || !offsets.every(Number.isInteger)) {
    throw new TypeError('specgen-three: the table\'s "interleave" needs integer width, height and width x height integer offsets');
  }
  return { width, height, offsets: offsets.map((o) => ((o % sets) + sets) % sets) };
}

/** `{ n, sets, tile }` of a table object, checked. */
export function read(table) {
  const sets = Array.isArray(table?.frames) ? table.frames : [table];
  const n = sets[0]?.samples?.length;
  if (!Number.isInteger(n) || n < 1) {
    throw new TypeError('specgen-three: a table is the object specgen -f json prints (samples, or frames of samples)');
  }
  for (const set of sets) {
    const ok =
      set?.samples?.length === n &&
      set.samples.every(
        (s) =>
          Number.isFinite(s.offset) &&
          s.matrix?.length === 3 &&
          s.matrix.every((row) => row?.length === 3 && row.every(Number.isFinite)),
      );
    if (!ok) throw new TypeError(`specgen-three: every set of the table needs ${n} samples with an offset and a 3x3 matrix`);
  }
  return { n, sets, tile: tile(table.interleave, sets.length) };
}

/** `{ width, height, data }`: the texels (RGBA float) of a table `read` returned. */
export function layout({ n, sets, tile }) {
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

/** The material `#define`s the patched shader needs for a table `read` returned. */
export function defines(t) {
  return {
    SPECGEN_N: t.n,
    SPECGEN_M: t.sets.length,
    SPECGEN_TILE_WIDTH: t.tile ? t.tile.width : 0,
    SPECGEN_TILE_HEIGHT: t.tile ? t.tile.height : 0,
  };
}
