// The coordinate rows of a deformation (web/core/store_copy.ts) in GPU textures, and the GLSL
// that sums them for one point,
//
//     displacement(p) = Σ_r value_r(p) · vector_r,
//
// for the deformation pass of gpu_frames.ts. Stores, each read exactly as the CPU reads it:
//  - fixed16: codes as RG16I (both rows of a pair in one texel, texel q · N + p), scales as R32F
//    (texel (r, b), 2·pairs wide, one row per point block), value = code · scale in float32;
//  - float32: R32F, texel r · N + p;
//  - float16: R16UI codes, texel r · N + p, decoded by the bit trick of
//    wasm/src/mvc/float16_weights.h (exact), each block's factor folded into its rows' vectors.
// Per frame only the vectors change: RGBA32F, one texel per store row (fixed16: 2·pairs, an odd
// R's partner row 0), a few KB. Memory on the GPU: the store's own bytes (plus 4·2·pairs·blocks
// for fixed16's padded scales).
import { FIXED16_BLOCK_POINTS } from '../../core/weight_store';
import type { StoreCopy } from '../../core/store_copy';
import { layeredTexture, layersProblem, uploadLayered } from './gl_layers';

/** Why the GPU cannot hold these rows for `pointCount` points, or null. */
export function rowsProblem(gl: WebGL2RenderingContext, pointCount: number, copy: StoreCopy): string | null {
  const max = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  const width = copy.rows.kind === 'fixed16' ? 2 * Math.ceil(copy.rowCount / 2) : copy.rowCount;
  if (width > max || Math.ceil(pointCount / FIXED16_BLOCK_POINTS) > max) return 'the store is wider than a texture';
  const texels = copy.rows.kind === 'fixed16' ? Math.ceil(copy.rowCount / 2) * pointCount : copy.rowCount * pointCount;
  return layersProblem(gl, texels, 'the store');
}

/** Bytes of GPU memory the rows take (their textures; the per-frame vectors are a few KB more). */
export function rowsBytes(pointCount: number, copy: StoreCopy): number {
  const rows = copy.rowCount;
  if (copy.rows.kind === 'fixed16') return 4 * Math.ceil(rows / 2) * pointCount + 8 * Math.ceil(rows / 2) * Math.ceil(pointCount / FIXED16_BLOCK_POINTS);
  return (copy.rows.kind === 'float16' ? 2 : 4) * rows * pointCount;
}

export class GpuRows {
  /** Declarations and `vec3 displacement(int p)`, using `layered` (gl_layers.ts) and texture units 0–2. */
  readonly glsl: string;
  private readonly textures: WebGLTexture[] = [];
  private readonly vectorTexture: WebGLTexture;
  /** Each store row's vector (RGBA), filled per frame. */
  private readonly vectors: Float32Array;
  /** The owner's vectors (R×3), filled per frame by the copy's rowVectors. */
  private readonly ownerVectors: Float64Array;
  /** Store row → owner row (null: the same), and each row's factor. */
  private readonly order: Int32Array | null;
  private readonly factors: Float32Array;
  private readonly width: number;

  /** @throws Error when the GPU refuses a texture */
  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly copy: StoreCopy,
    pointCount: number,
  ) {
    const rows = copy.rowCount, stored = copy.rows;
    this.ownerVectors = new Float64Array(3 * rows);
    this.factors = new Float32Array(rows).fill(1);
    if (stored.kind === 'fixed16') {
      const pairs = Math.ceil(rows / 2);
      this.width = 2 * pairs;
      this.order = stored.order;
      this.textures.push(this.codesTexture(stored.codes, pointCount, pairs), this.scalesTexture(stored.scales, rows, pointCount));
      this.glsl = fixed16Glsl(pointCount, pairs);
    } else {
      this.width = rows;
      this.order = null;
      const sixteen = stored.kind === 'float16';
      const t = layeredTexture(gl, sixteen ? gl.R16UI : gl.R32F, rows * pointCount);
      let row = 0;
      for (const block of stored.blocks) {
        uploadLayered(gl, sixteen ? gl.RED_INTEGER : gl.RED, sixteen ? gl.UNSIGNED_SHORT : gl.FLOAT, { data: block.values, perTexel: 1 }, row * pointCount, block.rows * pointCount);
        this.factors.fill(block.factor, row, row + block.rows);
        row += block.rows;
      }
      this.textures.push(t);
      this.glsl = floatGlsl(pointCount, rows, sixteen);
    }
    this.vectors = new Float32Array(4 * this.width);
    this.vectorTexture = plainTexture(gl);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, this.width, 1, 0, gl.RGBA, gl.FLOAT, this.vectors);
  }

  /** Uploads the rows' vectors for `cage` and binds the textures to units 0–2; allocates nothing. */
  prepare(cage: Float64Array): void {
    const gl = this.gl, d = this.vectors, owner = this.ownerVectors, order = this.order, rows = this.copy.rowCount;
    this.copy.rowVectors(cage, owner);
    for (let r = 0; r < rows; r++) {
      const v = order ? order[r] : r, factor = this.factors[v];
      for (let k = 0; k < 3; k++) d[4 * r + k] = owner[3 * v + k] * factor;
    }
    gl.activeTexture(gl.TEXTURE2);
    gl.bindTexture(gl.TEXTURE_2D, this.vectorTexture);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, this.width, 1, gl.RGBA, gl.FLOAT, d);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, this.textures[0]);
    if (this.textures.length > 1) {
      gl.activeTexture(gl.TEXTURE1);
      gl.bindTexture(gl.TEXTURE_2D, this.textures[1]);
    }
  }

  dispose(): void {
    for (const t of [...this.textures, this.vectorTexture]) if (t) this.gl.deleteTexture(t);
  }

  /** The codes, pair after pair (texel q · N + p holds both rows of pair q at point p). */
  private codesTexture(codes: Int16Array, n: number, pairs: number): WebGLTexture {
    const gl = this.gl, t = layeredTexture(gl, gl.RG16I, pairs * n);
    uploadLayered(gl, gl.RG_INTEGER, gl.SHORT, { data: codes, perTexel: 2 }, 0, pairs * n);
    return t;
  }

  /** scales[b · R + r] at texel (r, b), 2 · pairs wide (an odd R's partner column 0). */
  private scalesTexture(scales: Float32Array, rows: number, n: number): WebGLTexture {
    const gl = this.gl, blocks = Math.ceil(n / FIXED16_BLOCK_POINTS), width = this.width;
    const padded = new Float32Array(width * blocks);
    for (let b = 0; b < blocks; b++) padded.set(scales.subarray(b * rows, (b + 1) * rows), b * width);
    const t = plainTexture(gl);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32F, width, blocks, 0, gl.RED, gl.FLOAT, padded);
    return t;
  }
}

function plainTexture(gl: WebGL2RenderingContext): WebGLTexture {
  const t = gl.createTexture()!;
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  return t;
}

function fixed16Glsl(n: number, pairs: number): string {
  return `uniform highp isampler2DArray codes;
uniform highp sampler2D scales;
uniform highp sampler2D vectors;
vec3 displacement(int p) {
  int block = p / ${FIXED16_BLOCK_POINTS};
  vec3 sum = vec3(0.0);
  for (int q = 0; q < ${pairs}; q++) {
    ivec2 code = texelFetch(codes, layered(q * ${n} + p), 0).rg;
    float s0 = texelFetch(scales, ivec2(2 * q, block), 0).r;
    float s1 = texelFetch(scales, ivec2(2 * q + 1, block), 0).r;
    sum += (float(code.x) * s0) * texelFetch(vectors, ivec2(2 * q, 0), 0).xyz;
    sum += (float(code.y) * s1) * texelFetch(vectors, ivec2(2 * q + 1, 0), 0).xyz;
  }
  return sum;
}`;
}

function floatGlsl(n: number, rows: number, sixteen: boolean): string {
  // float16_weights.h: code (s, e, m) is (−1)^s 2^(e − 25) (1 + m/1024): float32 exponent field e + 102.
  const value = sixteen
    ? `uint c = texelFetch(weights, layered(r * ${n} + p), 0).r;
    float w = uintBitsToFloat(((c & 0x8000u) << 16) | ((((c >> 10) & 31u) + 102u) << 23) | ((c & 1023u) << 13));`
    : `float w = texelFetch(weights, layered(r * ${n} + p), 0).r;`;
  return `uniform highp ${sixteen ? 'usampler2DArray' : 'sampler2DArray'} weights;
uniform highp sampler2D vectors;
vec3 displacement(int p) {
  vec3 sum = vec3(0.0);
  for (int r = 0; r < ${rows}; r++) {
    ${value}
    sum += w * texelFetch(vectors, ivec2(r, 0), 0).xyz;
  }
  return sum;
}`;
}

