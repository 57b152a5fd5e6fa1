// @ts-check
// The Renderer on WebGL2 (gpu.js describes the interface).

import { IDENTITY, ShaderError, folded, isSoftware } from './gpu.js';
import { GLSL_DISPLAY, GLSL_HEAD, GLSL_MAIN, GLSL_RESOLVE, GLSL_VERTEX } from './shaders-glsl.js';

/** @typedef {import('./gpu.js').Renderer} Renderer */
/** @typedef {import('./gpu.js').Tile} Tile */
/** @template T @typedef {import('./gpu.js').SceneOf<T>} SceneOf */
/** @typedef {import('./types.js').LayoutLimits} LayoutLimits */
/** @typedef {import('./gpu.js').Optics} Optics */
/** @typedef {import('./gpu.js').Accumulation} Accumulation */
/** @typedef {SceneOf<WebGLTexture>} GlScene */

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
    /** @type {WebGLProgram | null} */
    this.program_ = null;
    /** @type {string | null} */
    this.code = null;
    /** @type {WebGLTexture | null} */
    this.dataTexture = null;
  }

  /** @param {GLenum} type @param {string} source @returns {WebGLShader} */
  compile(type, source) {
    const gl = this.gl;
    const shader = /** @type {WebGLShader} */ (gl.createShader(type));
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(shader);
      gl.deleteShader(shader);
      throw new ShaderError(/** @type {string} */ (log));
    }
    return shader;
  }

  /** @param {WebGLShader} fragment @returns {WebGLProgram} */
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
      throw new ShaderError(/** @type {string} */ (log));
    }
    return program;
  }

  /**
   * Compile `constants` (the emitted GLSL) with the page's shader. With
   * `data` (the table's bytes), `constants` is the buffer form, and the data
   * goes into an RGBA32F texture, rows of the library's `texelsPerRow` texels.
   * @param {string} constants
   * @param {number} n
   * @param {boolean} framed
   * @param {boolean} gltf
   * @param {Uint8Array | null} [data]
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

  /** @param {number} width @param {number} height @param {Float32Array | null} data @returns {WebGLTexture} */
  texture(width, height, data) {
    const gl = this.gl;
    const t = /** @type {WebGLTexture} */ (gl.createTexture());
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

  /** @param {GlScene | null} scene */
  destroy(scene) {
    if (!scene) return;
    for (const t of [scene.background, scene.view, scene.tile, ...scene.targets, scene.current]) this.gl.deleteTexture(t);
  }

  /** @param {number} unit @param {WebGLTexture} texture @param {WebGLProgram} program @param {string} name */
  bind(unit, texture, program, name) {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.uniform1i(gl.getUniformLocation(program, name), unit);
  }

  /**
   * As WebGpuRenderer.frames. The page's shader samples units 0-4, the
   * resolve 5 and 6, so that no pass samples the target it draws into.
   * @param {GlScene} scene
   * @param {Optics} optics
   * @param {number} first
   * @param {number} count
   * @param {boolean} linear
   * @param {Accumulation} how
   */
  frames(scene, optics, first, count, linear, how) {
    const gl = this.gl;
    const p = /** @type {WebGLProgram} */ (this.program_);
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
    const at = (/** @type {string} */ name) => gl.getUniformLocation(p, name);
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

  /**
   * Show the running average on `canvas`.
   * @param {GlScene} scene
   * @param {HTMLCanvasElement} canvas
   */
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
    /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d')).drawImage(this.canvas, 0, 0);
  }

  async finish() {
    // A one-pixel read waits for everything drawn so far.
    const gl = this.gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  /** @param {GlScene} scene */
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
