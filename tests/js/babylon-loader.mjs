// @ts-check
// Babylon.js's glTF loader in a NullEngine (no GPU): three materials with
// KHR_materials_dispersion 0.5, 1 and 5 are loaded with specgen-babylon's
// registerSpecgen on; prints, per material, what the loader put in
// subSurface and the glTF dispersion the plugin reads back. Then, for each
// shader language, pbrBlockSubSurface with another spread: applySpecgen
// must throw an Error naming the version it expects. Prints JSON.
const root = new URL('../../packages/specgen-babylon/', import.meta.url);
const core = (/** @type {string} */ path) => import(new URL(`node_modules/@babylonjs/core/${path}`, root).href);
const { NullEngine } = await core('Engines/nullEngine.js');
const { Scene } = await core('scene.js');
const { LoadAssetContainerAsync } = await core('Loading/sceneLoader.js');
const { ShaderStore } = await core('Engines/shaderStore.js');
const { PBRMaterial } = await core('Materials/PBR/pbrMaterial.js');
await import(new URL('node_modules/@babylonjs/loaders/glTF/index.js', root).href);
const { applySpecgen, registerSpecgen, specgenOf } = await import(new URL('index.js', root).href);
const { Logger } = await core('Misc/logger.js');
Logger.LogLevels = Logger.ErrorLogLevel;

const DISPERSIONS = [0.5, 1, 5];
// One triangle per material, its positions in a data: buffer.
const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
const gltf = {
  asset: { version: '2.0' },
  extensionsUsed: ['KHR_materials_transmission', 'KHR_materials_dispersion'],
  buffers: [{ byteLength: 36, uri: `data:application/octet-stream;base64,${Buffer.from(positions.buffer).toString('base64')}` }],
  bufferViews: [{ buffer: 0, byteLength: 36 }],
  accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
  materials: DISPERSIONS.map((dispersion) => ({
    name: `glass-${dispersion}`,
    pbrMetallicRoughness: { metallicFactor: 0, roughnessFactor: 0 },
    extensions: { KHR_materials_transmission: { transmissionFactor: 1 }, KHR_materials_dispersion: { dispersion } },
  })),
  meshes: DISPERSIONS.map((_, i) => ({ primitives: [{ attributes: { POSITION: 0 }, material: i }] })),
  nodes: DISPERSIONS.map((_, i) => ({ mesh: i })),
  scenes: [{ nodes: DISPERSIONS.map((_, i) => i) }],
  scene: 0,
};

const engine = new NullEngine();
const scene = new Scene(engine);
const table = { samples: [{ offset: 0, matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }] };
const stop = registerSpecgen(table);
const container = await LoadAssetContainerAsync(`data:${JSON.stringify(gltf)}`, scene, { pluginExtension: '.gltf' });
stop();
const loaded = container.materials
  .filter((/** @type {any} */ m) => m.name.startsWith('glass-'))
  .map((/** @type {any} */ m) => ({
    gltf: Number(m.name.slice('glass-'.length)),
    className: m.getClassName(),
    isDispersionEnabled: m.subSurface.isDispersionEnabled,
    subSurfaceDispersion: m.subSurface.dispersion,
    registered: specgenOf(m) !== undefined,
    specgenDispersion: specgenOf(m)?.dispersion ?? null,
  }));

/** @type {Record<string, string>} */
const refused = {};
for (const [language, store] of [['GLSL', ShaderStore.IncludesShadersStore], ['WGSL', ShaderStore.IncludesShadersStoreWGSL]]) {
  const original = store.pbrBlockSubSurface;
  store.pbrBlockSubSurface = original.replace('0.04*dispersion', '0.05*dispersion');
  if (store.pbrBlockSubSurface === original) throw new Error(`the ${language} edit changed nothing`);
  try {
    applySpecgen(new PBRMaterial('edited', scene), table);
    refused[language] = 'patched';
  } catch (e) {
    refused[language] = e instanceof Error ? e.message : `not an Error: ${e}`;
  }
  store.pbrBlockSubSurface = original;
}
console.log(JSON.stringify({ loaded, refused }));
