// Full frames on the GPU (WebGL2 transform feedback): the fixed16 store (fixed16_rows.ts) is
// copied once into GPU textures, and a frame uploads only the cage's displacement and runs
//
//     out_p = rest_p + Σ_r code_pr · scale_{b(p) r} · δ_r,    δ_r = cage_{order(r)} − restCage_{order(r)}
//
// (r a store row, b(p) = ⌊p / FIXED16_BLOCK_POINTS⌋ its scale block, order the store's row
// order) for every point in one pass with the rasterizer off, into a buffer the mesh draws its
// positions from (a THREE.GLBufferAttribute). The codes are decoded exactly (code · scale in
// float32), so the GPU's mesh differs from the CPU's fixed16 pass only by that pass's integer
// coefficient rounding, (2^-13) Σ_r M_br |δ_r| (fixed16_weights.h), and by float32 sums.
// Normals are not computed here: the mesh is shaded from screen-space derivatives while the
// GPU frames show (flat shading, indistinguishable from vertex normals when triangles are
// pixel-sized, which is where this path is chosen). readBack copies the positions out on
// demand (picking, exports, the automation hook), never per frame.
//
// A view that splits vertices at UV seams (mesh_view.ts) draws N + S vertices, the last S
// copies of source(v) < N. The pass then runs over all N + S output vertices, and output v
// evaluates point p = source(v) (an integer attribute, −1 for v < N: p = v), so every copy is
// the same sum as its source, bit for bit; the first N outputs are the mesh in file order.
//
// Textures: codes as RG16I (one texel per point and row pair, both rows), in layers of
// LAYER_SIZE² texels of a 2D array; scales as R32F (2·pairs wide, one row per block); δ as
// RGBA32F (2·pairs wide). Memory on the GPU: the store's bytes plus 24 bytes per drawn vertex
// (rest and out, N + S) and 4 per seam copy (its source).
import * as THREE from 'three';
import { FIXED16_BLOCK_POINTS } from '../core/weight_store';
import type { Interpolator } from '../core/interpolator';

/** Width and height of a layer of the codes texture (WebGL2 guarantees 2048 and 256 layers). */
const LAYER_SIZE = 2048;
const LAYER_TEXELS = LAYER_SIZE * LAYER_SIZE;

const VERTEX = `#version 300 es
precision highp float;
precision highp int;
precision highp isampler2DArray;
uniform highp isampler2DArray codes;
uniform highp sampler2D scales;
uniform highp sampler2D deltas;
uniform int pointCount;
uniform int pairCount;
in vec3 rest;
in int source;
out vec3 deformed;
void main() {
  int p = source < 0 ? gl_VertexID : source;
  int block = p / ${FIXED16_BLOCK_POINTS};
  vec3 sum = vec3(0.0);
  for (int q = 0; q < pairCount; q++) {
    int at = q * pointCount + p;
    int layer = at / ${LAYER_TEXELS};
    int inLayer = at - layer * ${LAYER_TEXELS};
    ivec2 code = texelFetch(codes, ivec3(inLayer % ${LAYER_SIZE}, inLayer / ${LAYER_SIZE}, layer), 0).rg;
    float s0 = texelFetch(scales, ivec2(2 * q, block), 0).r;
    float s1 = texelFetch(scales, ivec2(2 * q + 1, block), 0).r;
    sum += (float(code.x) * s0) * texelFetch(deltas, ivec2(2 * q, 0), 0).xyz;
    sum += (float(code.y) * s1) * texelFetch(deltas, ivec2(2 * q + 1, 0), 0).xyz;
  }
  deformed = rest + sum;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}`;
const FRAGMENT = `#version 300 es
precision highp float;
out vec4 color;
void main() { color = vec4(0.0); }`;

/** Why the GPU path cannot take this mesh here, or null when it can. */
export function gpuFramesProblem(gl: WebGL2RenderingContext, pointCount: number, rowCount: number): string | null {
  const pairs = Math.ceil(rowCount / 2), blocks = Math.ceil(pointCount / FIXED16_BLOCK_POINTS);
  if (2 * pairs > gl.getParameter(gl.MAX_TEXTURE_SIZE) || blocks > gl.getParameter(gl.MAX_TEXTURE_SIZE)) return 'the store is wider than a texture';
  if (Math.ceil((pairs * pointCount) / LAYER_TEXELS) > gl.getParameter(gl.MAX_ARRAY_TEXTURE_LAYERS)) return 'the store needs more texture layers than the GPU has';
  if (pairs * pointCount >= 2 ** 31) return 'the store has more texels than a shader can index';
  return null;
}

export class GpuFrames {
  readonly pointCount: number;
  /** Vertices the pass writes and the mesh draws: N, plus one per seam copy. */
  readonly viewCount: number;
  /** The drawn view's positions (N + S), from the GPU buffer the frames write. */
  readonly attribute: THREE.GLBufferAttribute;
  private readonly gl: WebGL2RenderingContext;
  private readonly program: WebGLProgram;
  private readonly vao: WebGLVertexArrayObject;
  private readonly feedback: WebGLTransformFeedback;
  private readonly restBuffer: WebGLBuffer;
  private readonly outBuffer: WebGLBuffer;
  /** source(v) for every output vertex (−1 for v < N), only when the view has seam copies. */
  private readonly sourceBuffer: WebGLBuffer | null = null;
  private readonly sourceAt: number;
  private readonly textures: WebGLTexture[] = [];
  private readonly deltaTexture: WebGLTexture;
  /** δ of every store row (RGBA, padded to 2 · pairs), filled per frame. */
  private readonly deltas: Float32Array;
  private readonly order: Int32Array | null;
  private readonly restCage: Float64Array;
  private readonly pairCount: number;
  private disposed = false;

  /**
   * Copies the interpolator's fixed16 store into textures (once). `seamSources`: the drawn
   * view's extra vertices' source points (mesh_view.ts), null when it has none.
   * @throws Error when the interpolator is not fixed16 or the GPU cannot hold it (gpuFramesProblem)
   */
  constructor(
    private readonly renderer: THREE.WebGLRenderer,
    interpolator: Interpolator,
    seamSources: Int32Array | null = null,
  ) {
    const gl = (this.gl = renderer.getContext() as WebGL2RenderingContext);
    const { rest, restCage, fixed16 } = interpolator.storeForCopy();
    if (!fixed16) throw new Error('GPU frames need the fixed16 weight store');
    const n = (this.pointCount = interpolator.pointCount);
    const rows = interpolator.cageVertexCount;
    const problem = gpuFramesProblem(gl, n, rows);
    if (problem) throw new Error('GPU frames: ' + problem);
    const pairs = (this.pairCount = Math.ceil(rows / 2));
    const views = (this.viewCount = n + (seamSources?.length ?? 0));
    const viewRest = seamSources ? seamRest(rest, seamSources) : rest;
    this.order = fixed16.order;
    this.restCage = restCage.slice();
    this.deltas = new Float32Array(4 * 2 * pairs);
    try {
      this.program = linkFeedbackProgram(gl);
      gl.useProgram(this.program);
      gl.uniform1i(gl.getUniformLocation(this.program, 'pointCount'), n);
      gl.uniform1i(gl.getUniformLocation(this.program, 'pairCount'), pairs);
      gl.useProgram(null);
      this.textures.push(this.codesTexture(fixed16.codes, n, pairs), this.scalesTexture(fixed16.scales, rows, pairs, n));
      this.deltaTexture = this.texture();
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, 2 * pairs, 1, 0, gl.RGBA, gl.FLOAT, this.deltas);
      this.restBuffer = this.buffer(viewRest, gl.STATIC_DRAW);
      this.outBuffer = this.buffer(viewRest, gl.DYNAMIC_COPY);
      this.vao = gl.createVertexArray()!;
      gl.bindVertexArray(this.vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, this.restBuffer);
      const at = gl.getAttribLocation(this.program, 'rest');
      gl.enableVertexAttribArray(at);
      gl.vertexAttribPointer(at, 3, gl.FLOAT, false, 0, 0);
      this.sourceAt = gl.getAttribLocation(this.program, 'source');
      if (seamSources) {
        const sources = new Int32Array(views).fill(-1, 0, n);
        sources.set(seamSources, n);
        this.sourceBuffer = this.buffer(sources, gl.STATIC_DRAW);
        gl.bindBuffer(gl.ARRAY_BUFFER, this.sourceBuffer);
        gl.enableVertexAttribArray(this.sourceAt);
        gl.vertexAttribIPointer(this.sourceAt, 1, gl.INT, 0, 0);
      }
      gl.bindVertexArray(null);
      this.feedback = gl.createTransformFeedback()!;
      if (gl.getError() !== gl.NO_ERROR) throw new Error('GPU frames: the GPU refused the store (out of memory?)');
    } catch (error) {
      this.dispose();
      throw error;
    } finally {
      renderer.resetState();
    }
    this.attribute = new THREE.GLBufferAttribute(this.outBuffer, gl.FLOAT, 3, 4, views);
  }

  /** Writes the positions for `cage` (C×3) into the drawn buffer: uploads δ only, allocates nothing. */
  evaluate(cage: Float64Array): void {
    const gl = this.gl, d = this.deltas, order = this.order, rows = this.restCage.length / 3;
    for (let r = 0; r < rows; r++) {
      const v = order ? order[r] : r;
      for (let k = 0; k < 3; k++) d[4 * r + k] = cage[3 * v + k] - this.restCage[3 * v + k];
    }
    gl.activeTexture(gl.TEXTURE2);
    gl.bindTexture(gl.TEXTURE_2D, this.deltaTexture);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 2 * this.pairCount, 1, gl.RGBA, gl.FLOAT, d);
    gl.useProgram(this.program);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, this.textures[0]);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, this.textures[1]);
    gl.bindVertexArray(this.vao);
    // Without seam copies every output is its own point: the attribute's constant −1 (context
    // state, not the VAO's, so set on every pass in case three.js used the slot).
    if (!this.sourceBuffer) gl.vertexAttribI4i(this.sourceAt, -1, 0, 0, 0);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, this.feedback);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, this.outBuffer);
    gl.enable(gl.RASTERIZER_DISCARD);
    gl.beginTransformFeedback(gl.POINTS);
    gl.drawArrays(gl.POINTS, 0, this.viewCount);
    gl.endTransformFeedback();
    gl.disable(gl.RASTERIZER_DISCARD);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
    gl.bindVertexArray(null);
    this.renderer.resetState();
  }

  /** Copies the last frame's mesh positions (the first N×3, file order) into `into` (waits for the GPU). */
  readBack(into: Float32Array): void {
    const gl = this.gl;
    gl.bindBuffer(gl.COPY_READ_BUFFER, this.outBuffer);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, into, 0, 3 * this.pointCount);
    gl.bindBuffer(gl.COPY_READ_BUFFER, null);
    this.renderer.resetState();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.gl;
    for (const t of [...this.textures, this.deltaTexture]) if (t) gl.deleteTexture(t);
    for (const b of [this.restBuffer, this.outBuffer, this.sourceBuffer]) if (b) gl.deleteBuffer(b);
    if (this.vao) gl.deleteVertexArray(this.vao);
    if (this.feedback) gl.deleteTransformFeedback(this.feedback);
    if (this.program) gl.deleteProgram(this.program);
  }

  private texture(): WebGLTexture {
    const gl = this.gl, t = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    return t;
  }

  private buffer(data: Float32Array | Int32Array, usage: number): WebGLBuffer {
    const gl = this.gl, b = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, data, usage);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    return b;
  }

  /** The codes, pair after pair (texel q · N + p holds both rows of pair q at point p), in layers. */
  private codesTexture(codes: Int16Array, n: number, pairs: number): WebGLTexture {
    const gl = this.gl, texels = pairs * n, layers = Math.ceil(texels / LAYER_TEXELS);
    const t = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, t);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RG16I, LAYER_SIZE, LAYER_SIZE, layers);
    for (let layer = 0; layer < layers; layer++) {
      const first = layer * LAYER_TEXELS, count = Math.min(LAYER_TEXELS, texels - first);
      const fullRows = Math.floor(count / LAYER_SIZE), tail = count - fullRows * LAYER_SIZE;
      if (fullRows > 0) gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, layer, LAYER_SIZE, fullRows, 1, gl.RG_INTEGER, gl.SHORT, codes, 2 * first);
      if (tail > 0) gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, fullRows, layer, tail, 1, 1, gl.RG_INTEGER, gl.SHORT, codes, 2 * (first + fullRows * LAYER_SIZE));
    }
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
    return t;
  }

  /** scales[b · R + r] at texel (r, b), 2 · pairs wide (an odd R's partner column 0). */
  private scalesTexture(scales: Float32Array, rows: number, pairs: number, n: number): WebGLTexture {
    const gl = this.gl, blocks = Math.ceil(n / FIXED16_BLOCK_POINTS), width = 2 * pairs;
    const padded = new Float32Array(width * blocks);
    for (let b = 0; b < blocks; b++) padded.set(scales.subarray(b * rows, (b + 1) * rows), b * width);
    const t = this.texture();
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32F, width, blocks, 0, gl.RED, gl.FLOAT, padded);
    return t;
  }
}

/** The view's rest positions: the N points, then each seam copy's source point. */
function seamRest(rest: Float32Array, sources: Int32Array): Float32Array {
  const n = rest.length / 3, out = new Float32Array(3 * (n + sources.length));
  out.set(rest);
  for (let i = 0; i < sources.length; i++) out.copyWithin(3 * (n + i), 3 * sources[i], 3 * sources[i] + 3);
  return out;
}

function linkFeedbackProgram(gl: WebGL2RenderingContext): WebGLProgram {
  const shader = (type: number, source: string) => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error('GPU frames: shader: ' + gl.getShaderInfoLog(s));
    return s;
  };
  const program = gl.createProgram()!;
  const vs = shader(gl.VERTEX_SHADER, VERTEX), fs = shader(gl.FRAGMENT_SHADER, FRAGMENT);
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.transformFeedbackVaryings(program, ['deformed'], gl.SEPARATE_ATTRIBS);
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error('GPU frames: program: ' + gl.getProgramInfoLog(program));
  gl.useProgram(program);
  gl.uniform1i(gl.getUniformLocation(program, 'codes'), 0);
  gl.uniform1i(gl.getUniformLocation(program, 'scales'), 1);
  gl.uniform1i(gl.getUniformLocation(program, 'deltas'), 2);
  gl.useProgram(null);
  return program;
}

/** Which path plays full frames: the page's ?frames= parameter ('gpu', 'cpu'; anything else: auto). */
export type FramePathChoice = 'auto' | 'gpu' | 'cpu';
/** 'auto' takes the GPU from this many points (below, a CPU frame takes a few ms and keeps vertex normals). */
export const GPU_FRAMES_FROM_POINTS = 200_000;

export function framePathChoice(search: string): FramePathChoice {
  const asked = new URLSearchParams(search).get('frames');
  return asked === 'gpu' || asked === 'cpu' ? asked : 'auto';
}

/** Whether the context renders in software (SwiftShader, llvmpipe): its GPU frames would be slower than the CPU's. */
function softwareRenderer(gl: WebGL2RenderingContext): boolean {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  return /swiftshader|llvmpipe|software/i.test(name);
}

/**
 * GPU frames for a bound mesh (drawn as a view with `seamSources`' copies, mesh_view.ts) when
 * `choice` and the GPU allow them, else null (the CPU plays):
 * MVC weights in the fixed16 store only; 'auto' also wants GPU_FRAMES_FROM_POINTS points and a
 * hardware GPU; a GPU that refuses the textures (memory, limits) leaves the CPU path.
 */
export function chooseGpuFrames(renderer: THREE.WebGLRenderer, deformation: unknown, choice: FramePathChoice, seamSources: Int32Array | null): GpuFrames | null {
  if (choice === 'cpu' || !isFixed16Interpolator(deformation)) return null;
  const gl = renderer.getContext();
  if (!(gl instanceof WebGL2RenderingContext)) return null;
  if (choice === 'auto' && (deformation.pointCount < GPU_FRAMES_FROM_POINTS || softwareRenderer(gl))) return null;
  try {
    return new GpuFrames(renderer, deformation, seamSources);
  } catch (error) {
    console.warn(error);
    return null;
  }
}

function isFixed16Interpolator(d: unknown): d is Interpolator {
  return typeof d === 'object' && d !== null && 'storeForCopy' in d && (d as Interpolator).store === 'fixed16';
}
