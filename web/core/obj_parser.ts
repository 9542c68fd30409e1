// Wavefront OBJ reader over the shared byte scanner (text_scanner.ts), one statement at a time:
// ObjReader has one method per statement kind, each reading its line into the growing records.
//
// Read: `v x y z [w | r g b ...]` (extras ignored), `vt u [v [w]]`, `vn`, `f` with corners `v`,
// `v/vt`, `v//vn`, `v/vt/vn`, positive or negative (relative) indices, forward references;
// `g`, `o`, `s`, `usemtl`, `mtllib` kept for export; `l`, `p` and free-form statements skipped;
// `#` comments (also after data), CRLF or CR line ends, no final newline, runs of spaces and
// tabs, `\` line continuations, a UTF-8 byte order mark.
// Polygons are triangulated by polygon_triangulation.ts (fan if convex, else ear clipping).
// Refused with MeshFormatError: see the messages below and tests/fixtures/malformed/EXPECTED.json.
import {
  MAX_FACES, MAX_VERTICES, MeshFormatError,
  type MeshReadLimits, type ObjRecords, type ObjStatement, type ParsedMesh,
} from './mesh_types';
import { overusedVertex, triangulatePolygon } from './polygon_triangulation';
import { HASH, SLASH, SPACE, TextScanner, checkTextBytes, toBytes } from './text_scanner';

/** A growable typed array (doubling), trimmed by a copy at the end. */
class Grow<A extends Float64Array | Int32Array> {
  data: A;
  length = 0;
  constructor(private readonly make: (length: number) => A) {
    this.data = make(1024);
  }
  push(x: number): void {
    if (this.length === this.data.length) {
      const d = this.make(this.data.length * 2);
      d.set(this.data);
      this.data = d;
    }
    this.data[this.length++] = x;
  }
  trimmed(): A {
    return this.data.slice(0, this.length) as A;
  }
}
const growF64 = () => new Grow((n) => new Float64Array(n));
const growI32 = () => new Grow((n) => new Int32Array(n));

/** A growable Int32Array holding `count` times -1. */
function minusOnes(count: number): Grow<Int32Array> {
  const grow = growI32();
  for (let i = 0; i < count; i++) grow.push(-1);
  return grow;
}

/** Highest positive index a kind of reference used, with the line, checked at the end of the file. */
interface MaxRef { index: number; line: number }

const ignoredStatements = new Set([
  'vp', 'cstype', 'deg', 'bmat', 'step', 'curv', 'curv2', 'surf', 'parm', 'trim', 'hole', 'scrv', 'sp',
  'end', 'con', 'mg', 'bevel', 'c_interp', 'd_interp', 'lod', 'maplib', 'usemap', 'shadow_obj',
  'trace_obj', 'ctech', 'stech', 'call', 'csh', 'res',
]);
const keptStatements = new Set(['g', 'o', 's', 'usemtl', 'mtllib']);

/** Turns one OBJ corner index into a 0-based absolute index, or throws. */
function resolveIndex(s: TextScanner, raw: number, count: number, max: MaxRef, what: string, line: number): number {
  if (raw > 0) {
    if (raw > max.index) { max.index = raw; max.line = line; }
    return raw - 1;
  }
  if (raw < 0) {
    if (count + raw < 0) {
      s.fail(`relative ${what} index ${raw} points before the first one (only ${count} so far)`, line);
    }
    return count + raw;
  }
  return s.fail(`${what} index 0 is invalid (OBJ indices start at 1)`, line);
}

/** The records of one OBJ file as its statements are read, and their checks at the end. */
class ObjReader {
  private readonly positions = growF64();
  private readonly texcoords = growF64();
  private readonly texcoordOffsets = growI32();
  private readonly cornerVertex = growI32();
  // Made on the first corner that has one (then -1 for the corners before): most dense meshes
  // have neither, and a million-vertex file would push 12 million -1s into them.
  private cornerTexcoord: Grow<Int32Array> | null = null;
  private cornerNormal: Grow<Int32Array> | null = null;
  private readonly faceOffsets = growI32();
  private readonly statements: ObjStatement[] = [];
  private vertexCount = 0;
  private texcoordCount = 0;
  private normalCount = 0;
  private faceCount = 0;
  private lineCount = 0;
  private pointCount = 0;
  private readonly maxV: MaxRef = { index: 0, line: 0 };
  private readonly maxVt: MaxRef = { index: 0, line: 0 };
  private readonly maxVn: MaxRef = { index: 0, line: 0 };

  constructor(
    private readonly s: TextScanner,
    private readonly maxVertices: number,
    private readonly maxFaces: number,
  ) {
    this.texcoordOffsets.push(0);
    this.faceOffsets.push(0);
  }

  /** `v x y z [extras]`. */
  vertex(): void {
    const s = this.s;
    for (let i = 0; i < 3; i++) {
      s.skipBlanks();
      if (s.atLineEnd()) s.fail(`a vertex needs 3 coordinates, this one has ${i}`);
      this.positions.push(s.readNumber('coordinate'));
    }
    for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks()) s.readNumber('vertex value'); // w or colour
    if (++this.vertexCount > this.maxVertices) {
      s.fail(`the mesh has more than ${this.maxVertices.toLocaleString('en-US')} vertices (the limit)`);
    }
  }

  /** `vt u [v [w]]`. */
  texcoord(): void {
    const s = this.s;
    let n = 0;
    for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks(), n++) this.texcoords.push(s.readNumber('texture coordinate'));
    if (n === 0) s.fail('a texture coordinate (vt) needs at least 1 number, this one has none');
    this.texcoordOffsets.push(this.texcoords.length);
    this.texcoordCount++;
  }

  /** `vn x y z` (counted for the corners' references; the normals themselves are recomputed). */
  normal(): void {
    const s = this.s;
    let n = 0;
    for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks(), n++) s.readNumber('normal coordinate');
    if (n < 3) s.fail(`a normal (vn) needs 3 numbers, this one has ${n}`);
    this.normalCount++;
  }

  /** `f` and its corners. */
  face(line: number): void {
    const s = this.s;
    const first = this.cornerVertex.length;
    for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks()) this.corner(line);
    const n = this.cornerVertex.length - first;
    if (n < 3) s.fail(`a face needs at least 3 vertices, this one has ${n}`, line);
    const overused = overusedVertex(this.cornerVertex.data, first, n);
    if (overused >= 0) s.fail(`the face visits vertex ${overused + 1} more than twice (not a polygon)`, line);
    this.faceOffsets.push(this.cornerVertex.length);
    if (++this.faceCount > this.maxFaces) s.fail(`the mesh has more than ${this.maxFaces.toLocaleString('en-US')} faces (the limit)`);
  }

  /** One face corner: `v`, `v/vt`, `v//vn` or `v/vt/vn`. */
  private corner(line: number): void {
    const s = this.s, b = s.b;
    const cornerStart = s.pos;
    const rv = s.readInteger();
    let rt = 0, rn = 0, hasT = false, hasN = false;
    if (b[s.pos] === SLASH) {
      s.pos++;
      if (b[s.pos] !== SLASH && !s.atTokenEnd()) { rt = s.readInteger(); hasT = true; }
      if (b[s.pos] === SLASH) {
        s.pos++;
        if (!s.atTokenEnd()) { rn = s.readInteger(); hasN = true; }
      }
    }
    if (Number.isNaN(rv) || Number.isNaN(rt) || Number.isNaN(rn) || !s.atTokenEnd()) {
      s.pos = cornerStart;
      s.fail(`cannot read the face corner '${s.tokenText()}' (expected v, v/vt, v//vn or v/vt/vn indices)`);
    }
    const corner = this.cornerVertex.length;
    this.cornerVertex.push(resolveIndex(s, rv, this.vertexCount, this.maxV, 'face', line));
    if (hasT) (this.cornerTexcoord ??= minusOnes(corner)).push(resolveIndex(s, rt, this.texcoordCount, this.maxVt, 'texture coordinate', line));
    else this.cornerTexcoord?.push(-1);
    if (hasN) (this.cornerNormal ??= minusOnes(corner)).push(resolveIndex(s, rn, this.normalCount, this.maxVn, 'normal', line));
    else this.cornerNormal?.push(-1);
  }

  /**
   * Any other statement, its keyword the bytes [start, end): kept (`g`, `o`, …) or skipped.
   * @returns whether the line is done with (a skipped statement moves past its line end itself)
   */
  other(start: number, end: number): boolean {
    const s = this.s, b = s.b;
    let keyword = '';
    for (let i = start; i < end; i++) {
      const c = b[i];
      if (c < SPACE || c === 127) s.fail(`the file contains binary data (byte 0x${c.toString(16).padStart(2, '0')}), not text`);
      keyword += String.fromCharCode(c);
    }
    if (keptStatements.has(keyword)) {
      s.skipBlanks();
      const rest = s.restOfLine();
      this.statements.push({ beforeFace: this.faceCount, text: rest ? keyword + ' ' + rest : keyword });
      return false;
    }
    if (keyword === 'l') this.lineCount++;
    else if (keyword === 'p') this.pointCount++;
    s.skipLine(!ignoredStatements.has(keyword) && keyword !== 'l' && keyword !== 'p');
    return true;
  }

  /** The mesh, once every reference is checked against what the file holds. */
  finish(): ParsedMesh {
    const s = this.s;
    const { vertexCount, texcoordCount, normalCount, faceCount } = this;
    if (faceCount === 0) {
      if (vertexCount === 0) throw new MeshFormatError(s.name, 'the file has no vertices and no faces (only comments, blank lines or other statements)');
      const parts = [`${vertexCount} points`];
      if (this.lineCount > 0) parts.push(`${this.lineCount} lines`);
      if (this.pointCount > 0) parts.push(`${this.pointCount} point elements`);
      throw new MeshFormatError(s.name, `the file has no faces (${parts.join(', ')} only)`);
    }
    if (this.maxV.index > vertexCount) s.fail(`face index ${this.maxV.index} out of range (the file has ${vertexCount} vertices)`, this.maxV.line);
    if (this.maxVt.index > texcoordCount) {
      s.fail(`texture coordinate index ${this.maxVt.index} out of range (the file has ${texcoordCount} texture coordinates)`, this.maxVt.line);
    }
    if (this.maxVn.index > normalCount) s.fail(`normal index ${this.maxVn.index} out of range (the file has ${normalCount} normals)`, this.maxVn.line);
    const P = this.positions.trimmed();
    const offsets = this.faceOffsets.trimmed();
    const corners = this.cornerVertex.trimmed();
    const triangles = new Int32Array(3 * (corners.length - 2 * faceCount));
    for (let f = 0, t = 0; f < faceCount; f++) {
      t += 3 * triangulatePolygon(P, corners, offsets[f], offsets[f + 1] - offsets[f], triangles, t);
    }
    const obj: ObjRecords = {
      texcoords: this.texcoords.trimmed(),
      texcoordOffsets: this.texcoordOffsets.trimmed(),
      normalCount,
      faceOffsets: offsets,
      cornerVertex: corners,
      cornerTexcoord: this.cornerTexcoord?.trimmed() ?? new Int32Array(corners.length).fill(-1),
      cornerNormal: this.cornerNormal?.trimmed() ?? new Int32Array(corners.length).fill(-1),
      statements: this.statements,
    };
    return { name: s.name, positions: P, triangles, polygonCount: faceCount, obj };
  }
}

/**
 * Reads a Wavefront OBJ file.
 * @param[in] name  file name, used in error messages
 * @param[in] text    the file's text or bytes
 * @param[in] limits  optional lower vertex / face limits (defaults MAX_VERTICES, MAX_FACES)
 * @returns positions, triangles (polygons triangulated) and the records for faithful export
 * @throws MeshFormatError naming the file, the reason and the line
 */
export function parseObj(name: string, text: string | Uint8Array, limits: MeshReadLimits = {}): ParsedMesh {
  const bytes = toBytes(text);
  const s = new TextScanner(name, bytes, checkTextBytes(name, bytes));
  const reader = new ObjReader(s, Math.min(limits.maxVertices ?? MAX_VERTICES, MAX_VERTICES), Math.min(limits.maxFaces ?? MAX_FACES, MAX_FACES));
  while (!s.eof()) {
    s.skipBlanks();
    if (s.atLineEnd()) { s.endLine(); continue; }
    const line = s.line;
    const k = s.pos, kEnd = s.tokenEnd(), kLen = kEnd - k, c0 = bytes[k], c1 = bytes[k + 1];
    s.pos = kEnd;
    if (c0 === 118 && kLen === 1) reader.vertex(); // v
    else if (c0 === 118 && kLen === 2 && c1 === 116) reader.texcoord(); // vt
    else if (c0 === 118 && kLen === 2 && c1 === 110) reader.normal(); // vn
    else if (c0 === 102 && kLen === 1) reader.face(line); // f
    else if (c0 === HASH) {
      s.pos = k;
      s.skipBlanks(); // comment
    } else if (reader.other(k, kEnd)) continue;
    s.skipBlanks();
    if (!s.atLineEnd()) s.fail(`unexpected '${s.tokenText()}' at the end of the line`);
    s.endLine();
  }
  return reader.finish();
}
