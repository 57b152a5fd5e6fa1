// @ts-check
// The Renderer on WebGPU (gpu.js describes the interface).

import { ShaderError, folded, isSoftware } from './gpu.js';
import { WGSL_DISPLAY, WGSL_MAIN, WGSL_RESOLVE } from './shaders-wgsl.js';
import { drawFrames, showOn } from './webgpu-draw.js';

/** @typedef {import('./gpu.js').Renderer} Renderer */
/** @typedef {import('./gpu.js').Tile} Tile */
/** @template T @typedef {import('./gpu.js').SceneOf<T>} SceneOf */
/** @typedef {import('./types.js').LayoutLimits} LayoutLimits */
/** @typedef {import('./gpu.js').Optics} Optics */
/** @typedef {import('./gpu.js').Accumulation} Accumulation */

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
    /** @type {GPURenderPipeline | null} */
    this.pipeline = null;
    /** @type {string | null} */
    this.code = null;
    /** @type {GPUBuffer | null} */
    this.dataBuffer = null;
    /** @type {GPUBindGroup | null} */
    this.dataGroup = null;
    /** @type {GPUTexture | null} */
    this.shown = null;
  }

  /**
   * Compile `constants` (the emitted WGSL) with the page's shader. With
   * `data` (the table's bytes), `constants` is the buffer form, and the data
   * goes into a storage buffer bound as group 1 (the emitted group 0 is the
   * page's).
   * @param {string} constants
   * @param {number} n
   * @param {boolean} framed
   * @param {boolean} gltf
   * @param {Uint8Array | null} [data]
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

  /**
   * The buffer form's storage buffer and its bind group, or none.
   * @param {Uint8Array | null} data
   */
  setData(data) {
    if (this.dataBuffer) this.dataBuffer.destroy();
    this.dataBuffer = null;
    this.dataGroup = null;
    if (!data) return;
    const device = this.device;
    this.dataBuffer = device.createBuffer({ size: data.byteLength, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(this.dataBuffer, 0, /** @type {Uint8Array<ArrayBuffer>} */ (data));
    this.dataGroup = device.createBindGroup({
      layout: this.dataLayout,
      entries: [{ binding: 0, resource: { buffer: this.dataBuffer } }],
    });
  }

  /**
   * @param {number} width
   * @param {number} height
   * @param {Float32Array | null} data
   * @param {number} [usage]
   */
  texture(width, height, data, usage = 0) {
    const t = this.device.createTexture({
      size: [width, height],
      format: 'rgba32float',
      usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | usage,
    });
    if (data) {
      this.device.queue.writeTexture({ texture: t }, /** @type {Float32Array<ArrayBuffer>} */ (data), { bytesPerRow: width * 16 }, [width, height]);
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

  /** @param {SceneOf<GPUTexture> | null} scene */
  destroy(scene) {
    if (!scene) return;
    for (const t of [scene.background, scene.view, scene.tile, ...scene.targets, scene.current]) t.destroy();
  }

  /**
   * Accumulate frames `first` .. `first + count - 1` of the sequence, as
   * `how` says: `{ taa, alpha, gamma, sets }` (TAA when `taa`, else the
   * running box average).
   * @param {SceneOf<GPUTexture>} scene
   * @param {Optics} optics
   * @param {number} first
   * @param {number} count
   * @param {boolean} linear
   * @param {Accumulation} how
   */
  frames(scene, optics, first, count, linear, how) {
    drawFrames(this, scene, optics, first, count, linear, how);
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

  /**
   * Show the running average on `canvas` (sRGB-encoded on the GPU).
   * @param {SceneOf<GPUTexture>} scene
   * @param {HTMLCanvasElement} canvas
   */
  async show(scene, canvas) {
    await showOn(this, scene, canvas);
  }

  async finish() {
    await this.device.queue.onSubmittedWorkDone();
  }

  /**
   * The running average, RGBA f32, rows from the top.
   * @param {SceneOf<GPUTexture>} scene
   */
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
