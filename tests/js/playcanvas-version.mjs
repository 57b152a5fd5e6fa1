// @ts-check
// specgen-playcanvas on a PlayCanvas whose refractionDynamicPS chunk is not
// the one it patches: for each edit of the pinned chunk (GLSL and WGSL),
// patchChunk must throw an Error naming the versions it expects. Prints one
// JSON object: the unedited chunks' result and each edit's message.
const root = new URL('../../packages/specgen-playcanvas/', import.meta.url);
const chunks = 'node_modules/playcanvas/build/playcanvas/src/scene/shader-lib';
const { patchChunk, readTable } = await import(new URL('index.js', root).href);
const table = readTable({ samples: [{ offset: 0, matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }] });
const edits = {
  spread: ['* 0.025 * dispersion', '* 0.03 * dispersion'],
  sign: ['refractionIndex - halfSpread', 'refractionIndex + halfSpread'],
  block: ['#ifdef LIT_DISPERSION', '#ifdef LIT_DISPERSION_OFF'],
  combine: ['refraction * transmittance * fresnel', 'refraction * fresnel'],
  centre: ['evalRefractionColor(refractionVector, gloss, refractionIndex);', 'evalRefractionColor(refractionVector, 1.0, refractionIndex);'],
};
/** @type {{ patched: Record<string, boolean>, refused: Record<string, string | null> }} */
const out = { patched: {}, refused: {} };
for (const language of ['glsl', 'wgsl']) {
  const stock = (await import(new URL(`${chunks}/${language}/chunks/lit/frag/refractionDynamic.js`, root).href)).default;
  out.patched[language] = patchChunk(stock, language, table).includes('specgenRefraction(');
  for (const [name, [from, to]] of Object.entries(edits)) {
    const edited = stock.replace(from, to);
    if (edited === stock) throw new Error(`the edit ${name} changed nothing in ${language}`);
    try {
      patchChunk(edited, language, table);
      out.refused[`${language} ${name}`] = null;
    } catch (e) {
      out.refused[`${language} ${name}`] = e instanceof Error ? e.message : `not an Error: ${e}`;
    }
  }
}
console.log(JSON.stringify(out));
