// Full frames on the GPU (WebGL2 transform feedback): a deformation's coordinate rows
// (web/core/store_copy.ts: MVC or Green, in the fixed16, float32 or float16 store) are copied
// once into GPU textures (gpu/gpu_rows.ts), and a frame uploads only one vector per row (MVC:
// the cage's displacement; Green: also each face's s n' − n, computed on the CPU, a few KB) and
// runs two passes with the rasterizer off:
//
//  1. positions: out_p = rest_p + Σ_r value_r(p) · vector_r, every drawn vertex, into the buffer
//     the mesh draws its positions from (a THREE.GLBufferAttribute);
//  2. normals (gpu/gpu_normals.ts): those positions copied into a texture on the GPU, then each
//     vertex's area-weighted normal over its faces, by the CPU normals' definition, into the
//     buffer the mesh draws its normals from; the mesh is shaded as on the CPU path.
//
// Values are decoded exactly (fixed16: code · scale in float32), so the GPU's mesh differs from
// the CPU's pass only by float32 sums. readBack copies the positions (or normals) out on demand
// (picking, exports, the automation hook), never per frame.
//
// A view that splits vertices at UV seams (mesh_view.ts) draws N + S vertices, the last S
// copies of source(v) < N. Both passes run over all N + S output vertices, and output v
// evaluates point p = source(v) (an integer attribute, −1 for v < N: p = v), so every copy has
// its source's position and normal, bit for bit; the first N outputs are the mesh in file order.
//
// Memory on the GPU: the store's bytes (gpu_rows.ts), 40 bytes per drawn vertex (rest 12, out 16
// and normal 12, N + S), 4 per seam copy (its source), and the normals pass's 20·N + 24·T (gpu_normals.ts).
import * as THREE from 'three';
import type { StoreCopy } from '../core/store_copy';
import { LAYERED_GLSL, linkFeedbackProgram, setIntUniforms } from './gpu/gl_layers';
import { GpuRows, rowsBytes, rowsProblem } from './gpu/gpu_rows';
import { GpuNormals, SOURCE_LOCATION, gpuNormalsProblem, normalsBytes } from './gpu/gpu_normals';

const REST_LOCATION = 0;

const vertexShader = (rows: GpuRows) => `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2DArray;
precision highp isampler2DArray;
precision highp usampler2DArray;
${LAYERED_GLSL}
${rows.glsl}
in vec3 rest;
in int source;
out vec4 deformed;
void main() {
  deformed = vec4(rest + displacement(source < 0 ? gl_VertexID : source), 1.0);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}`;

/** What of the drawn mesh the GPU frames need (mesh_view.ts): its N-vertex triangles and the view's seam copies' sources. */
export interface GpuMeshLayout {
  readonly meshTriangles: Uint32Array;
  readonly seamSources: Int32Array | null;
}

/** A deformation whose rows can be copied (Interpolator, GreenInterpolator). */
export interface CopyableDeformation {
  readonly pointCount: number;
  storeForCopy(): StoreCopy;
}

/** Why the GPU path cannot take this mesh here, or null when it can. */
export function gpuFramesProblem(gl: WebGL2RenderingContext, pointCount: number, copy: StoreCopy, triangleCount: number): string | null {
  return rowsProblem(gl, pointCount, copy) ?? gpuNormalsProblem(gl, pointCount, triangleCount);
}

/** GPU memory the frames of N points drawn as N + S vertices (S seam copies) with T triangles take (see the top). */
export function gpuFramesBytes(copy: StoreCopy, pointCount: number, seamCopies: number, triangleCount: number): number {
  const views = pointCount + seamCopies;
  return rowsBytes(pointCount, copy) + 28 * views + 4 * seamCopies + normalsBytes(pointCount, views, triangleCount);
}

export class GpuFrames {
  readonly pointCount: number;
  /** Vertices the passes write and the mesh draws: N, plus one per seam copy. */
  readonly viewCount: number;
  /** The drawn view's positions (N + S), from the GPU buffer the frames write. */
  readonly attribute: THREE.GLBufferAttribute;
  /** The drawn view's unit normals (N + S). */
  readonly normalAttribute: THREE.GLBufferAttribute;
  private readonly gl: WebGL2RenderingContext;
  private readonly rows: GpuRows;
  private readonly normals: GpuNormals;
  private readonly program: WebGLProgram;
  private readonly vao: WebGLVertexArrayObject;
  private readonly feedback: WebGLTransformFeedback;
  private readonly restBuffer: WebGLBuffer;
  private readonly outBuffer: WebGLBuffer;
  /** source(v) for every output vertex (−1 for v < N), only when the view has seam copies. */
  private readonly sourceBuffer: WebGLBuffer | null = null;
  /** The xyzw read back (made on the first read back, kept: picking reads back after every frame it follows). */
  private readScratch: Float32Array | null = null;
  private disposed = false;

  /**
   * Copies the deformation's rows into textures (once).
   * @throws Error when the GPU cannot hold them (gpuFramesProblem) or refuses a texture
   */
  constructor(
    private readonly renderer: THREE.WebGLRenderer,
    deformation: CopyableDeformation,
    layout: GpuMeshLayout,
  ) {
    const gl = (this.gl = renderer.getContext() as WebGL2RenderingContext);
    const copy = deformation.storeForCopy(), seamSources = layout.seamSources;
    const n = (this.pointCount = deformation.pointCount);
    const problem = gpuFramesProblem(gl, n, copy, layout.meshTriangles.length / 3);
    if (problem) throw new Error('GPU frames: ' + problem);
    const views = (this.viewCount = n + (seamSources?.length ?? 0));
    const viewRest = seamSources ? seamRest(copy.rest, seamSources) : copy.rest;
    // Written as xyz1: the normals pass copies them into an RGBA32F texture as they are (an RGB
    // texture from a buffer is converted on the CPU by ANGLE), and the mesh draws xyz.
    const out = new Float32Array(4 * views);
    for (let v = 0; v < views; v++) out.set(viewRest.subarray(3 * v, 3 * v + 3), 4 * v), (out[4 * v + 3] = 1);
    try {
      this.rows = new GpuRows(gl, copy, n);
      this.program = linkFeedbackProgram(gl, vertexShader(this.rows), ['deformed'], { rest: REST_LOCATION, source: SOURCE_LOCATION });
      setIntUniforms(gl, this.program, { codes: 0, weights: 0, scales: 1, vectors: 2 });
      gl.useProgram(null);
      this.normals = new GpuNormals(gl, n, views, layout.meshTriangles);
      this.restBuffer = this.buffer(viewRest, gl.STATIC_DRAW);
      this.outBuffer = this.buffer(out, gl.DYNAMIC_COPY);
      this.vao = gl.createVertexArray()!;
      gl.bindVertexArray(this.vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, this.restBuffer);
      gl.enableVertexAttribArray(REST_LOCATION);
      gl.vertexAttribPointer(REST_LOCATION, 3, gl.FLOAT, false, 0, 0);
      if (seamSources) {
        const sources = new Int32Array(views).fill(-1, 0, n);
        sources.set(seamSources, n);
        this.sourceBuffer = this.buffer(sources, gl.STATIC_DRAW);
        gl.bindBuffer(gl.ARRAY_BUFFER, this.sourceBuffer);
        gl.enableVertexAttribArray(SOURCE_LOCATION);
        gl.vertexAttribIPointer(SOURCE_LOCATION, 1, gl.INT, 0, 0);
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
    this.attribute = new THREE.GLBufferAttribute(this.outBuffer, gl.FLOAT, 4, 4, views);
    this.normalAttribute = new THREE.GLBufferAttribute(this.normals.buffer, gl.FLOAT, 3, 4, views);
  }

  /** Writes the positions and normals for `cage` (C×3) into the drawn buffers: uploads the row vectors only, allocates nothing. */
  evaluate(cage: Float64Array): void {
    const gl = this.gl;
    // A buffer the pass writes may not stay bound elsewhere: three.js leaves its last vertex buffer bound.
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.rows.prepare(cage);
    gl.useProgram(this.program);
    gl.bindVertexArray(this.vao);
    // Without seam copies every output is its own point: the attribute's constant −1 (context
    // state, not the VAO's, so set on every pass in case three.js used the slot).
    if (!this.sourceBuffer) gl.vertexAttribI4i(SOURCE_LOCATION, -1, 0, 0, 0);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, this.feedback);
    gl.enable(gl.RASTERIZER_DISCARD);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, this.outBuffer);
    gl.beginTransformFeedback(gl.POINTS);
    gl.drawArrays(gl.POINTS, 0, this.viewCount);
    gl.endTransformFeedback();
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
    this.normals.evaluate(this.outBuffer);
    gl.disable(gl.RASTERIZER_DISCARD);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
    gl.bindVertexArray(null);
    this.renderer.resetState();
  }

  /** Copies the last frame's mesh positions (the first N, file order) into `into` (N×3; waits for the GPU). */
  readBack(into: Float32Array): void {
    const gl = this.gl, n = this.pointCount, xyzw = (this.readScratch ??= new Float32Array(4 * n));
    gl.bindBuffer(gl.COPY_READ_BUFFER, this.outBuffer);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, xyzw, 0, 4 * n);
    gl.bindBuffer(gl.COPY_READ_BUFFER, null);
    for (let p = 0; p < n; p++) into[3 * p] = xyzw[4 * p], into[3 * p + 1] = xyzw[4 * p + 1], into[3 * p + 2] = xyzw[4 * p + 2];
    this.renderer.resetState();
  }

  /** Copies the last frame's normals of the N mesh vertices (file order) into `into` (waits for the GPU). */
  readBackNormals(into: Float32Array): void {
    this.normals.readBack(into);
    this.renderer.resetState();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.gl;
    this.rows?.dispose();
    this.normals?.dispose();
    for (const b of [this.restBuffer, this.outBuffer, this.sourceBuffer]) if (b) gl.deleteBuffer(b);
    if (this.vao) gl.deleteVertexArray(this.vao);
    if (this.feedback) gl.deleteTransformFeedback(this.feedback);
    if (this.program) gl.deleteProgram(this.program);
  }

  private buffer(data: Float32Array | Int32Array, usage: number): WebGLBuffer {
    const gl = this.gl, b = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, data, usage);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    return b;
  }
}

/** The view's rest positions: the N points, then each seam copy's source point. */
function seamRest(rest: Float32Array, sources: Int32Array): Float32Array {
  const n = rest.length / 3, out = new Float32Array(3 * (n + sources.length));
  out.set(rest);
  for (let i = 0; i < sources.length; i++) out.copyWithin(3 * (n + i), 3 * sources[i], 3 * sources[i] + 3);
  return out;
}

/** Which path plays full frames: the page's ?frames= parameter ('gpu', 'cpu'; anything else: auto). */
export type FramePathChoice = 'auto' | 'gpu' | 'cpu';
/** 'auto' takes the GPU from this many points (below, a CPU frame takes a few ms). */
export const GPU_FRAMES_FROM_POINTS = 200_000;
/**
 * …and up to this much GPU memory (gpuFramesBytes): WebGL does not say how much a GPU has, and a
 * browser may lose the whole context rather than refuse a texture. MVC at 1M × 202 in fixed16
 * takes 0.5 GiB; Green there (602 rows) 1.2 GiB stays on the CPU unless ?frames=gpu asks.
 */
export const GPU_FRAMES_AUTO_BYTES = 2 ** 30;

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
 * GPU frames for a bound mesh (drawn as `layout`, mesh_view.ts) when `choice` and the GPU allow
 * them, else null (the CPU plays): any coordinates and store; 'auto' also wants
 * GPU_FRAMES_FROM_POINTS points, a hardware GPU and at most GPU_FRAMES_AUTO_BYTES; a GPU that refuses the textures (memory,
 * limits) leaves the CPU path.
 */
export function chooseGpuFrames(renderer: THREE.WebGLRenderer, deformation: unknown, choice: FramePathChoice, layout: GpuMeshLayout): GpuFrames | null {
  if (choice === 'cpu' || !isCopyable(deformation)) return null;
  const gl = renderer.getContext();
  if (!(gl instanceof WebGL2RenderingContext)) return null;
  if (choice === 'auto' && (deformation.pointCount < GPU_FRAMES_FROM_POINTS || softwareRenderer(gl))) return null;
  const bytes = gpuFramesBytes(deformation.storeForCopy(), deformation.pointCount, layout.seamSources?.length ?? 0, layout.meshTriangles.length / 3);
  if (choice === 'auto' && bytes > GPU_FRAMES_AUTO_BYTES) return null;
  try {
    return new GpuFrames(renderer, deformation, layout);
  } catch (error) {
    console.warn(error);
    return null;
  }
}

function isCopyable(d: unknown): d is CopyableDeformation {
  return typeof d === 'object' && d !== null && 'storeForCopy' in d && typeof d.storeForCopy === 'function';
}
