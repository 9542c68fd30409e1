// Geomview OFF reader (text): headers OFF, COFF, NOFF, CNOFF, STOFF (texture, colour and normal
// values after x y z are skipped), `#` comments, counts on the header line or the next one,
// polygon faces `n i1 .. in [colour]` with 0-based indices. Refused with MeshFormatError: other
// headers (4OFF, nOFF, binary OFF), counts that do not match the data, indices out of range,
// non-finite or unreadable numbers, faces with fewer than 3 vertices, no faces.
import { MAX_FACES, MAX_VERTICES, MeshFormatError, type MeshReadLimits, type ParsedMesh } from './mesh_types';
import { TextScanner, checkTextBytes, toBytes } from './text_scanner';
import { overusedVertex, triangulatePolygon } from './polygon_triangulation';

/** Moves to the next token, across line ends; false at the end of the file. */
function nextToken(s: TextScanner): boolean {
  for (;;) {
    s.skipBlanks();
    if (!s.atLineEnd()) return true;
    if (s.eof()) return false;
    s.endLine();
  }
}

/** Skips the rest of the current line (extra per-vertex or per-face values). */
function skipRest(s: TextScanner): void {
  for (s.skipBlanks(); !s.atLineEnd(); s.skipBlanks()) s.pos = s.tokenEnd();
  s.endLine();
}

function readCount(s: TextScanner, what: string, limit: number, plural = what + 's'): number {
  if (!nextToken(s)) throw new MeshFormatError(s.name, `the file ends before the ${what} count`);
  const value = s.readNumber(what + ' count');
  if (!Number.isInteger(value) || value < 0) s.fail(`the ${what} count ${value} is not a whole number`);
  if (value > limit) s.fail(`the header declares ${value.toLocaleString('en-US')} ${plural}, more than the limit of ${limit.toLocaleString('en-US')}`);
  return value;
}

/**
 * Reads an OFF file.
 * @param[in] name  file name, used in error messages
 * @param[in] text    the file's text or bytes
 * @param[in] limits  optional lower vertex / face limits (defaults MAX_VERTICES, MAX_FACES)
 * @returns positions and triangles (polygons triangulated); no `obj` records
 * @throws MeshFormatError naming the file, the reason and the line
 */
export function parseOff(name: string, text: string | Uint8Array, limits: MeshReadLimits = {}): ParsedMesh {
  const bytes = toBytes(text);
  if (/^\s*(ST)?C?N?4?n?OFF[ \t]+BINARY/.test(String.fromCharCode(...bytes.subarray(0, 64)))) {
    throw new MeshFormatError(name, 'binary OFF files are not supported; save it as text OFF, PLY or OBJ', 1);
  }
  const s: TextScanner = new TextScanner(name, bytes, checkTextBytes(name, bytes));
  if (!nextToken(s)) throw new MeshFormatError(name, 'the file has no OFF header (only comments or blank lines)');
  const keyword = s.tokenText();
  const match = /^(ST)?(C)?(N)?(4)?(n)?OFF$/.exec(keyword);
  if (!match) s.fail(`the file does not start with an OFF header (found '${keyword}')`);
  if (match[4] || match[5]) s.fail(`${keyword} files (vertices that are not 3D) are not supported`);
  s.pos = s.tokenEnd();
  s.skipBlanks();
  if (!s.atLineEnd() && s.tokenText() === 'BINARY') s.fail('binary OFF files are not supported; save it as text OFF, PLY or OBJ');
  const vertexCount = readCount(s, 'vertex', Math.min(limits.maxVertices ?? MAX_VERTICES, MAX_VERTICES), 'vertices');
  const faceCount = readCount(s, 'face', Math.min(limits.maxFaces ?? MAX_FACES, MAX_FACES));
  s.skipBlanks();
  if (!s.atLineEnd()) readCount(s, 'edge', Number.MAX_SAFE_INTEGER); // not used; some writers omit it
  // Every vertex needs at least "0 0 0\n": refuse impossible counts before allocating.
  if (vertexCount * 6 > bytes.length) {
    s.fail(`the header declares ${vertexCount} vertices, more than the file could hold (the counts are wrong or the file is truncated)`);
  }
  skipRest(s);
  const positions = new Float64Array(3 * vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    if (!nextToken(s)) throw new MeshFormatError(name, `the file ends after ${v} of the ${vertexCount} vertices the header declares`);
    for (let i = 0; i < 3; i++) {
      s.skipBlanks();
      if (s.atLineEnd()) s.fail(`a vertex needs 3 coordinates, this one has ${i}`);
      positions[3 * v + i] = s.readNumber('coordinate');
    }
    skipRest(s);
  }
  if (faceCount === 0) throw new MeshFormatError(name, `the file has no faces (${vertexCount} points only)`);
  if (faceCount * 6 > bytes.length) {
    s.fail(`the header declares ${faceCount} faces, more than the file could hold (the counts are wrong or the file is truncated)`);
  }
  const offsets = new Int32Array(faceCount + 1);
  let corners = new Int32Array(3 * faceCount), cornerCount = 0, triangleCount = 0;
  for (let f = 0; f < faceCount; f++) {
    if (!nextToken(s)) throw new MeshFormatError(name, `the file ends after ${f} of the ${faceCount} faces the header declares`);
    const line = s.line;
    const n = s.readNumber('face size');
    if (!Number.isInteger(n) || n < 3) s.fail(`a face needs at least 3 vertices, this one has ${n}`);
    if (cornerCount + n > corners.length) {
      const grown = new Int32Array(Math.max(2 * corners.length, cornerCount + n));
      grown.set(corners);
      corners = grown;
    }
    for (let i = 0; i < n; i++) {
      s.skipBlanks();
      if (s.atLineEnd()) s.fail(`the face lists ${i} of its ${n} vertices`, line);
      const index = s.readNumber('vertex index');
      if (!Number.isInteger(index) || index < 0 || index >= vertexCount) {
        s.fail(`face index ${index} out of range (the file has ${vertexCount} vertices; OFF indices start at 0)`);
      }
      corners[cornerCount++] = index;
    }
    const overused = overusedVertex(corners, offsets[f], n);
    if (overused >= 0) s.fail(`the face visits vertex ${overused} more than twice (not a polygon)`, line);
    offsets[f + 1] = cornerCount;
    triangleCount += n - 2;
    skipRest(s);
  }
  if (nextToken(s)) {
    s.fail(`more data after the ${vertexCount} vertices and ${faceCount} faces the header declares (the counts are wrong)`);
  }
  const triangles = new Int32Array(3 * triangleCount);
  for (let f = 0, t = 0; f < faceCount; f++) {
    t += 3 * triangulatePolygon(positions, corners, offsets[f], offsets[f + 1] - offsets[f], triangles, t);
  }
  return { name, positions, triangles, polygonCount: faceCount };
}
