// @ts-check
// Writes the glTF binaries the model-viewer and GLTFLoader checks load,
// by hand, so that the test files come from this repository:
// - prisms.glb: thin triangular prisms (KHR_materials_transmission, _volume,
//   _ior and _dispersion), IOR down the rows and dispersion across the
//   columns, in front of an unlit backdrop of coloured patches and thin
//   white lines on black, with a camera looking at them;
// - prism.glb: one prism of another IOR and dispersion, the "other model".
// `node make-prisms.mjs` writes both beside this script; `--check` compares
// them with the committed files byte for byte and exits 1 if they differ.
import { readFileSync, writeFileSync } from 'node:fs';

export const IORS = [1.5, 1.76, 2.42];
export const DISPERSIONS = [1, 2, 5];

// Test content, not measured data: saturated and mid colours, linear sRGB.
const COLOURS = [
  [0.8, 0.05, 0.05],
  [0.05, 0.6, 0.1],
  [0.05, 0.1, 0.85],
  [0.9, 0.75, 0.05],
  [0.05, 0.6, 0.7],
  [0.7, 0.1, 0.6],
  [0.5, 0.5, 0.5],
  [0.9, 0.4, 0.1],
];

/** A growing binary buffer of float32 / uint16 views, 4-byte aligned. */
class Bin {
  constructor() {
    this.parts = [];
    this.length = 0;
    this.views = [];
    this.accessors = [];
  }

  add(typed, target) {
    const bytes = Buffer.from(typed.buffer, typed.byteOffset, typed.byteLength);
    const padded = Buffer.concat([bytes, Buffer.alloc((4 - (bytes.length % 4)) % 4)]);
    this.views.push({ buffer: 0, byteOffset: this.length, byteLength: bytes.length, target });
    this.parts.push(padded);
    this.length += padded.length;
    return this.views.length - 1;
  }

  floats(values, type) {
    const size = { VEC3: 3, VEC4: 4 }[type];
    const data = Float32Array.from(values);
    const count = data.length / size;
    const min = [];
    const max = [];
    for (let k = 0; k < size; k++) {
      let lo = Infinity;
      let hi = -Infinity;
      for (let i = k; i < data.length; i += size) {
        lo = Math.min(lo, data[i]);
        hi = Math.max(hi, data[i]);
      }
      min.push(lo);
      max.push(hi);
    }
    this.accessors.push({ bufferView: this.add(data, 34962), componentType: 5126, count, type, min, max });
    return this.accessors.length - 1;
  }

  indices(values) {
    this.accessors.push({ bufferView: this.add(Uint16Array.from(values), 34963), componentType: 5123, count: values.length, type: 'SCALAR' });
    return this.accessors.length - 1;
  }
}

// The backdrop: a black wall with, in bands, a thin white line and a row of
// coloured patches; vertex colours on an unlit material.
function backdrop(bin) {
  const position = [];
  const color = [];
  const index = [];
  const quad = (x0, y0, x1, y1, z, c) => {
    const base = position.length / 3;
    position.push(x0, y0, z, x1, y0, z, x1, y1, z, x0, y1, z);
    for (let k = 0; k < 4; k++) color.push(...c);
    index.push(base, base + 1, base + 2, base, base + 2, base + 3);
  };
  quad(-4, -2, 4, 2, -2.01, [0, 0, 0]);
  const band = 0.32;
  for (let b = 0; b < 12; b++) {
    const y = -2 + 0.08 + b * band;
    quad(-4, y, 4, y + 0.03, -2, [1, 1, 1]);
    for (let p = 0; p < 16; p++) {
      const x = -4 + 0.05 + p * 0.5;
      quad(x, y + 0.1, x + 0.4, y + 0.26, -2, COLOURS[(p + 3 * b) % COLOURS.length]);
    }
  }
  return {
    primitives: [
      {
        attributes: { POSITION: bin.floats(position, 'VEC3'), COLOR_0: bin.floats(color, 'VEC3') },
        indices: bin.indices(index),
        material: 0,
      },
    ],
  };
}

// A thin prism along x: its cross-section in (y, z) has one edge towards the
// camera, so that its two front faces bend the backdrop up and down and
// spread horizontal edges into vertical fringes. Flat normals per face.
function prism(bin) {
  const section = [
    [0, 0.2],
    [-0.45, -0.15],
    [0.45, -0.15],
  ];
  const half = 0.8;
  const position = [];
  const normal = [];
  const index = [];
  const face = (points, n) => {
    const base = position.length / 3;
    for (const p of points) {
      position.push(...p);
      normal.push(...n);
    }
    for (let k = 1; k + 1 < points.length; k++) index.push(base, base + k, base + k + 1);
  };
  for (let s = 0; s < 3; s++) {
    const [y0, z0] = section[s];
    const [y1, z1] = section[(s + 1) % 3];
    const length = Math.hypot(z1 - z0, y1 - y0);
    // Outward: the section runs counter-clockwise seen from +x.
    const n = [0, (z1 - z0) / length, -(y1 - y0) / length];
    face([[-half, y0, z0], [-half, y1, z1], [half, y1, z1], [half, y0, z0]], n);
  }
  face(section.map(([y, z]) => [half, y, z]), [1, 0, 0]);
  face(section.map(([y, z]) => [-half, y, z]).reverse(), [-1, 0, 0]);
  const POSITION = bin.floats(position, 'VEC3');
  return { POSITION, NORMAL: bin.floats(normal, 'VEC3'), indices: bin.indices(index) };
}

function glass(ior, dispersion) {
  return {
    name: `ior ${ior}, dispersion ${dispersion}`,
    pbrMetallicRoughness: { baseColorFactor: [1, 1, 1, 1], metallicFactor: 0, roughnessFactor: 0 },
    extensions: {
      KHR_materials_transmission: { transmissionFactor: 1 },
      KHR_materials_volume: { thicknessFactor: 0.6 },
      KHR_materials_ior: { ior },
      KHR_materials_dispersion: { dispersion },
    },
  };
}

/** The .glb bytes of prisms at `grid` ([{ ior, dispersion, x, y }]). */
export function glb(grid) {
  const bin = new Bin();
  const wall = backdrop(bin);
  const shape = prism(bin);
  // glTF's materials, meshes and nodes: objects of several shapes.
  /** @type {object[]} */
  const materials = [{ name: 'backdrop', pbrMetallicRoughness: { baseColorFactor: [1, 1, 1, 1], metallicFactor: 0, roughnessFactor: 1 }, extensions: { KHR_materials_unlit: {} } }];
  /** @type {object[]} */
  const meshes = [wall];
  /** @type {object[]} */
  const nodes = [{ name: 'backdrop', mesh: 0 }];
  for (const { ior, dispersion, x, y } of grid) {
    materials.push(glass(ior, dispersion));
    meshes.push({
      primitives: [{ attributes: { POSITION: shape.POSITION, NORMAL: shape.NORMAL }, indices: shape.indices, material: materials.length - 1 }],
    });
    nodes.push({ name: `prism ${materials.length - 1}`, mesh: meshes.length - 1, translation: [x, y, 0] });
  }
  nodes.push({ name: 'camera', camera: 0, translation: [0, 0, 9] });
  const json = {
    asset: { version: '2.0', generator: 'specgen packages/specgen-three/test/make-prisms.mjs' },
    extensionsUsed: ['KHR_materials_unlit', 'KHR_materials_transmission', 'KHR_materials_volume', 'KHR_materials_ior', 'KHR_materials_dispersion'],
    scene: 0,
    scenes: [{ nodes: nodes.map((_, i) => i) }],
    nodes,
    cameras: [{ type: 'perspective', perspective: { yfov: (35 * Math.PI) / 180, aspectRatio: 1, znear: 0.1, zfar: 50 } }],
    meshes,
    materials,
    accessors: bin.accessors,
    bufferViews: bin.views,
    buffers: [{ byteLength: bin.length }],
  };
  const text = Buffer.from(JSON.stringify(json));
  const jsonChunk = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const binChunk = Buffer.concat(bin.parts);
  const header = (length, type) => {
    const h = Buffer.alloc(8);
    h.writeUInt32LE(length, 0);
    h.writeUInt32LE(type, 4);
    return h;
  };
  const total = 12 + 8 + jsonChunk.length + 8 + binChunk.length;
  const start = Buffer.alloc(12);
  start.write('glTF', 0, 'ascii');
  start.writeUInt32LE(2, 4);
  start.writeUInt32LE(total, 8);
  return Buffer.concat([start, header(jsonChunk.length, 0x4e4f534a), jsonChunk, header(binChunk.length, 0x004e4942), binChunk]);
}

export const MODELS = {
  'prisms.glb': IORS.flatMap((ior, row) =>
    DISPERSIONS.map((dispersion, column) => ({ ior, dispersion, x: (column - 1) * 1.9, y: (1 - row) * 1.15 })),
  ),
  'prism.glb': [{ ior: 1.6, dispersion: 3, x: 0, y: 0 }],
};

if (import.meta.url === `file://${process.argv[1]}`) {
  const check = process.argv.includes('--check');
  let stale = false;
  for (const [name, grid] of Object.entries(MODELS)) {
    const path = new URL(name, import.meta.url);
    const bytes = glb(grid);
    if (!check) writeFileSync(path, bytes);
    else if (!bytes.equals(readFileSync(path))) {
      console.error(`${name} differs from what make-prisms.mjs writes: run node packages/specgen-three/test/make-prisms.mjs`);
      stale = true;
    }
  }
  process.exit(stale ? 1 : 0);
}
