// Wavefront OBJ reader: a hand-rolled scanner over the file's bytes (no regular expressions, no
// per-line strings), so a 4 MB mesh reads in a few tens of milliseconds.
//
// Read: `v x y z [w | r g b ...]` (extras ignored), `vt u [v [w]]`, `vn`, `f` with corners `v`,
// `v/vt`, `v//vn`, `v/vt/vn`, positive or negative (relative) indices, forward references;
// `g`, `o`, `s`, `usemtl`, `mtllib` kept for export; `l`, `p` and free-form statements skipped;
// `#` comments (also after data), CRLF or CR line ends, no final newline, runs of spaces and
// tabs, `\` line continuations, a UTF-8 byte order mark. Numbers: an optional sign, digits with
// an optional point (`2.`, `.5`), an optional exponent (`1e-3`, `1E+2`).
// Polygons are triangulated by polygon_triangulation.ts (fan if convex, else ear clipping).
// Refused with MeshFormatError: see the messages below and tests/fixtures/malformed/EXPECTED.json.
import {
  MAX_FACES, MAX_MESH_FILE_BYTES, MAX_VERTICES, MeshFormatError,
  type MeshReadLimits, type ObjRecords, type ObjStatement, type ParsedMesh,
} from './mesh_types';
import { overusedVertex, triangulatePolygon } from './polygon_triangulation';

const TAB = 9, LF = 10, VT = 11, FF = 12, CR = 13, SPACE = 32, HASH = 35, PLUS = 43, MINUS = 45;
const DOT = 46, SLASH = 47, ZERO = 48, NINE = 57, BACKSLASH = 92;

// 10^0 .. 10^22 are exact doubles: m * 10^e and m / 10^e then round once (correctly) for m < 2^53.
const POW10 = Array.from({ length: 23 }, (_, i) => Number('1e' + i));

/** Bytes of the file; strings are encoded as UTF-8. */
export function toBytes(input: string | Uint8Array): Uint8Array {
  return typeof input === 'string' ? new TextEncoder().encode(input) : input;
}

/** Formats a byte count for messages: `300.0 MiB`. */
function mib(bytes: number): string {
  return (bytes / (1024 * 1024)).toFixed(1) + ' MiB';
}

/**
 * Refuses files that cannot be text meshes: too big, empty, UTF-16/32, binary. Returns the offset
 * of the first character (after a UTF-8 byte order mark).
 * @param[in] name   file name for messages
 * @param[in] bytes  the whole file
 */
export function checkTextBytes(name: string, bytes: Uint8Array): number {
  if (bytes.length > MAX_MESH_FILE_BYTES) {
    throw new MeshFormatError(name, `the file is ${mib(bytes.length)}, more than the ${mib(MAX_MESH_FILE_BYTES)} limit`);
  }
  if (bytes.length === 0) throw new MeshFormatError(name, 'the file is empty (0 bytes)');
  const b0 = bytes[0], b1 = bytes[1];
  if ((b0 === 0xfe && b1 === 0xff) || (b0 === 0xff && b1 === 0xfe)) {
    throw new MeshFormatError(name, 'the file is UTF-16 text (it starts with a byte order mark); save it as UTF-8 or ASCII');
  }
  const probe = Math.min(bytes.length, 4096);
  let evenNul = 0, oddNul = 0, firstNul = -1;
  for (let i = 0; i < probe; i++) {
    if (bytes[i] === 0) {
      if (firstNul < 0) firstNul = i;
      if (i & 1) oddNul++; else evenNul++;
    }
  }
  if (firstNul >= 0) {
    if (Math.max(evenNul, oddNul) > probe / 4 && Math.min(evenNul, oddNul) < probe / 64) {
      throw new MeshFormatError(name, 'the file looks like UTF-16 text (every other byte is zero); save it as UTF-8 or ASCII');
    }
    throw new MeshFormatError(name, `the file contains binary data (a zero byte at offset ${firstNul}), not text`);
  }
  return b0 === 0xef && b1 === 0xbb && bytes[2] === 0xbf ? 3 : 0;
}

/** Decodes a name or statement: UTF-8 when valid, else Latin-1 (old exporters). */
export function decodeText(bytes: Uint8Array): string {
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    let s = '';
    for (let i = 0; i < bytes.length; i++) s += String.fromCharCode(bytes[i]);
    return s;
  }
}

function isBlank(c: number): boolean {
  return c === SPACE || c === TAB || c === VT || c === FF;
}

/**
 * A line-aware cursor over text bytes, shared by the OBJ, OFF and ASCII PLY readers. Blanks are
 * spaces, tabs, VT and FF; `\` before a line end continues the line; `#` starts a comment that
 * runs to the end of the line; CRLF, LF and lone CR end lines.
 */
export class TextScanner {
  pos: number;
  line = 1;
  private text?: string;
  constructor(
    readonly name: string,
    readonly b: Uint8Array,
    start: number,
  ) {
    this.pos = start;
  }

  fail(message: string, line: number = this.line): never {
    throw new MeshFormatError(this.name, message, line);
  }

  eof(): boolean {
    return this.pos >= this.b.length;
  }

  /** Skips blanks, line continuations and a trailing comment; stops at a token or a line end. */
  skipBlanks(): void {
    const b = this.b, n = b.length;
    let p = this.pos;
    for (;;) {
      const c = b[p];
      if (isBlank(c)) p++;
      else if (c === BACKSLASH && (b[p + 1] === LF || b[p + 1] === CR)) {
        p += b[p + 1] === CR && b[p + 2] === LF ? 3 : 2;
        this.line++;
      } else if (c === HASH) {
        while (p < n && b[p] !== LF && b[p] !== CR) {
          if (b[p] === 0) { this.pos = p; this.fail('the file contains binary data (a zero byte), not text'); }
          p++;
        }
        break;
      } else break;
    }
    this.pos = p;
  }

  /** True at a line end or at the end of the file. */
  atLineEnd(): boolean {
    const c = this.b[this.pos];
    return c === LF || c === CR || this.pos >= this.b.length;
  }

  /** Moves past the current line end (call when atLineEnd()). */
  endLine(): void {
    const b = this.b;
    if (b[this.pos] === CR) this.pos += b[this.pos + 1] === LF ? 2 : 1;
    else if (b[this.pos] === LF) this.pos++;
    else return;
    this.line++;
  }

  /** Skips the rest of the line, refusing control bytes when `strict`. */
  skipLine(strict: boolean): void {
    const b = this.b, n = b.length;
    let p = this.pos;
    while (p < n) {
      const c = b[p];
      if (c === LF || c === CR) {
        if (p > this.pos && b[p - 1] === BACKSLASH) { // continuation
          p += c === CR && b[p + 1] === LF ? 2 : 1;
          this.line++;
          continue;
        }
        break;
      }
      if (c < SPACE && c !== TAB && c !== VT && c !== FF && (strict || c === 0)) {
        this.pos = p;
        this.fail(`the file contains binary data (byte 0x${c.toString(16).padStart(2, '0')}), not text`);
      }
      p++;
    }
    this.pos = p;
    this.endLine();
  }

  /** End of the token starting at pos (the next blank, line end or end of file). */
  tokenEnd(): number {
    const b = this.b, n = b.length;
    let p = this.pos;
    while (p < n) {
      const c = b[p];
      if (c === SPACE || c === TAB || c === LF || c === CR || c === VT || c === FF) break;
      p++;
    }
    return p;
  }

  /** The token at pos as text, for messages (at most 40 characters). */
  tokenText(): string {
    const end = Math.min(this.tokenEnd(), this.pos + 40);
    let s = '';
    for (let p = this.pos; p < end; p++) {
      const c = this.b[p];
      s += c < SPACE || c > 126 ? '\\x' + c.toString(16).padStart(2, '0') : String.fromCharCode(c);
    }
    return s;
  }

  /** Rest of the line as text (continuations joined by a space), trailing blanks removed. */
  restOfLine(): string {
    const b = this.b, n = b.length;
    const parts: Uint8Array[] = [];
    let from = this.pos, p = this.pos;
    while (p < n) {
      const c = b[p];
      if (c === LF || c === CR) {
        if (p > from && b[p - 1] === BACKSLASH) {
          parts.push(b.subarray(from, p - 1));
          p += c === CR && b[p + 1] === LF ? 2 : 1;
          this.line++;
          from = p;
          continue;
        }
        break;
      }
      if (c === 0) { this.pos = p; this.fail('the file contains binary data (a zero byte), not text'); }
      p++;
    }
    parts.push(b.subarray(from, p));
    this.pos = p;
    return parts.map(decodeText).join(' ').replace(/[ \t\v\f]+$/, '');
  }

  private isTokenEnd(p: number): boolean {
    const c = this.b[p];
    return p >= this.b.length || c === SPACE || c === TAB || c === LF || c === CR || c === VT || c === FF;
  }

  /**
   * Reads a finite number token and moves past it; refuses anything else with a clear message.
   * @param[in] what  what the number is, for messages ("coordinate", "vertex count", ...)
   */
  readNumber(what: string): number {
    const b = this.b;
    const start = this.pos;
    let p = start;
    let c = b[p];
    let negative = false;
    if (c === MINUS || c === PLUS) { negative = c === MINUS; c = b[++p]; }
    let mantissa = 0, digits = 0, significant = 0, exponent = 0;
    while (c >= ZERO && c <= NINE) {
      if (significant > 0 || c !== ZERO) {
        if (significant < 15) mantissa = mantissa * 10 + (c - ZERO);
        else exponent++;
        significant++;
      }
      digits++;
      c = b[++p];
    }
    if (c === DOT) {
      c = b[++p];
      while (c >= ZERO && c <= NINE) {
        if (significant > 0 || c !== ZERO) {
          if (significant < 15) { mantissa = mantissa * 10 + (c - ZERO); exponent--; }
          significant++;
        } else exponent--;
        digits++;
        c = b[++p];
      }
    }
    if (digits === 0) return this.badNumber(what);
    if (c === 101 || c === 69) { // e, E
      c = b[++p];
      let expNegative = false;
      if (c === MINUS || c === PLUS) { expNegative = c === MINUS; c = b[++p]; }
      if (!(c >= ZERO && c <= NINE)) return this.badNumber(what);
      let e = 0;
      while (c >= ZERO && c <= NINE) {
        if (e < 100000) e = e * 10 + (c - ZERO);
        c = b[++p];
      }
      exponent += expNegative ? -e : e;
    }
    if (!this.isTokenEnd(p)) return this.badNumber(what);
    let value: number;
    if (significant <= 15 && exponent >= -22 && exponent <= 22) {
      value = exponent < 0 ? mantissa / POW10[-exponent] : mantissa * POW10[exponent];
    } else {
      // Long mantissas or big exponents: let the engine round correctly, reading the token from
      // a one-byte-per-character copy of the file made on first need (digits are ASCII).
      this.text ??= new TextDecoder('latin1').decode(b);
      value = Math.abs(Number(this.text.slice(start, p)));
    }
    if (!Number.isFinite(value)) return this.fail(`the ${what} '${this.tokenText()}' is too large (not a finite number)`);
    this.pos = p;
    return negative ? -value : value;
  }

  private badNumber(what: string): never {
    const text = this.tokenText();
    if (/^[+-]?(nan|inf|infinity|1\.#inf|1\.#ind|1\.#qnan)$/i.test(text)) {
      this.fail(`the ${what} '${text}' is not a finite number`);
    }
    if (/\\x[01]/.test(text)) this.fail('the file contains binary data, not text');
    this.fail(`cannot read the ${what} '${text}' (not a number)`);
  }

  /**
   * Reads a signed integer at pos (no token-end check: OBJ corners continue with '/').
   * Returns NaN when there are no digits or more than 10.
   */
  readInteger(): number {
    const b = this.b;
    let p = this.pos;
    let c = b[p];
    let negative = false;
    if (c === MINUS || c === PLUS) { negative = c === MINUS; c = b[++p]; }
    let value = 0, digits = 0;
    while (c >= ZERO && c <= NINE) {
      value = value * 10 + (c - ZERO);
      digits++;
      c = b[++p];
    }
    if (digits === 0 || digits > 10) return NaN;
    this.pos = p;
    return negative ? -value : value;
  }

  /** True at a token end (blank, line end or end of file). */
  atTokenEnd(): boolean {
    return this.isTokenEnd(this.pos);
  }
}

/** Growable typed arrays (doubling), trimmed by a copy at the end. */
class GrowF64 {
  data = new Float64Array(1024);
  length = 0;
  push(x: number): void {
    if (this.length === this.data.length) {
      const d = new Float64Array(this.data.length * 2);
      d.set(this.data);
      this.data = d;
    }
    this.data[this.length++] = x;
  }
  trimmed(): Float64Array {
    return this.data.slice(0, this.length);
  }
}
class GrowI32 {
  data = new Int32Array(1024);
  length = 0;
  push(x: number): void {
    if (this.length === this.data.length) {
      const d = new Int32Array(this.data.length * 2);
      d.set(this.data);
      this.data = d;
    }
    this.data[this.length++] = x;
  }
  trimmed(): Int32Array {
    return this.data.slice(0, this.length);
  }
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

/**
 * Reads a Wavefront OBJ file.
 * @param[in] name  file name, used in error messages
 * @param[in] text    the file's text or bytes
 * @param[in] limits  optional lower vertex / face limits (defaults MAX_VERTICES, MAX_FACES)
 * @returns positions, triangles (polygons triangulated) and the records for faithful export
 * @throws MeshFormatError naming the file, the reason and the line
 */
export function parseObj(name: string, text: string | Uint8Array, limits: MeshReadLimits = {}): ParsedMesh {
  const maxVertices = Math.min(limits.maxVertices ?? MAX_VERTICES, MAX_VERTICES);
  const maxFaces = Math.min(limits.maxFaces ?? MAX_FACES, MAX_FACES);
  const bytes = toBytes(text);
  const s: TextScanner = new TextScanner(name, bytes, checkTextBytes(name, bytes));
  const b = bytes;
  const positions = new GrowF64();
  const texcoords = new GrowF64();
  const texcoordOffsets = new GrowI32();
  texcoordOffsets.push(0);
  const cornerVertex = new GrowI32(), cornerTexcoord = new GrowI32(), cornerNormal = new GrowI32();
  const faceOffsets = new GrowI32();
  faceOffsets.push(0);
  const statements: ObjStatement[] = [];
  let vertexCount = 0, texcoordCount = 0, normalCount = 0, faceCount = 0;
  let lineCount = 0, pointCount = 0;
  const maxV: MaxRef = { index: 0, line: 0 }, maxVt: MaxRef = { index: 0, line: 0 }, maxVn: MaxRef = { index: 0, line: 0 };

  while (!s.eof()) {
    s.skipBlanks();
    if (s.atLineEnd()) { s.endLine(); continue; }
    const line = s.line;
    const k = s.pos, kEnd = s.tokenEnd(), kLen = kEnd - k, c0 = b[k];
    s.pos = kEnd;
    if (c0 === 118 && kLen === 1) { // v
      for (let i = 0; i < 3; i++) {
        s.skipBlanks();
        if (s.atLineEnd()) s.fail(`a vertex needs 3 coordinates, this one has ${i}`);
        positions.push(s.readNumber('coordinate'));
      }
      for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks()) s.readNumber('vertex value'); // w or colour
      if (++vertexCount > maxVertices) {
        s.fail(`the mesh has more than ${maxVertices.toLocaleString('en-US')} vertices (the limit)`);
      }
    } else if (c0 === 118 && kLen === 2 && b[k + 1] === 116) { // vt
      let n = 0;
      for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks(), n++) texcoords.push(s.readNumber('texture coordinate'));
      if (n === 0) s.fail('a texture coordinate (vt) needs at least 1 number, this one has none');
      texcoordOffsets.push(texcoords.length);
      texcoordCount++;
    } else if (c0 === 118 && kLen === 2 && b[k + 1] === 110) { // vn
      let n = 0;
      for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks(), n++) s.readNumber('normal coordinate');
      if (n < 3) s.fail(`a normal (vn) needs 3 numbers, this one has ${n}`);
      normalCount++;
    } else if (c0 === 102 && kLen === 1) { // f
      const first = cornerVertex.length;
      for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks()) {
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
        cornerVertex.push(resolveIndex(s, rv, vertexCount, maxV, 'face', line));
        cornerTexcoord.push(hasT ? resolveIndex(s, rt, texcoordCount, maxVt, 'texture coordinate', line) : -1);
        cornerNormal.push(hasN ? resolveIndex(s, rn, normalCount, maxVn, 'normal', line) : -1);
      }
      const n = cornerVertex.length - first;
      if (n < 3) s.fail(`a face needs at least 3 vertices, this one has ${n}`, line);
      const overused = overusedVertex(cornerVertex.data, first, n);
      if (overused >= 0) s.fail(`the face visits vertex ${overused + 1} more than twice (not a polygon)`, line);
      faceOffsets.push(cornerVertex.length);
      if (++faceCount > maxFaces) s.fail(`the mesh has more than ${maxFaces.toLocaleString('en-US')} faces (the limit)`);
    } else if (c0 === HASH) {
      s.pos = k;
      s.skipBlanks(); // comment
    } else {
      let keyword = '';
      for (let i = k; i < kEnd; i++) {
        const c = b[i];
        if (c < SPACE || c === 127) s.fail(`the file contains binary data (byte 0x${c.toString(16).padStart(2, '0')}), not text`);
        keyword += String.fromCharCode(c);
      }
      if (keptStatements.has(keyword)) {
        s.skipBlanks();
        const rest = s.restOfLine();
        statements.push({ beforeFace: faceCount, text: rest ? keyword + ' ' + rest : keyword });
      } else {
        if (keyword === 'l') lineCount++;
        else if (keyword === 'p') pointCount++;
        s.skipLine(!ignoredStatements.has(keyword) && keyword !== 'l' && keyword !== 'p');
        continue;
      }
    }
    s.skipBlanks();
    if (!s.atLineEnd()) s.fail(`unexpected '${s.tokenText()}' at the end of the line`);
    s.endLine();
  }

  if (faceCount === 0) {
    if (vertexCount === 0) throw new MeshFormatError(name, 'the file has no vertices and no faces (only comments, blank lines or other statements)');
    const parts = [`${vertexCount} points`];
    if (lineCount > 0) parts.push(`${lineCount} lines`);
    if (pointCount > 0) parts.push(`${pointCount} point elements`);
    throw new MeshFormatError(name, `the file has no faces (${parts.join(', ')} only)`);
  }
  if (maxV.index > vertexCount) {
    s.fail(`face index ${maxV.index} out of range (the file has ${vertexCount} vertices)`, maxV.line);
  }
  if (maxVt.index > texcoordCount) {
    s.fail(`texture coordinate index ${maxVt.index} out of range (the file has ${texcoordCount} texture coordinates)`, maxVt.line);
  }
  if (maxVn.index > normalCount) {
    s.fail(`normal index ${maxVn.index} out of range (the file has ${normalCount} normals)`, maxVn.line);
  }

  const P = positions.trimmed();
  const offsets = faceOffsets.trimmed();
  const corners = cornerVertex.trimmed();
  const triangles = new Int32Array(3 * (corners.length - 2 * faceCount));
  for (let f = 0, t = 0; f < faceCount; f++) {
    t += 3 * triangulatePolygon(P, corners, offsets[f], offsets[f + 1] - offsets[f], triangles, t);
  }
  const obj: ObjRecords = {
    texcoords: texcoords.trimmed(),
    texcoordOffsets: texcoordOffsets.trimmed(),
    normalCount,
    faceOffsets: offsets,
    cornerVertex: corners,
    cornerTexcoord: cornerTexcoord.trimmed(),
    cornerNormal: cornerNormal.trimmed(),
    statements,
  };
  return { name, positions: P, triangles, polygonCount: faceCount, obj };
}
