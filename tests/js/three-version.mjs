// @ts-check
// specgen-three on a three.js whose transmission chunk is not the one it
// patches (argv[2]: the edit, `branch` or `colour`): applySpecgen must throw
// an Error naming the versions it expects. Prints the message.
const root = new URL('../../packages/specgen-three/', import.meta.url);
const THREE = await import(new URL('node_modules/three/build/three.module.js', root).href);
const chunk = THREE.ShaderChunk.transmission_pars_fragment;
THREE.ShaderChunk.transmission_pars_fragment =
  process.argv[2] === 'branch'
    ? chunk.replace('* 0.025 * dispersion', '* 0.03 * dispersion')
    : chunk.replace('vec3 attenuatedColor = transmittance * transmittedLight.rgb;', 'vec3 attenuatedColor = transmittedLight.rgb;');
if (THREE.ShaderChunk.transmission_pars_fragment === chunk) throw new Error('the edit changed nothing');
const { applySpecgen } = await import(new URL('index.js', root).href);
const table = { samples: [{ offset: 0, matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }] };
try {
  applySpecgen(new THREE.MeshPhysicalMaterial({ dispersion: 1 }), table);
  console.log('patched');
} catch (e) {
  console.log(e instanceof Error ? e.message : `not an Error: ${e}`);
}
