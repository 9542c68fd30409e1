// WebGL2 pieces the GPU frames (gpu_frames.ts) share: arrays of texels laid out in the layers of
// a 2D array texture, LAYER_SIZE² texels a layer (WebGL2 guarantees 2048² and 256 layers), so
// texel i of an array is at (i mod LAYER_SIZE, ⌊i / LAYER_SIZE⌋ mod LAYER_SIZE, ⌊i / LAYER_SIZE²⌋)
// — the GLSL function `layered(i)` below; and the linking of a transform-feedback program.
// Uploads set every unpack parameter they depend on (three.js leaves UNPACK_FLIP_Y set after a
// texture, which WebGL2 refuses for 3D uploads) and allocate nothing, so a frame may run them.

export const LAYER_SIZE = 2048;
export const LAYER_TEXELS = LAYER_SIZE * LAYER_SIZE;

/** GLSL (ES 3.00): where texel i of a layered array lies. */
export const LAYERED_GLSL = `ivec3 layered(int i) {
  int layer = i / ${LAYER_TEXELS};
  int inLayer = i - layer * ${LAYER_TEXELS};
  return ivec3(inLayer % ${LAYER_SIZE}, inLayer / ${LAYER_SIZE}, layer);
}`;

/** Layers a layered array of `texels` texels takes. */
export function layerCount(texels: number): number {
  return Math.max(1, Math.ceil(texels / LAYER_TEXELS));
}

/** Why arrays of up to `texels` texels do not fit this GPU's layered textures, or null. */
export function layersProblem(gl: WebGL2RenderingContext, texels: number, what: string): string | null {
  if (texels >= 2 ** 31) return `${what} has more texels than a shader can index`;
  if (layerCount(texels) > gl.getParameter(gl.MAX_ARRAY_TEXTURE_LAYERS)) return `${what} needs more texture layers than the GPU has`;
  return null;
}

/** An immutable 2D array texture for `texels` texels of `internalFormat`, sampled exactly (NEAREST). */
export function layeredTexture(gl: WebGL2RenderingContext, internalFormat: number, texels: number): WebGLTexture {
  const t = gl.createTexture()!;
  gl.bindTexture(gl.TEXTURE_2D_ARRAY, t);
  gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, internalFormat, LAYER_SIZE, Math.min(LAYER_SIZE, Math.ceil(texels / LAYER_SIZE)) || 1, layerCount(texels));
  return t;
}

/** How texels come: from an array (`perTexel` elements each) or from the bound PIXEL_UNPACK_BUFFER (`perTexel` bytes each). */
export interface TexelSource {
  data: ArrayBufferView | null;
  perTexel: number;
}

/**
 * The next piece of an upload of texels from `at` on, `left` of them: x, y, layer, width and
 * height into `into` (a partial row at either end, or every whole row left in that layer), so
 * that pieces cover the range in order, each inside one layer. Returns the piece's texel count.
 */
export function nextPiece(at: number, left: number, into: Int32Array): number {
  const layer = Math.floor(at / LAYER_TEXELS), inLayer = at - layer * LAYER_TEXELS;
  const x = inLayer % LAYER_SIZE, y = (inLayer - x) / LAYER_SIZE;
  const rows = x === 0 ? Math.min(Math.floor(left / LAYER_SIZE), LAYER_SIZE - y) : 0;
  const width = rows > 0 ? LAYER_SIZE : Math.min(LAYER_SIZE - x, left), height = Math.max(rows, 1);
  into[0] = x, into[1] = y, into[2] = layer, into[3] = width, into[4] = height;
  return width * height;
}

const piece = new Int32Array(5);

/**
 * Writes texels [first, first + count) of the layered texture bound to TEXTURE_2D_ARRAY from
 * `source`, starting at its element (or byte) `from`, piece by piece (nextPiece).
 */
export function uploadLayered(gl: WebGL2RenderingContext, format: number, type: number, source: TexelSource, first: number, count: number, from = 0): void {
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.pixelStorei(gl.UNPACK_ROW_LENGTH, 0);
  gl.pixelStorei(gl.UNPACK_SKIP_ROWS, 0);
  gl.pixelStorei(gl.UNPACK_SKIP_PIXELS, 0);
  let at = first, left = count, offset = from;
  while (left > 0) {
    const done = nextPiece(at, left, piece);
    const x = piece[0], y = piece[1], layer = piece[2], width = piece[3], height = piece[4];
    if (source.data) gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, x, y, layer, width, height, 1, format, type, source.data, offset);
    else gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, x, y, layer, width, height, 1, format, type, offset);
    at += done;
    left -= done;
    offset += done * source.perTexel;
  }
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
}

/** Links a program whose vertex shader writes `varyings` (one buffer each) with the rasterizer off; attributes at fixed locations. */
export function linkFeedbackProgram(gl: WebGL2RenderingContext, vertex: string, varyings: string[], attributes: Record<string, number>): WebGLProgram {
  const shader = (type: number, source: string) => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error('GPU frames: shader: ' + gl.getShaderInfoLog(s));
    return s;
  };
  const program = gl.createProgram()!;
  const vs = shader(gl.VERTEX_SHADER, vertex);
  const fs = shader(gl.FRAGMENT_SHADER, '#version 300 es\nprecision highp float;\nout vec4 color;\nvoid main() { color = vec4(0.0); }');
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  for (const [name, location] of Object.entries(attributes)) gl.bindAttribLocation(program, location, name);
  gl.transformFeedbackVaryings(program, varyings, gl.SEPARATE_ATTRIBS);
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error('GPU frames: program: ' + gl.getProgramInfoLog(program));
  return program;
}

/** Sets the program's integer uniforms (sampler units, counts); the program is left in use. */
export function setIntUniforms(gl: WebGL2RenderingContext, program: WebGLProgram, values: Record<string, number>): void {
  gl.useProgram(program);
  for (const [name, value] of Object.entries(values)) gl.uniform1i(gl.getUniformLocation(program, name), value);
}
