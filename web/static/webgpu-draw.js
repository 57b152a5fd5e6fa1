// @ts-check
// What the WebGPU renderer draws with the pipelines webgpu.js sets up: the
// frames of the sequence, each into a float target and, under TAA, resolved
// against the history into the other; and the picture, sRGB-encoded and read
// back onto a 2D canvas.

import { IDENTITY } from './gpu.js';

/** @typedef {import('./gpu.js').Optics} Optics */
/** @typedef {import('./gpu.js').Accumulation} Accumulation */
/** @template T @typedef {import('./gpu.js').SceneOf<T>} SceneOf */

/**
 * Accumulate frames `first` .. `first + count - 1` of the sequence with
 * `gpu`'s pipelines, as `how` says (TAA when `how.taa`, else the running box
 * average).
 * @param {import('./webgpu.js').WebGpuRenderer} gpu
 * @param {SceneOf<GPUTexture>} scene
 * @param {Optics} optics
 * @param {number} first
 * @param {number} count
 * @param {boolean} linear
 * @param {Accumulation} how
 */
export function drawFrames(gpu, scene, optics, first, count, linear, how) {
  const device = gpu.device;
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
    device.queue.writeBuffer(gpu.uniforms, 0, values);
    const from = scene.targets[scene.latest];
    const to = scene.targets[1 - scene.latest];
    const group = device.createBindGroup({
      layout: gpu.layout,
      entries: [
        { binding: 0, resource: { buffer: gpu.uniforms } },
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
    pass.setPipeline(/** @type {GPURenderPipeline} */ (gpu.pipeline));
    pass.setBindGroup(0, group);
    if (gpu.dataGroup) pass.setBindGroup(1, gpu.dataGroup);
    pass.draw(3);
    pass.end();
    if (how.taa) {
      const resolveValues = new ArrayBuffer(16);
      const resolveFloats = new Float32Array(resolveValues);
      resolveFloats[0] = how.alpha;
      resolveFloats[1] = how.gamma;
      new Uint32Array(resolveValues)[2] = f === 0 ? 1 : 0;
      device.queue.writeBuffer(gpu.resolveUniforms, 0, resolveValues);
      const resolveGroup = device.createBindGroup({
        layout: gpu.resolveLayout,
        entries: [
          { binding: 0, resource: { buffer: gpu.resolveUniforms } },
          { binding: 1, resource: scene.current.createView() },
          { binding: 2, resource: from.createView() },
        ],
      });
      const resolvePass = encoder.beginRenderPass({
        colorAttachments: [{ view: to.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
      });
      resolvePass.setPipeline(gpu.resolve);
      resolvePass.setBindGroup(0, resolveGroup);
      resolvePass.draw(3);
      resolvePass.end();
    }
    device.queue.submit([encoder.finish()]);
    scene.latest = 1 - scene.latest;
  }
}

/**
 * Show `scene`'s running average on `canvas`, sRGB-encoded on the GPU.
 * @param {import('./webgpu.js').WebGpuRenderer} gpu
 * @param {SceneOf<GPUTexture>} scene
 * @param {HTMLCanvasElement} canvas
 */
export async function showOn(gpu, scene, canvas) {
  const device = gpu.device;
  const { width, height } = scene;
  if (!gpu.shown || gpu.shown.width !== width || gpu.shown.height !== height) {
    if (gpu.shown) gpu.shown.destroy();
    gpu.shown = device.createTexture({
      size: [width, height],
      format: gpu.format,
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
  }
  // mat3x3<f32> in a uniform buffer: three columns, each padded to four floats.
  const m = scene.toSrgb ?? IDENTITY;
  const columns = new Float32Array(12);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) columns[4 * c + r] = m[3 * r + c];
  device.queue.writeBuffer(gpu.displayUniforms, 0, columns);
  const group = device.createBindGroup({
    layout: gpu.displayLayout,
    entries: [
      { binding: 0, resource: scene.targets[scene.latest].createView() },
      { binding: 1, resource: { buffer: gpu.displayUniforms } },
    ],
  });
  const encoder = device.createCommandEncoder();
  const pass = encoder.beginRenderPass({
    colorAttachments: [{ view: gpu.shown.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
  });
  pass.setPipeline(gpu.display);
  pass.setBindGroup(0, group);
  pass.draw(3);
  pass.end();
  const bytesPerRow = Math.ceil((width * 4) / 256) * 256;
  const buffer = device.createBuffer({ size: bytesPerRow * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
  encoder.copyTextureToBuffer({ texture: gpu.shown }, { buffer, bytesPerRow }, [width, height]);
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
  /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d')).putImageData(new ImageData(pixels, width, height), 0, 0);
}
