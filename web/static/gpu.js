// @ts-check
// The two renderers of the playground. Both compile the constants and helpers
// specgen emits (WGSL for WebGPU, GLSL ES 3.00 for WebGL2) into one fragment
// shader that, per pixel and per sample n, takes the IOR from the emitted
// helper, deflects the ray through the prism by that IOR, fetches the
// background where it lands and combines the N fetches with the emitted
// combination (the K_n, clamped at 0). Frames of a temporal sequence are
// accumulated into a float target, by default as an engine's TAA does: each
// pixel draws its own set, (frame + tile[y % H][x % W]) % M with the library's
// interleave tile, into a target of its own, and a resolve pass keeps an
// exponential history clipped toward each pixel's 3x3 neighbourhood in YCoCg
// (specgen::judge::taa's model, the picture wrapped at its edges); or, with
// `box`, as a running average of frames 0 .. M-1, the whole screen drawing
// one set per frame.
//
// Inputs (all RGBA float textures, read texel by texel):
//   background: linear sRGB, rows repeat across the width;
//   view:       per pixel, x = where the undeflected ray meets the background
//               (pixels along the row), y = the prism's deflection per unit of
//               (n - 1), 0 off the glass;
//   previous:   the running average so far;
//   tile:       the interleave tile, one offset per texel (x).
// Uniforms: ior, abbe (or glTF dispersion), frame, weight = 1 / (frame + 1),
// linear (1: mix the two nearest texels, as the verification bench does),
// sets (M), per_pixel (1: draw each pixel's own set and write the frame
// alone, for the resolve pass).

// The vertex stage of every WGSL pass: one triangle that covers the screen.
const fullscreenVertex = (name) => `@vertex
fn ${name}(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corners = array<vec2<f32>, 3>(vec2<f32>(-1.0, -1.0), vec2<f32>(3.0, -1.0), vec2<f32>(-1.0, 3.0));
    return vec4<f32>(corners[i], 0.0, 1.0);
}`;

const WGSL_MAIN = (n, framed, gltf) => `
struct Params {
    ior: f32,
    dispersion: f32,
    frame: u32,
    weight: f32,
    linear: u32,
    row_width: u32,
    sets: u32,
    per_pixel: u32,
};
@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var background: texture_2d<f32>;
@group(0) @binding(2) var view: texture_2d<f32>;
@group(0) @binding(3) var previous: texture_2d<f32>;
@group(0) @binding(4) var tile: texture_2d<f32>;

${fullscreenVertex("playground_vertex")}

// Background rows repeat every row_width texels; rows wider than the
// texture are folded into consecutive texture rows.
fn playground_texel(x: i32, y: i32) -> vec3<f32> {
    let row = i32(P.row_width);
    let w = i32(textureDimensions(background).x);
    let pieces = (row + w - 1) / w;
    let wrapped = ((x % row) + row) % row;
    return textureLoad(background, vec2<i32>(wrapped % w, y * pieces + wrapped / w), 0).rgb;
}

fn playground_fetch(p: f32, y: i32) -> vec3<f32> {
    if (P.linear == 0u) {
        return playground_texel(i32(floor(p)), y);
    }
    let t = p - 0.5;
    let i = floor(t);
    let a = playground_texel(i32(i), y);
    let b = playground_texel(i32(i) + 1, y);
    return a + (b - a) * (t - i);
}

@fragment
fn playground_fragment(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let xy = vec2<i32>(position.xy);
    let v = textureLoad(view, xy, 0);
    var frame_set = P.frame;
    if (P.per_pixel == 1u) {
        let size = vec2<i32>(textureDimensions(tile));
        let t = u32(textureLoad(tile, vec2<i32>(xy.x % size.x, xy.y % size.y), 0).x);
        frame_set = (P.frame % P.sets + t) % P.sets;
    }
    var s: array<vec3<f32>, ${n}>;
    for (var n = 0u; n < ${n}u; n++) {
        let ior_n = ${gltf ? 'specgen_ior_gltf' : 'specgen_ior'}(P.ior, P.dispersion, ${framed ? 'frame_set, ' : ''}n);
        s[n] = playground_fetch(v.x + v.y * (ior_n - 1.0), xy.y);
    }
    let c = specgen_combine(${framed ? 'frame_set, ' : ''}s);
    if (P.per_pixel == 1u) {
        return vec4<f32>(c, 1.0);
    }
    let before = textureLoad(previous, xy, 0).rgb;
    return vec4<f32>(before + (c - before) * P.weight, 1.0);
}
`;

// The TAA resolve (specgen::judge::taa::History): the history rectified by
// variance clipping against the current frame's 3x3 neighbourhood (wrapped at
// the picture's edges) in YCoCg, moved toward the mean mu until it lies within
// mu +- gamma sigma, then mixed with the current frame by alpha. On the first
// frame the history is the frame itself. sigma is the neighbourhood's
// population standard deviation, sqrt(mean((q - mu)^2)): the model's
// sqrt(mean(q^2) - mu^2), summed about the mean so that f32 keeps it where a
// channel hardly varies (luma often does: 0.25 - 0.25 leaves nothing of a
// variance of 1e-7 in f32).
const WGSL_RESOLVE = `
struct Resolve {
    alpha: f32,
    gamma: f32,
    first: u32,
    pad: u32,
};
@group(0) @binding(0) var<uniform> R: Resolve;
@group(0) @binding(1) var current: texture_2d<f32>;
@group(0) @binding(2) var history: texture_2d<f32>;

${fullscreenVertex("resolve_vertex")}

fn to_ycocg(c: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}

fn from_ycocg(v: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(v.x + v.y - v.z, v.x + v.z, v.x - v.y - v.z);
}

@fragment
fn resolve_fragment(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(current));
    let xy = vec2<i32>(position.xy);
    var cells: array<vec3<f32>, 9>;
    var sum = vec3<f32>(0.0);
    for (var i = 0; i < 9; i++) {
        let q = to_ycocg(textureLoad(current, (xy + vec2<i32>(i % 3 - 1, i / 3 - 1) + size) % size, 0).rgb);
        cells[i] = q;
        sum += q;
    }
    let mean = sum / 9.0;
    var squares = vec3<f32>(0.0);
    for (var i = 0; i < 9; i++) {
        let e = cells[i] - mean;
        squares += e * e;
    }
    let c = textureLoad(current, xy, 0).rgb;
    var h = c;
    if (R.first == 0u) {
        h = textureLoad(history, xy, 0).rgb;
    }
    let extent = R.gamma * sqrt(squares / 9.0);
    var y = to_ycocg(h);
    let d = abs(y - mean);
    // How many extents the history lies from the mean along its worst
    // channel (a channel at the mean counts 0); beyond 1 it is pulled back.
    let r = select(d / max(extent, vec3<f32>(1e-30)), vec3<f32>(0.0), d == vec3<f32>(0.0));
    let reach = max(r.x, max(r.y, r.z));
    if (reach > 1.0) {
        y = mean + (y - mean) / reach;
    }
    h = from_ycocg(y);
    return vec4<f32>((1.0 - R.alpha) * h + R.alpha * c, 1.0);
}
`;

const WGSL_DISPLAY = `
@group(0) @binding(0) var image: texture_2d<f32>;
// The working space to linear sRGB.
@group(0) @binding(1) var<uniform> to_srgb: mat3x3<f32>;

${fullscreenVertex("display_vertex")}

fn encode(v: f32) -> f32 {
    let c = clamp(v, 0.0, 1.0);
    return select(1.055 * pow(c, 1.0 / 2.4) - 0.055, 12.92 * c, c <= 0.0031308);
}

@fragment
fn display_fragment(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let c = to_srgb * textureLoad(image, vec2<i32>(position.xy), 0).rgb;
    return vec4<f32>(encode(c.r), encode(c.g), encode(c.b), 1.0);
}
`;

const GLSL_HEAD = `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
`;

const GLSL_MAIN = (n, framed, gltf) => `
uniform float uIor;
uniform float uDispersion;
uniform int uFrame;
uniform float uWeight;
uniform int uLinear;
uniform int uRowWidth;
uniform int uSets;
uniform int uPerPixel;
uniform sampler2D uBackground;
uniform sampler2D uView;
uniform sampler2D uPrevious;
uniform sampler2D uTile;
out vec4 outColour;

// Background rows repeat every uRowWidth texels; rows wider than the
// texture are folded into consecutive texture rows.
vec3 playgroundTexel(int x, int y) {
    int w = textureSize(uBackground, 0).x;
    int pieces = (uRowWidth + w - 1) / w;
    int wrapped = x - uRowWidth * int(floor(float(x) / float(uRowWidth)));
    return texelFetch(uBackground, ivec2(wrapped % w, y * pieces + wrapped / w), 0).rgb;
}

vec3 playgroundFetch(float p, int y) {
    if (uLinear == 0) {
        return playgroundTexel(int(floor(p)), y);
    }
    float t = p - 0.5;
    float i = floor(t);
    vec3 a = playgroundTexel(int(i), y);
    vec3 b = playgroundTexel(int(i) + 1, y);
    return a + (b - a) * (t - i);
}

void main() {
    // Row y of every texture is drawn at gl_FragCoord.y = y, so a read-back
    // row is the model's row; the display pass turns the picture upright.
    ivec2 xy = ivec2(gl_FragCoord.xy);
    vec4 v = texelFetch(uView, xy, 0);
    int frameSet = uFrame;
    if (uPerPixel == 1) {
        ivec2 size = textureSize(uTile, 0);
        int t = int(texelFetch(uTile, ivec2(xy.x % size.x, xy.y % size.y), 0).x);
        frameSet = (uFrame % uSets + t) % uSets;
    }
    vec3 s[${n}];
    for (int n = 0; n < ${n}; n++) {
        float iorN = ${gltf ? 'specgenIorGltf' : 'specgenIor'}(uIor, uDispersion, ${framed ? 'frameSet, ' : ''}n);
        s[n] = playgroundFetch(v.x + v.y * (iorN - 1.0), xy.y);
    }
    vec3 c = specgenCombine(${framed ? 'frameSet, ' : ''}s);
    if (uPerPixel == 1) {
        outColour = vec4(c, 1.0);
        return;
    }
    vec3 before = texelFetch(uPrevious, xy, 0).rgb;
    outColour = vec4(before + (c - before) * uWeight, 1.0);
}
`;

const GLSL_VERTEX = `#version 300 es
void main() {
    vec2 corners[3] = vec2[](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
    gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
}
`;

// The same resolve as WGSL_RESOLVE (sigma summed about the mean likewise).
const GLSL_RESOLVE = GLSL_HEAD + `
uniform float uAlpha;
uniform float uGamma;
uniform int uFirst;
uniform sampler2D uCurrent;
uniform sampler2D uHistory;
out vec4 outColour;
vec3 toYcocg(vec3 c) {
    return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}
vec3 fromYcocg(vec3 v) {
    return vec3(v.x + v.y - v.z, v.x + v.z, v.x - v.y - v.z);
}
void main() {
    ivec2 size = textureSize(uCurrent, 0);
    ivec2 xy = ivec2(gl_FragCoord.xy);
    vec3 cells[9];
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 9; i++) {
        vec3 q = toYcocg(texelFetch(uCurrent, (xy + ivec2(i % 3 - 1, i / 3 - 1) + size) % size, 0).rgb);
        cells[i] = q;
        sum += q;
    }
    vec3 mean = sum / 9.0;
    vec3 squares = vec3(0.0);
    for (int i = 0; i < 9; i++) {
        vec3 e = cells[i] - mean;
        squares += e * e;
    }
    vec3 c = texelFetch(uCurrent, xy, 0).rgb;
    vec3 h = uFirst == 1 ? c : texelFetch(uHistory, xy, 0).rgb;
    vec3 extent = uGamma * sqrt(squares / 9.0);
    vec3 y = toYcocg(h);
    vec3 d = abs(y - mean);
    vec3 r = mix(d / max(extent, vec3(1e-30)), vec3(0.0), equal(d, vec3(0.0)));
    float reach = max(r.x, max(r.y, r.z));
    if (reach > 1.0) {
        y = mean + (y - mean) / reach;
    }
    h = fromYcocg(y);
    outColour = vec4((1.0 - uAlpha) * h + uAlpha * c, 1.0);
}
`;

const GLSL_DISPLAY = GLSL_HEAD + `
uniform sampler2D uImage;
uniform mat3 uToSrgb;  // the working space to linear sRGB
out vec4 outColour;
float encode(float v) {
    float c = clamp(v, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}
void main() {
    ivec2 size = textureSize(uImage, 0);
    ivec2 xy = ivec2(gl_FragCoord.xy);
    vec3 c = uToSrgb * texelFetch(uImage, ivec2(xy.x, size.y - 1 - xy.y), 0).rgb;
    outColour = vec4(encode(c.r), encode(c.g), encode(c.b), 1.0);
}
`;

/** A row-major 3 × 3 identity: the display matrix of linear sRGB. */
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/**
 * The texture size that holds `height` rows `rowWidth` wide, folded as the
 * library folds them into textures at most `maxWidth` wide.
 * @param {number} rowWidth
 * @param {number} height
 * @param {number} maxWidth
 * @returns {[number, number]}
 */
function folded(rowWidth, height, maxWidth) {
  const w = Math.min(rowWidth, maxWidth);
  return [w, height * Math.ceil(rowWidth / w)];
}

/** @typedef {import('./types.js').LayoutLimits} LayoutLimits */

/**
 * The refraction a frame is drawn with: the medium's IOR and its dispersion
 * (glTF's `dispersion` when `gltf`, else the Abbe number).
 * @typedef {object} Optics
 * @property {number} ior
 * @property {number} dispersion
 * @property {boolean} gltf
 */

/**
 * How frames are accumulated: TAA (per-pixel sets of `sets`, the history's
 * weight `alpha`, its clip box `gamma`) or the running box average.
 * @typedef {object} Accumulation
 * @property {boolean} taa
 * @property {number} alpha
 * @property {number} gamma
 * @property {number} sets
 */

/**
 * The interleave tile: `width` × `height` offsets, one per texel.
 * @typedef {{ width: number, height: number, texels: Float32Array }} Tile
 */

/**
 * A scene's textures (`T`: each backend's texture) and sizes.
 * @template T
 * @typedef {object} SceneOf
 * @property {number} width
 * @property {number} height
 * @property {number} rowWidth
 * @property {T} background
 * @property {T} view
 * @property {T} tile
 * @property {[T, T]} targets the running picture, drawn into alternately
 * @property {T} current the frame being drawn, under TAA
 * @property {number} latest which of `targets` holds the picture
 * @property {Float32Array} [toSrgb] the display matrix, row-major
 */

/** @typedef {SceneOf<any>} Scene */

/**
 * What the page asks of a renderer; WebGpuRenderer and WebGl2Renderer
 * implement it, each on its own interface to the GPU.
 * @typedef {object} Renderer
 * @property {'webgpu' | 'webgl2'} name the backend, a key of Limits
 * @property {string} adapter the adapter's or renderer's own description
 * @property {boolean} software whether it rasterises on the CPU
 * @property {(constants: string, n: number, framed: boolean, gltf: boolean, data?: Uint8Array | null) => Promise<void>} program
 *   compile the emitted code (`constants`; the buffer form with `data`, the
 *   table's bytes) into the page's shader; throws ShaderError
 * @property {(rowWidth: number, height: number, background: Float32Array, width: number, view: Float32Array, tile: Tile) => Scene} scene
 *   make a scene: the background rows `rowWidth` wide, the view and the tile
 * @property {(scene: Scene | null) => void} destroy free a scene's textures
 * @property {(scene: Scene, optics: Optics, first: number, count: number, linear: boolean, how: Accumulation) => void} frames
 *   accumulate frames `first` .. `first + count - 1` of the sequence
 * @property {(scene: Scene, canvas: HTMLCanvasElement) => Promise<void> | void} show
 *   show the picture on `canvas`, sRGB-encoded
 * @property {() => Promise<void>} finish wait for the GPU's work
 * @property {(scene: Scene) => Promise<Float32Array>} read the picture, RGBA f32, rows from the top
 * @property {() => void} release drop the device on purpose
 * @property {() => void} lose lose the device as a driver reset would
 */

/** A shader that failed to compile, with the compiler's words. */
export class ShaderError extends Error {}

/**
 * What a software rasteriser takes, measured on SwiftShader, 512 × 512: a
 * frame costs about `secondsPerFrame` plus `secondsPerMatrix` for each
 * matrix of the table in constants, or `secondsPerBufferSample` for each
 * sample of a frame in the buffer form. A live render estimated past
 * `budgetSeconds` is refused before any work, and on WebGL2, which draws on
 * the page's own thread, so is a frame estimated past `frameSeconds`.
 * @typedef {object} SoftwareLimits
 * @property {number} secondsPerFrame
 * @property {number} secondsPerMatrix
 * @property {number} secondsPerBufferSample
 * @property {number} budgetSeconds
 * @property {number} [frameSeconds]
 */

/**
 * What one backend's shader compiler takes: the table's N × frames matrices
 * are one constant array, and past `matrices` the compile fails, so past it
 * the page compiles the buffer form (specgen::emit::buffer's, as `--layout
 * buffer` writes it) instead.
 * @typedef {object} BackendLimits
 * @property {string} compiler
 * @property {number} matrices
 * @property {SoftwareLimits} software
 */

/** @typedef {{ webgpu: BackendLimits, webgl2: BackendLimits }} Limits */

/**
 * Each backend's limits, with the compilers' from the library
 * (`Playground.layoutLimits()`, measured in Chromium 156; see
 * docs/playground.md, "Limits").
 * @param {LayoutLimits} layout
 * @returns {Limits}
 */
export function limitsOf(layout) {
  const software = { secondsPerFrame: 0.2, secondsPerMatrix: 0.0026, secondsPerBufferSample: 0.025, budgetSeconds: 20 };
  return {
    webgpu: {
      compiler: "Chromium's WebGPU shader compiler (Tint: 65536 bytes per array, 48 per mat3x3<f32>)",
      matrices: layout.constantMatrices.webgpu,
      software,
    },
    webgl2: {
      compiler: "Chromium's WebGL2 shader compiler (ANGLE: 65536 bytes per array, 36 per mat3)",
      matrices: layout.constantMatrices.webgl2,
      software: { ...software, frameSeconds: 2 },
    },
  };
}

/** Whether an adapter or renderer string names a CPU rasteriser. */
function isSoftware(text) {
  return /swiftshader|llvmpipe|softpipe|software|basic render driver|warp/i.test(text ?? '');
}

// ---------------------------------------------------------------- WebGPU

/** @implements {Renderer} */
export class WebGpuRenderer {
  /**
   * A renderer on the browser's WebGPU, or null without one. `onLost(which,
   * why)` is called once if the device is lost later.
   * @param {(which: string, why: string) => void} onLost
   * @param {LayoutLimits} layout the library's texture layout
   * @returns {Promise<WebGpuRenderer | null>}
   */
  static async create(onLost, layout) {
    if (!navigator.gpu) return null;
    const adapter = await navigator.gpu.requestAdapter();
    if (!adapter) return null;
    const device = await adapter.requestDevice();
    const info = /** @type {Partial<GPUAdapterInfo>} */ (adapter.info ?? {});
    const described = [info.vendor, info.architecture, info.device, info.description].filter(Boolean).join(' ');
    return new WebGpuRenderer(device, described, onLost, layout);
  }

  /**
   * @param {GPUDevice} device
   * @param {string} adapter
   * @param {(which: string, why: string) => void} onLost
   * @param {LayoutLimits} layout
   */
  constructor(device, adapter, onLost, layout) {
    /** @type {'webgpu'} */
    this.name = 'webgpu';
    this.textureLayout = layout;
    this.device = device;
    this.adapter = adapter || 'the WebGPU adapter';
    this.software = isSoftware(adapter) || (adapter ?? '').includes('swiftshader');
    this.released = false;
    device.lost.then((info) => {
      if (!this.released) onLost('WebGPU', info.message || info.reason || 'no reason given');
    });
    // The picture is drawn into a texture and copied onto a 2D canvas rather
    // than presented through a WebGPU canvas: headless Chromium on
    // SwiftShader fails every later GPU callback once a WebGPU canvas has
    // presented, and one 1 MB copy per shown frame costs little.
    /** @type {GPUTextureFormat} */
    this.format = 'rgba8unorm';
    /**
     * @param {number} binding
     * @returns {GPUBindGroupLayoutEntry}
     */
    const tex = (binding) => ({
      binding,
      visibility: GPUShaderStage.FRAGMENT,
      texture: { sampleType: 'unfilterable-float' },
    });
    this.layout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
        tex(1), tex(2), tex(3), tex(4),
      ],
    });
    this.resolveLayout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
        tex(1), tex(2),
      ],
    });
    const resolve = device.createShaderModule({ code: WGSL_RESOLVE });
    this.resolve = device.createRenderPipeline({
      layout: device.createPipelineLayout({ bindGroupLayouts: [this.resolveLayout] }),
      vertex: { module: resolve, entryPoint: 'resolve_vertex' },
      fragment: { module: resolve, entryPoint: 'resolve_fragment', targets: [{ format: 'rgba32float' }] },
    });
    this.resolveUniforms = device.createBuffer({ size: 16, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.dataLayout = device.createBindGroupLayout({
      entries: [{ binding: 0, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'read-only-storage' } }],
    });
    this.displayLayout = device.createBindGroupLayout({
      entries: [tex(0), { binding: 1, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } }],
    });
    this.displayUniforms = device.createBuffer({ size: 48, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    const display = device.createShaderModule({ code: WGSL_DISPLAY });
    this.display = device.createRenderPipeline({
      layout: device.createPipelineLayout({ bindGroupLayouts: [this.displayLayout] }),
      vertex: { module: display, entryPoint: 'display_vertex' },
      fragment: { module: display, entryPoint: 'display_fragment', targets: [{ format: this.format }] },
    });
    this.uniforms = device.createBuffer({ size: 32, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.pipeline = null;
    this.code = null;
  }

  /**
   * Compile `constants` (the emitted WGSL) with the page's shader. With
   * `data` (the table's bytes), `constants` is the buffer form, and the data
   * goes into a storage buffer bound as group 1 (the emitted group 0 is the
   * page's).
   */
  async program(constants, n, framed, gltf, data = null) {
    this.setData(data);
    const code = (data ? constants.replace('@group(0) @binding(0) var<storage', '@group(1) @binding(0) var<storage') : constants) +
      WGSL_MAIN(n, framed, gltf);
    if (code === this.code) return;
    const device = this.device;
    device.pushErrorScope('validation');
    const module = device.createShaderModule({ code });
    const info = await module.getCompilationInfo();
    const errors = info.messages.filter((m) => m.type === 'error');
    if (errors.length) {
      await device.popErrorScope();
      throw new ShaderError(errors.map((m) => `${m.lineNum}:${m.linePos} ${m.message}`).join('; '));
    }
    const pipeline = device.createRenderPipeline({
      layout: device.createPipelineLayout({ bindGroupLayouts: data ? [this.layout, this.dataLayout] : [this.layout] }),
      vertex: { module, entryPoint: 'playground_vertex' },
      fragment: { module, entryPoint: 'playground_fragment', targets: [{ format: 'rgba32float' }] },
    });
    const error = await device.popErrorScope();
    if (error) throw new ShaderError(error.message);
    this.pipeline = pipeline;
    this.code = code;
  }

  /** The buffer form's storage buffer and its bind group, or none. */
  setData(data) {
    if (this.dataBuffer) this.dataBuffer.destroy();
    this.dataBuffer = null;
    this.dataGroup = null;
    if (!data) return;
    const device = this.device;
    this.dataBuffer = device.createBuffer({ size: data.byteLength, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(this.dataBuffer, 0, data);
    this.dataGroup = device.createBindGroup({
      layout: this.dataLayout,
      entries: [{ binding: 0, resource: { buffer: this.dataBuffer } }],
    });
  }

  texture(width, height, data, usage = 0) {
    const t = this.device.createTexture({
      size: [width, height],
      format: 'rgba32float',
      usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | usage,
    });
    if (data) {
      this.device.queue.writeTexture({ texture: t }, data, { bytesPerRow: width * 16 }, [width, height]);
    }
    return t;
  }

  /**
   * A scene: the background (rows `rowWidth` wide, folded as the library
   * folds them), view and interleave tile (`{ width, height, texels }`)
   * textures, two float targets (the picture) and one for the current frame
   * under TAA.
   */
  /**
   * @param {number} rowWidth
   * @param {number} height
   * @param {Float32Array} background
   * @param {number} width
   * @param {Float32Array} view
   * @param {Tile} tile
   * @returns {SceneOf<GPUTexture>}
   */
  scene(rowWidth, height, background, width, view, tile) {
    const target = GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC;
    const [w, h] = folded(rowWidth, height, this.textureLayout.maxTextureWidth);
    return {
      width,
      height,
      rowWidth,
      background: this.texture(w, h, background),
      view: this.texture(width, height, view),
      tile: this.texture(tile.width, tile.height, tile.texels),
      targets: [this.texture(width, height, null, target), this.texture(width, height, null, target)],
      current: this.texture(width, height, null, target),
      latest: 0,
    };
  }

  destroy(scene) {
    if (!scene) return;
    for (const t of [scene.background, scene.view, scene.tile, ...scene.targets, scene.current]) t.destroy();
  }

  /**
   * Accumulate frames `first` .. `first + count - 1` of the sequence, as
   * `how` says: `{ taa, alpha, gamma, sets }` (TAA when `taa`, else the
   * running box average).
   */
  frames(scene, optics, first, count, linear, how) {
    const device = this.device;
    for (let f = first; f < first + count; f++) {
      const values = new ArrayBuffer(32);
      const floats = new Float32Array(values);
      const ints = new Uint32Array(values);
      floats[0] = optics.ior;
      floats[1] = optics.dispersion;
      ints[2] = f;
      floats[3] = 1 / (f + 1);
      ints[4] = linear ? 1 : 0;
      ints[5] = scene.rowWidth;
      ints[6] = how.sets;
      ints[7] = how.taa ? 1 : 0;
      device.queue.writeBuffer(this.uniforms, 0, values);
      const from = scene.targets[scene.latest];
      const to = scene.targets[1 - scene.latest];
      const group = device.createBindGroup({
        layout: this.layout,
        entries: [
          { binding: 0, resource: { buffer: this.uniforms } },
          { binding: 1, resource: scene.background.createView() },
          { binding: 2, resource: scene.view.createView() },
          { binding: 3, resource: from.createView() },
          { binding: 4, resource: scene.tile.createView() },
        ],
      });
      const encoder = device.createCommandEncoder();
      const pass = encoder.beginRenderPass({
        colorAttachments: [{ view: (how.taa ? scene.current : to).createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
      });
      pass.setPipeline(this.pipeline);
      pass.setBindGroup(0, group);
      if (this.dataGroup) pass.setBindGroup(1, this.dataGroup);
      pass.draw(3);
      pass.end();
      if (how.taa) {
        const resolveValues = new ArrayBuffer(16);
        const resolveFloats = new Float32Array(resolveValues);
        resolveFloats[0] = how.alpha;
        resolveFloats[1] = how.gamma;
        new Uint32Array(resolveValues)[2] = f === 0 ? 1 : 0;
        device.queue.writeBuffer(this.resolveUniforms, 0, resolveValues);
        const resolveGroup = device.createBindGroup({
          layout: this.resolveLayout,
          entries: [
            { binding: 0, resource: { buffer: this.resolveUniforms } },
            { binding: 1, resource: scene.current.createView() },
            { binding: 2, resource: from.createView() },
          ],
        });
        const resolvePass = encoder.beginRenderPass({
          colorAttachments: [{ view: to.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
        });
        resolvePass.setPipeline(this.resolve);
        resolvePass.setBindGroup(0, resolveGroup);
        resolvePass.draw(3);
        resolvePass.end();
      }
      device.queue.submit([encoder.finish()]);
      scene.latest = 1 - scene.latest;
    }
  }

  /** Drop the device on purpose (another backend was asked for). */
  release() {
    this.released = true;
    this.device.destroy();
  }

  /** Lose the device as a driver reset would. */
  lose() {
    this.device.destroy();
  }

  /** Show the running average on `canvas` (sRGB-encoded on the GPU). */
  async show(scene, canvas) {
    const device = this.device;
    const { width, height } = scene;
    if (!this.shown || this.shown.width !== width || this.shown.height !== height) {
      if (this.shown) this.shown.destroy();
      this.shown = device.createTexture({
        size: [width, height],
        format: this.format,
        usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
      });
    }
    // mat3x3<f32> in a uniform buffer: three columns, each padded to four floats.
    const m = scene.toSrgb ?? IDENTITY;
    const columns = new Float32Array(12);
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) columns[4 * c + r] = m[3 * r + c];
    device.queue.writeBuffer(this.displayUniforms, 0, columns);
    const group = device.createBindGroup({
      layout: this.displayLayout,
      entries: [
        { binding: 0, resource: scene.targets[scene.latest].createView() },
        { binding: 1, resource: { buffer: this.displayUniforms } },
      ],
    });
    const encoder = device.createCommandEncoder();
    const pass = encoder.beginRenderPass({
      colorAttachments: [{ view: this.shown.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
    });
    pass.setPipeline(this.display);
    pass.setBindGroup(0, group);
    pass.draw(3);
    pass.end();
    const bytesPerRow = Math.ceil((width * 4) / 256) * 256;
    const buffer = device.createBuffer({ size: bytesPerRow * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    encoder.copyTextureToBuffer({ texture: this.shown }, { buffer, bytesPerRow }, [width, height]);
    device.queue.submit([encoder.finish()]);
    await buffer.mapAsync(GPUMapMode.READ);
    const rows = new Uint8Array(buffer.getMappedRange());
    const pixels = new Uint8ClampedArray(width * height * 4);
    for (let y = 0; y < height; y++) {
      pixels.set(rows.subarray(y * bytesPerRow, y * bytesPerRow + width * 4), y * width * 4);
    }
    buffer.unmap();
    buffer.destroy();
    canvas.width = width;
    canvas.height = height;
    canvas.getContext('2d').putImageData(new ImageData(pixels, width, height), 0, 0);
  }

  async finish() {
    await this.device.queue.onSubmittedWorkDone();
  }

  /** The running average, RGBA f32, rows from the top. */
  async read(scene) {
    const bytesPerRow = scene.width * 16;
    const buffer = this.device.createBuffer({
      size: bytesPerRow * scene.height,
      usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ,
    });
    const encoder = this.device.createCommandEncoder();
    encoder.copyTextureToBuffer(
      { texture: scene.targets[scene.latest] },
      { buffer, bytesPerRow },
      [scene.width, scene.height],
    );
    this.device.queue.submit([encoder.finish()]);
    await buffer.mapAsync(GPUMapMode.READ);
    const out = new Float32Array(buffer.getMappedRange().slice(0));
    buffer.unmap();
    buffer.destroy();
    return out;
  }
}

// ---------------------------------------------------------------- WebGL2

/** @implements {Renderer} */
export class WebGl2Renderer {
  /**
   * A renderer on a WebGL2 context of its own canvas (the picture is copied
   * onto the page's 2D canvas), or null without WebGL2.
   * @param {(which: string, why: string) => void} onLost
   * @param {LayoutLimits} layout the library's texture layout
   * @returns {WebGl2Renderer | null}
   */
  static create(onLost, layout) {
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 512;
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
    if (!gl) return null;
    if (!gl.getExtension('EXT_color_buffer_float')) {
      throw new Error('this browser\'s WebGL2 cannot draw into float targets (EXT_color_buffer_float)');
    }
    return new WebGl2Renderer(canvas, gl, onLost, layout);
  }

  /**
   * @param {HTMLCanvasElement} canvas
   * @param {WebGL2RenderingContext} gl
   * @param {(which: string, why: string) => void} onLost
   * @param {LayoutLimits} layout
   */
  constructor(canvas, gl, onLost, layout) {
    /** @type {'webgl2'} */
    this.name = 'webgl2';
    this.textureLayout = layout;
    this.canvas = canvas;
    this.gl = gl;
    this.released = false;
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    this.adapter = gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER) || 'the WebGL2 renderer';
    this.software = isSoftware(this.adapter);
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      if (!this.released) onLost('WebGL2', 'context lost');
    });
    this.vertex = this.compile(gl.VERTEX_SHADER, GLSL_VERTEX);
    this.display = this.link(this.compile(gl.FRAGMENT_SHADER, GLSL_DISPLAY));
    this.resolve = this.link(this.compile(gl.FRAGMENT_SHADER, GLSL_RESOLVE));
    this.vao = gl.createVertexArray();
    this.framebuffer = gl.createFramebuffer();
    this.program_ = null;
    this.code = null;
  }

  compile(type, source) {
    const gl = this.gl;
    const shader = gl.createShader(type);
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(shader);
      gl.deleteShader(shader);
      throw new ShaderError(log);
    }
    return shader;
  }

  link(fragment) {
    const gl = this.gl;
    const program = gl.createProgram();
    gl.attachShader(program, this.vertex);
    gl.attachShader(program, fragment);
    gl.linkProgram(program);
    gl.deleteShader(fragment);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const log = gl.getProgramInfoLog(program);
      gl.deleteProgram(program);
      throw new ShaderError(log);
    }
    return program;
  }

  /**
   * Compile `constants` (the emitted GLSL) with the page's shader. With
   * `data` (the table's bytes), `constants` is the buffer form, and the data
   * goes into an RGBA32F texture, rows of the library's `texelsPerRow` texels.
   */
  async program(constants, n, framed, gltf, data = null) {
    const gl = this.gl;
    if (this.dataTexture) gl.deleteTexture(this.dataTexture);
    this.dataTexture = null;
    if (data) {
      const floats = new Float32Array(data.buffer, data.byteOffset, data.byteLength / 4);
      this.dataTexture = this.texture(this.textureLayout.texelsPerRow, floats.length / (4 * this.textureLayout.texelsPerRow), floats);
    }
    const code = GLSL_HEAD + constants + GLSL_MAIN(n, framed, gltf);
    if (code === this.code) return;
    const program = this.link(this.compile(this.gl.FRAGMENT_SHADER, code));
    if (this.program_) this.gl.deleteProgram(this.program_);
    this.program_ = program;
    this.code = code;
  }

  texture(width, height, data) {
    const gl = this.gl;
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, data);
    return t;
  }

  /**
   * As WebGpuRenderer.scene.
   * @param {number} rowWidth
   * @param {number} height
   * @param {Float32Array} background
   * @param {number} width
   * @param {Float32Array} view
   * @param {Tile} tile
   * @returns {SceneOf<WebGLTexture>}
   */
  scene(rowWidth, height, background, width, view, tile) {
    const [w, h] = folded(rowWidth, height, this.textureLayout.maxTextureWidth);
    return {
      width,
      height,
      rowWidth,
      background: this.texture(w, h, background),
      view: this.texture(width, height, view),
      tile: this.texture(tile.width, tile.height, tile.texels),
      targets: [this.texture(width, height, null), this.texture(width, height, null)],
      current: this.texture(width, height, null),
      latest: 0,
    };
  }

  destroy(scene) {
    if (!scene) return;
    for (const t of [scene.background, scene.view, scene.tile, ...scene.targets, scene.current]) this.gl.deleteTexture(t);
  }

  bind(unit, texture, program, name) {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.uniform1i(gl.getUniformLocation(program, name), unit);
  }

  /**
   * As WebGpuRenderer.frames. The page's shader samples units 0-4, the
   * resolve 5 and 6, so that no pass samples the target it draws into.
   */
  frames(scene, optics, first, count, linear, how) {
    const gl = this.gl;
    const p = this.program_;
    const r = this.resolve;
    gl.bindVertexArray(this.vao);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    gl.viewport(0, 0, scene.width, scene.height);
    if (how.taa) {
      gl.useProgram(r);
      gl.uniform1f(gl.getUniformLocation(r, 'uAlpha'), how.alpha);
      gl.uniform1f(gl.getUniformLocation(r, 'uGamma'), how.gamma);
      this.bind(5, scene.current, r, 'uCurrent');
    }
    gl.useProgram(p);
    const at = (name) => gl.getUniformLocation(p, name);
    gl.uniform1f(at('uIor'), optics.ior);
    gl.uniform1f(at('uDispersion'), optics.dispersion);
    gl.uniform1i(at('uLinear'), linear ? 1 : 0);
    gl.uniform1i(at('uRowWidth'), scene.rowWidth);
    gl.uniform1i(at('uSets'), how.sets);
    gl.uniform1i(at('uPerPixel'), how.taa ? 1 : 0);
    this.bind(0, scene.background, p, 'uBackground');
    this.bind(1, scene.view, p, 'uView');
    if (this.dataTexture) this.bind(3, this.dataTexture, p, 'specgenTable');
    this.bind(4, scene.tile, p, 'uTile');
    for (let f = first; f < first + count; f++) {
      const from = scene.targets[scene.latest];
      const to = scene.targets[1 - scene.latest];
      gl.useProgram(p);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, how.taa ? scene.current : to, 0);
      this.bind(2, from, p, 'uPrevious');
      gl.uniform1i(at('uFrame'), f);
      gl.uniform1f(at('uWeight'), 1 / (f + 1));
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      if (how.taa) {
        gl.useProgram(r);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, to, 0);
        this.bind(6, from, r, 'uHistory');
        gl.uniform1i(gl.getUniformLocation(r, 'uFirst'), f === 0 ? 1 : 0);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
      }
      scene.latest = 1 - scene.latest;
    }
    // Leave no target bound to a texture unit it might be drawn into next.
    for (const unit of [2, 5, 6]) {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, null);
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /** Drop the context on purpose (another backend was asked for). */
  release() {
    this.released = true;
    this.gl.getExtension('WEBGL_lose_context')?.loseContext();
  }

  /** Lose the context as a driver reset would. */
  lose() {
    this.gl.getExtension('WEBGL_lose_context')?.loseContext();
  }

  /** Show the running average on `canvas`. */
  show(scene, canvas) {
    const gl = this.gl;
    if (this.canvas.width !== scene.width || this.canvas.height !== scene.height) {
      this.canvas.width = scene.width;
      this.canvas.height = scene.height;
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.useProgram(this.display);
    gl.bindVertexArray(this.vao);
    this.bind(0, scene.targets[scene.latest], this.display, 'uImage');
    // Row-major in, column-major as GLSL takes it: transposed.
    gl.uniformMatrix3fv(gl.getUniformLocation(this.display, 'uToSrgb'), true, scene.toSrgb ?? IDENTITY);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    canvas.width = scene.width;
    canvas.height = scene.height;
    canvas.getContext('2d').drawImage(this.canvas, 0, 0);
  }

  async finish() {
    // A one-pixel read waits for everything drawn so far.
    const gl = this.gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  async read(scene) {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, scene.targets[scene.latest], 0);
    const out = new Float32Array(scene.width * scene.height * 4);
    gl.readPixels(0, 0, scene.width, scene.height, gl.RGBA, gl.FLOAT, out);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return out;
  }
}
