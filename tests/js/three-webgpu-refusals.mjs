// @ts-check
// specgen-three/webgpu's refusals, in Node: on a three.js whose lighting
// model makes the backdrop elsewhere, for another material type, and for
// malformed tables. Prints {case: message} as JSON; a case that does not
// throw an Error prints "accepted".
const root = new URL('../../packages/specgen-three/', import.meta.url);
const THREE = await import(new URL('node_modules/three/build/three.webgpu.js', root).href);
const { applySpecgen } = await import(new URL('webgpu.js', root).href);

const identity = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
const set = { samples: [{ offset: 0, matrix: identity }] };
const message = (/** @type {() => void} */ f) => {
  try {
    f();
    return 'accepted';
  } catch (e) {
    return e instanceof Error ? e.message : `not an Error: ${e}`;
  }
};
const material = () => new THREE.MeshPhysicalNodeMaterial({ dispersion: 1, transmission: 1 });

const out = {};
// Another three.js: a lighting model whose start() makes no backdrop.
const start = THREE.PhysicalLightingModel.prototype.start;
THREE.PhysicalLightingModel.prototype.start = function (/** @type {any} */ builder) {
  return builder;
};
out.lightingModel = message(() => applySpecgen(material(), set));
THREE.PhysicalLightingModel.prototype.start = start;

out.material = message(() => applySpecgen(new THREE.MeshStandardMaterial(), set));
out.noSamples = message(() => applySpecgen(material(), { n: 4 }));
out.nonFinite = message(() => applySpecgen(material(), { samples: [{ offset: NaN, matrix: identity }] }));
out.shortMatrix = message(() => applySpecgen(material(), { samples: [{ offset: 0, matrix: [[1, 0, 0]] }] }));
out.unevenSets = message(() => applySpecgen(material(), { frames: [set, { samples: [...set.samples, ...set.samples] }] }));
out.tileCount = message(() =>
  applySpecgen(material(), { frames: [set, set], interleave: { width: 2, height: 2, offsets: [0, 1, 0] } }),
);
out.tileSets = message(() =>
  applySpecgen(material(), { frames: [set, set], interleave: { width: 2, height: 1, offsets: [0, 2] } }),
);
out.good = message(() => applySpecgen(material(), { frames: [set, set], interleave: { width: 2, height: 1, offsets: [[0, 1]] } }));
console.log(JSON.stringify(out));
