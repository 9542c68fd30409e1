// Wavefront OBJ writer for a (possibly deformed) mesh.
//
// Faithfulness: for a mesh read from OBJ, writing the rest positions gives back the same `v`, `vt`
// and `f` records: the same number and order of `v` lines with the same x, y, z doubles (each is
// written as its shortest round-trip decimal, String(x), which reads back to the same double; `w`
// and vertex colours are not kept), the same `vt` lines, and the same `f` lines with the same
// corners, written as positive 1-based indices (negative/relative indices of the input become the
// equivalent absolute ones). `vn` records are not copied: normals are recomputed for the written
// positions when asked for, and faces then name the normal of their vertex (`v//v`, `v/vt/v`).
// `mtllib` statements go first, `g`, `o`, `s`, `usemtl` stay between the same faces. `l` and `p`
// elements are dropped. Negative zero is written as 0. Meshes read from PLY or OFF are written as
// triangles.
import type { ParsedMesh } from './mesh_types';
import { computeVertexNormals } from './vertex_normals';

export interface WriteObjOptions {
  /** Also write area-weighted per-vertex normals as `vn` (default false). */
  normals?: boolean;
}

/** Shortest decimal that reads back to the same double (`String` does exactly that). */
function formatF64(x: number): string {
  return String(x);
}

/** Shortest decimal that reads back to the same float32 after rounding to float32. */
function formatF32(x: number): string {
  for (let p = 1; p < 9; p++) {
    const s = x.toPrecision(p);
    if (Math.fround(Number(s)) === x) return String(Number(s));
  }
  return String(Number(x.toPrecision(9)));
}

/** Unit normal numbers, rounded to 6 decimals (plenty for shading, keeps files small). */
function formatUnit(x: number): string {
  return String(Math.round(x * 1e6) / 1e6 + 0); // + 0 turns -0 into 0
}

function checkPositions(positions: ArrayLike<number>, vertexCount: number): void {
  if (positions.length !== 3 * vertexCount) {
    throw new RangeError(`writeObj: ${positions.length / 3} positions given for a mesh of ${vertexCount} vertices`);
  }
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new RangeError(`writeObj: vertex ${Math.floor(i / 3) + 1} has a non-finite coordinate`);
    }
  }
}

/**
 * Writes a mesh with new positions as OBJ text.
 * @param[in] mesh       the mesh as read (faces, texture coordinates, groups and materials)
 * @param[in] positions  #V by 3 positions in the mesh's vertex order (e.g. deformed)
 * @param[in] options    normals: also write recomputed per-vertex normals
 * @returns the OBJ text, LF line ends, ending with a newline
 */
export function writeObj(
  mesh: ParsedMesh,
  positions: Float32Array | Float64Array,
  options: WriteObjOptions = {},
): string {
  const vertexCount = mesh.positions.length / 3;
  checkPositions(positions, vertexCount);
  const format = positions instanceof Float32Array ? formatF32 : formatF64;
  const withNormals = options.normals === true;
  const obj = mesh.obj;
  const out: string[] = [];
  out.push(`# ${mesh.name}: ${vertexCount} vertices, ${obj ? mesh.polygonCount : mesh.triangles.length / 3} faces (written by cagedeform)`);
  const statements = obj?.statements ?? [];
  for (const s of statements) if (s.text.startsWith('mtllib')) out.push(s.text);
  for (let i = 0; i < positions.length; i += 3) {
    out.push('v ' + format(positions[i]) + ' ' + format(positions[i + 1]) + ' ' + format(positions[i + 2]));
  }
  if (obj) {
    const { texcoords: vt, texcoordOffsets: off } = obj;
    for (let i = 0; i + 1 < off.length; i++) {
      let line = 'vt';
      for (let j = off[i]; j < off[i + 1]; j++) line += ' ' + formatF64(vt[j]);
      out.push(line);
    }
  }
  if (withNormals) {
    const N = new Float32Array(positions.length);
    computeVertexNormals(positions, mesh.triangles, N);
    for (let i = 0; i < N.length; i += 3) {
      out.push('vn ' + formatUnit(N[i]) + ' ' + formatUnit(N[i + 1]) + ' ' + formatUnit(N[i + 2]));
    }
  }
  if (obj) {
    const { faceOffsets, cornerVertex, cornerTexcoord } = obj;
    let next = 0; // next statement to place
    for (let f = 0; f < mesh.polygonCount; f++) {
      for (; next < statements.length && statements[next].beforeFace <= f; next++) {
        if (!statements[next].text.startsWith('mtllib')) out.push(statements[next].text);
      }
      let line = 'f';
      for (let c = faceOffsets[f]; c < faceOffsets[f + 1]; c++) {
        const v = cornerVertex[c] + 1, t = cornerTexcoord[c];
        line += ' ' + v;
        if (t >= 0) line += '/' + (t + 1);
        if (withNormals) line += (t >= 0 ? '/' : '//') + v;
      }
      out.push(line);
    }
    for (; next < statements.length; next++) {
      if (!statements[next].text.startsWith('mtllib')) out.push(statements[next].text);
    }
  } else {
    const T = mesh.triangles;
    for (let t = 0; t < T.length; t += 3) out.push(faceLine(T[t] + 1, T[t + 1] + 1, T[t + 2] + 1, withNormals));
  }
  out.push('');
  return out.join('\n');
}

function faceLine(a: number, b: number, c: number, withNormals: boolean): string {
  return withNormals ? `f ${a}//${a} ${b}//${b} ${c}//${c}` : `f ${a} ${b} ${c}`;
}

/**
 * Writes a triangle cage as OBJ text.
 * @param[in] positions  #V by 3 cage positions
 * @param[in] triangles  #F by 3 0-based triangles
 * @param[in] comment    optional first-line comment (line breaks become spaces)
 */
export function writeCageObj(
  positions: Float32Array | Float64Array,
  triangles: Int32Array | Uint32Array,
  comment?: string,
): string {
  if (positions.length % 3 !== 0 || triangles.length % 3 !== 0) {
    throw new RangeError('writeCageObj: positions and triangles must hold 3 numbers per vertex / triangle');
  }
  const vertexCount = positions.length / 3;
  checkPositions(positions, vertexCount);
  const format = positions instanceof Float32Array ? formatF32 : formatF64;
  const out: string[] = [];
  if (comment !== undefined) out.push('# ' + comment.replace(/[\r\n]+/g, ' '));
  for (let i = 0; i < positions.length; i += 3) {
    out.push('v ' + format(positions[i]) + ' ' + format(positions[i + 1]) + ' ' + format(positions[i + 2]));
  }
  for (let t = 0; t < triangles.length; t += 3) {
    const a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
    if (!(a >= 0 && b >= 0 && c >= 0 && a < vertexCount && b < vertexCount && c < vertexCount)) {
      throw new RangeError(`writeCageObj: triangle ${t / 3 + 1} has an index out of range (${vertexCount} vertices)`);
    }
    out.push(faceLine(a + 1, b + 1, c + 1, false));
  }
  out.push('');
  return out.join('\n');
}
