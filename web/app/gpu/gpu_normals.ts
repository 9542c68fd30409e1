// Smooth vertex normals of the GPU frames (gpu_frames.ts), computed on the GPU from each frame's
// deformed positions, by the definition of the CPU's (web/core/vertex_normals.ts, heap_normals.ts):
//
//     n_a = s_a / |s_a|  (0 when s_a = 0),    s_a = Σ_{triangles (a, b, c) at a} (b − a) × (c − a)
//
// (the cross product is twice the area: an area-weighted sum), over the mesh's own N-vertex
// triangles in the CPU's order (vertex_corners.ts). A frame copies the N positions the
// deformation pass wrote into a float texture (buffer to texture on the GPU: PIXEL_UNPACK_BUFFER,
// no read back), then a second transform-feedback pass writes one normal per drawn vertex: view
// vertex v gathers the faces of point source(v) (the same `source` attribute as the deformation
// pass), so a seam copy's normal is its source's, bit for bit.
//
// Memory on the GPU: 16·N (positions texture), 4·(N + 1) (offsets), 24·T (corner pairs) and
// 12·(N + S) (the normals buffer the mesh draws).
import { LAYERED_GLSL, layeredTexture, layersProblem, linkFeedbackProgram, setIntUniforms, uploadLayered, type TexelSource } from './gl_layers';
import { vertexCorners } from './vertex_corners';

/** The attribute location both passes read source(v) from (gpu_frames.ts binds it in their VAO). */
export const SOURCE_LOCATION = 1;

const VERTEX = `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2DArray;
precision highp isampler2DArray;
uniform highp sampler2DArray positions;
uniform highp isampler2DArray firsts;
uniform highp isampler2DArray corners;
in int source;
out vec3 normal;
${LAYERED_GLSL}
vec3 position(int i) { return texelFetch(positions, layered(i), 0).xyz; }
void main() {
  int a = source < 0 ? gl_VertexID : source;
  vec3 pa = position(a);
  int end = texelFetch(firsts, layered(a + 1), 0).r;
  vec3 sum = vec3(0.0);
  for (int i = texelFetch(firsts, layered(a), 0).r; i < end; i++) {
    ivec2 bc = texelFetch(corners, layered(i), 0).rg;
    sum += cross(position(bc.x) - pa, position(bc.y) - pa);
  }
  float length2 = dot(sum, sum);
  normal = length2 > 0.0 ? sum / sqrt(length2) : vec3(0.0);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}`;

/** Why the normals pass cannot take this mesh here, or null. */
export function gpuNormalsProblem(gl: WebGL2RenderingContext, pointCount: number, triangleCount: number): string | null {
  return layersProblem(gl, pointCount + 1, 'the mesh') ?? layersProblem(gl, 3 * triangleCount, 'the triangle list');
}

/** Bytes of GPU memory the pass takes for N points drawn as `viewCount` vertices and T triangles. */
export function normalsBytes(pointCount: number, viewCount: number, triangleCount: number): number {
  return 16 * pointCount + 4 * (pointCount + 1) + 24 * triangleCount + 12 * viewCount;
}

export class GpuNormals {
  /** The normals of the drawn view (N + S), the mesh's normal attribute while GPU frames show. */
  readonly buffer: WebGLBuffer;
  private readonly program: WebGLProgram;
  private readonly textures: WebGLTexture[];
  private readonly unpack: TexelSource = { data: null, perTexel: 16 };
  private disposed = false;

  /** @throws Error when the GPU refuses a texture or the program */
  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly pointCount: number,
    private readonly viewCount: number,
    triangles: Uint32Array | Int32Array,
  ) {
    const { firsts, corners } = vertexCorners(pointCount, triangles);
    this.program = linkFeedbackProgram(gl, VERTEX, ['normal'], { source: SOURCE_LOCATION });
    setIntUniforms(gl, this.program, { positions: 0, firsts: 1, corners: 2 });
    gl.useProgram(null);
    const positions = layeredTexture(gl, gl.RGBA32F, pointCount);
    const firstsTexture = layeredTexture(gl, gl.R32I, pointCount + 1);
    uploadLayered(gl, gl.RED_INTEGER, gl.INT, { data: firsts, perTexel: 1 }, 0, pointCount + 1);
    const cornersTexture = layeredTexture(gl, gl.RG32I, corners.length / 2);
    uploadLayered(gl, gl.RG_INTEGER, gl.INT, { data: corners, perTexel: 2 }, 0, corners.length / 2);
    this.textures = [positions, firstsTexture, cornersTexture];
    this.buffer = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    gl.bufferData(gl.ARRAY_BUFFER, 12 * viewCount, gl.DYNAMIC_COPY);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
  }

  /**
   * Writes the normals of the positions in `positionBuffer` (its first N, as xyzw) into `buffer`.
   * The caller has bound the VAO with the source attribute and a transform feedback object, and
   * enabled RASTERIZER_DISCARD; allocates nothing.
   */
  evaluate(positionBuffer: WebGLBuffer): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, this.textures[0]);
    gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, positionBuffer);
    uploadLayered(gl, gl.RGBA, gl.FLOAT, this.unpack, 0, this.pointCount);
    gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, this.textures[1]);
    gl.activeTexture(gl.TEXTURE2);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, this.textures[2]);
    gl.useProgram(this.program);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, this.buffer);
    gl.beginTransformFeedback(gl.POINTS);
    gl.drawArrays(gl.POINTS, 0, this.viewCount);
    gl.endTransformFeedback();
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
  }

  /** Copies the last frame's normals of the N mesh vertices (file order) into `into` (waits for the GPU). */
  readBack(into: Float32Array): void {
    const gl = this.gl;
    gl.bindBuffer(gl.COPY_READ_BUFFER, this.buffer);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, into, 0, 3 * this.pointCount);
    gl.bindBuffer(gl.COPY_READ_BUFFER, null);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const t of this.textures ?? []) this.gl.deleteTexture(t);
    if (this.buffer) this.gl.deleteBuffer(this.buffer);
    if (this.program) this.gl.deleteProgram(this.program);
  }
}
