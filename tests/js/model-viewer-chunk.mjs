// @ts-check
// specgen-three/model-viewer against the transmission chunk of the three.js
// model-viewer 4.4.0 bundles (read from its dist/model-viewer.js), as the
// whole text would reach WebGL: prints one JSON line with whether the patch
// applies, and the messages for that chunk edited (its dispersion branch,
// or how it combines the light). Then the same through the helper's hook on
// a stand-in element, scene, material and WebGL context: what reaches
// shaderSource, and what an edited chunk does to the controller.
import { readFileSync } from 'node:fs';

const root = new URL('../../packages/specgen-three/', import.meta.url);
const bundle = readFileSync(new URL('node_modules/@google/model-viewer/dist/model-viewer.js', root), 'utf8');
const literal = /^var transmission_pars_fragment = ("(?:[^"\\]|\\.)*");$/m.exec(bundle);
if (!literal) throw new Error('no transmission_pars_fragment in model-viewer.js');
const chunk = JSON.parse(literal[1]);
const revision = /^const REVISION = '(\d+)';$/m.exec(bundle)?.[1];
const { applySpecgenToModelViewer, patchFragment } = await import(new URL('model-viewer.js', root).href);

const diag = (/** @type {number} */ c) => [0, 1, 2].map((r) => [0, 1, 2].map((k) => (r === c && k === c ? 1 : 0)));
const table = { samples: [-0.5, 0, 0.5].map((offset, i) => ({ offset, matrix: diag(i) })) };
const source = `#version 300 es\n#define SPECGEN_TABLE 1\n${chunk}\nvoid main() {}\n`;
const patched = patchFragment(source, table);
/** @type {Record<string, string | null>} */
const refused = {};
for (const [edit, from, to] of [
  ['branch', '* 0.025 * dispersion', '* 0.03 * dispersion'],
  ['colour', 'vec3 attenuatedColor = transmittance * transmittedLight.rgb;', 'vec3 attenuatedColor = transmittedLight.rgb;'],
]) {
  const edited = source.replace(from, to);
  if (edited === source) throw new Error(`the ${edit} edit changed nothing`);
  try {
    patchFragment(edited, table);
    refused[edit] = null;
  } catch (e) {
    refused[edit] = e instanceof Error ? e.message : `not an Error: ${e}`;
  }
}
// The objects model-viewer and three.js would hand the helper.
/** @type {(shader: object, renderer: object) => void} */
const own = () => {};
/** @type {any} */
const material = { isMeshPhysicalMaterial: true, dispersion: 1, onBeforeCompile: own };
const scene = { isScene: true, renders: 0, queueRender() { this.renders++; }, traverse: (/** @type {(o: object) => void} */ f) => f({ isMesh: true, material }) };
/** @type {any} */
const element = { localName: 'model-viewer', loaded: true, [Symbol('scene')]: scene, addEventListener() {}, removeEventListener() {} };
/** @type {string[]} */
const sent = [];
const gl = {
  VERTEX_SHADER: 35633,
  FRAGMENT_SHADER: 35632,
  SHADER_TYPE: 35663,
  getShaderParameter: (/** @type {{ type: number }} */ shader) => shader.type,
  shaderSource: (/** @type {{ type: number }} */ shader, /** @type {string} */ text) => sent.push(text),
};
const controller = applySpecgenToModelViewer(element, table);
/** @type {Record<string, unknown>} */
const hook = { defines: { ...material.defines }, redraws: scene.renders };
/** @type {Record<string, { value: number }>} */
const uniforms = {};
material.onBeforeCompile({ uniforms }, { getContext: () => gl });
hook.frameUniform = uniforms.specgenFrame?.value;
const marked = source.replace('#define SPECGEN_TABLE 1', `#define SPECGEN_TABLE ${material.defines.SPECGEN_TABLE}`);
gl.shaderSource({ type: gl.VERTEX_SHADER }, marked);
gl.shaderSource({ type: gl.FRAGMENT_SHADER }, source.replace('#define SPECGEN_TABLE 1\n', ''));
gl.shaderSource({ type: gl.FRAGMENT_SHADER }, marked);
hook.vertexUntouched = sent[0] === marked;
hook.unmarkedUntouched = !sent[1].includes('specgenTexel');
hook.fragmentPatched = sent[2].includes('specgenTexel( 3 * i, specgenRow )');
try {
  gl.shaderSource({ type: gl.FRAGMENT_SHADER }, marked.replace('* 0.025 * dispersion', '* 0.03 * dispersion'));
  hook.thrown = null;
} catch (e) {
  hook.thrown = /** @type {Error} */ (e).message;
}
hook.error = controller.error?.message ?? null;
hook.restored = material.onBeforeCompile === own && Object.keys(material.defines).length === 0;

console.log(
  JSON.stringify({
    revision,
    patched: patched.includes('specgenTexel( 3 * i, specgenRow )') && !patched.includes('transmittedLight[ i ] = transmissionSample[ i ];'),
    refused,
    hook,
  }),
);
