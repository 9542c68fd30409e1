// The malformed mesh corpus of tests/fixtures/malformed/: every file the readers must refuse,
// with the message fragment (and line) they must give. The committed files and EXPECTED.json are
// this module's output; regenerate them with
//   npx tsx tests/unit/support/malformed_corpus.ts
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export interface MalformedCase {
  /** File name in tests/fixtures/malformed/. */
  file: string;
  /** What the file is, for people reading EXPECTED.json. */
  about: string;
  /** A fragment the error message must contain. */
  message: string;
  /** The line the error must name, when it applies. */
  line?: number;
  bytes: Uint8Array;
}

const text = (s: string): Uint8Array => new TextEncoder().encode(s);
const tri = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';
const cube8 = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n';
const cubeOffVertices = '0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n';
const cubeOffFaces = ['4 0 3 2 1', '4 4 5 6 7', '4 0 1 5 4', '4 1 2 6 5', '4 2 3 7 6', '4 3 0 4 7'];

function utf16(s: string, littleEndian: boolean, bom: boolean): Uint8Array {
  const out = new Uint8Array((bom ? 2 : 0) + 2 * s.length);
  const view = new DataView(out.buffer);
  if (bom) view.setUint16(0, 0xfeff, littleEndian);
  for (let i = 0; i < s.length; i++) view.setUint16((bom ? 2 : 0) + 2 * i, s.charCodeAt(i), littleEndian);
  return out;
}

/** Deterministic pseudo-random bytes (a linear congruential generator). */
function junk(n: number, seed: number): Uint8Array {
  const out = new Uint8Array(n);
  let x = seed >>> 0;
  for (let i = 0; i < n; i++) {
    x = (Math.imul(x, 1664525) + 1013904223) >>> 0;
    out[i] = x >>> 24;
  }
  return out;
}

function concat(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) { out.set(p, o); o += p.length; }
  return out;
}

/** A binary little-endian PLY with float x y z and uchar/int faces, optionally cut short. */
function binaryPly(vertices: number[], faces: number[][], options: { declaredVertices?: number; cutAt?: number } = {}): Uint8Array {
  const header = text(
    'ply\nformat binary_little_endian 1.0\n' +
    `element vertex ${options.declaredVertices ?? vertices.length / 3}\nproperty float x\nproperty float y\nproperty float z\n` +
    `element face ${faces.length}\nproperty list uchar int vertex_indices\nend_header\n`,
  );
  const body = new Uint8Array(4 * vertices.length + faces.reduce((n, f) => n + 1 + 4 * f.length, 0));
  const view = new DataView(body.buffer);
  let o = 0;
  for (const x of vertices) { view.setFloat32(o, x, true); o += 4; }
  for (const f of faces) {
    view.setUint8(o++, f.length);
    for (const i of f) { view.setInt32(o, i, true); o += 4; }
  }
  const all = concat(header, body);
  return options.cutAt === undefined ? all : all.subarray(0, header.length + options.cutAt);
}

const cubeVerts = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1];
const cubeFaces = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]];
const asciiPlyHeader = (vertices: number, faces: number): string =>
  `ply\nformat ascii 1.0\nelement vertex ${vertices}\nproperty float x\nproperty float y\nproperty float z\n` +
  `element face ${faces}\nproperty list uchar int vertex_indices\nend_header\n`;

export function malformedCases(): MalformedCase[] {
  const cases: MalformedCase[] = [];
  const add = (file: string, about: string, bytes: Uint8Array | string, message: string, line?: number): void => {
    cases.push({ file, about, bytes: typeof bytes === 'string' ? text(bytes) : bytes, message, line });
  };
  // OBJ: not text, or nothing in it
  add('empty.obj', 'zero bytes', '', 'the file is empty');
  add('only_comments.obj', 'comments and blank lines only', '# made by hand\n#\n\n# nothing else\n', 'no vertices and no faces');
  add('whitespace_only.obj', 'blanks, tabs and line ends only', '  \n\t\t\n\r\n   ', 'no vertices and no faces');
  add('utf16le_bom.obj', 'UTF-16 little endian with a byte order mark', utf16(tri + 'f 1 2 3\n', true, true), 'UTF-16');
  add('utf16be_no_bom.obj', 'UTF-16 big endian without a byte order mark', utf16(cube8 + 'f 1 2 3\n', false, false), 'looks like UTF-16');
  add('junk_bytes.obj', 'pseudo-random bytes', junk(3000, 7), 'binary data');
  add('png_renamed.obj', 'a PNG header renamed to .obj',
    concat(new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13]), text('IHDR'), junk(200, 3)), 'binary data');
  add('control_bytes.obj', 'a text mesh with a line of control bytes', tri + '\x01\x02\x03 junk\nf 1 2 3\n', 'binary data (byte 0x01)', 4);
  add('truncated_zip.obj', 'the start of a zip archive', concat(text('PK\x03\x04'), junk(100, 5)), 'zip archive');
  add('gzipped.obj', 'gzip magic bytes', concat(new Uint8Array([0x1f, 0x8b, 8, 0]), junk(100, 9)), 'gzip-compressed');
  // OBJ: indices
  add('index_zero.obj', 'a 0 index (OBJ starts at 1)', tri + 'f 0 1 2\n', 'face index 0 is invalid', 4);
  add('index_out_of_range.obj', 'an index past the last vertex', tri + 'f 1 2 3\nf 1 2 9001\n', 'face index 9001 out of range (the file has 3 vertices)', 5);
  add('relative_before_first.obj', 'a negative index before the first vertex', tri + 'f -1 -2 -4\n', 'relative face index -4 points before the first one', 4);
  add('vt_out_of_range.obj', 'a texture index past the last vt', tri + 'vt 0 0\nf 1/1 2/1 3/5\n', 'texture coordinate index 5 out of range (the file has 1 texture coordinates)', 5);
  add('vn_out_of_range.obj', 'a normal index past the last vn', tri + 'vn 0 0 1\nf 1//1 2//1 3//3\n', 'normal index 3 out of range (the file has 1 normals)', 5);
  add('face_float_index.obj', 'a fractional face index', tri + 'f 1.5 2 3\n', "cannot read the face corner '1.5'", 4);
  add('face_bad_corner.obj', 'letters in a face corner', tri + 'f 1/a/2 2 3\n', "cannot read the face corner '1/a/2'", 4);
  add('face_two_vertices.obj', 'a face with 2 vertices', tri + 'f 1 2\n', 'a face needs at least 3 vertices, this one has 2', 4);
  add('face_one_vertex.obj', 'a face with 1 vertex after good ones', tri + 'f 1 2 3\nf 3\n', 'a face needs at least 3 vertices, this one has 1', 5);
  add('face_overused_vertex.obj', 'a polygon that visits a vertex three times', cube8 + 'f 1 2 1 3 1 4\n', 'visits vertex 1 more than twice', 9);
  // OBJ: numbers
  add('nan_coordinate.obj', 'a NaN coordinate', 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n', "the coordinate 'nan' is not a finite number", 2);
  add('inf_coordinate.obj', 'an infinite coordinate', 'v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n', "the coordinate '-inf' is not a finite number", 3);
  add('overflow_coordinate.obj', 'a coordinate too big for a double', 'v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n', "the coordinate '1e999' is too large", 2);
  add('bad_number.obj', 'two decimal points', 'v 0 0 0\nv 1.2.3 0 0\nv 0 1 0\nf 1 2 3\n', "cannot read the coordinate '1.2.3'", 2);
  add('comma_decimal.obj', 'decimal commas', 'v 0,5 1,0 2,0\nv 0 0 0\nv 0 1 0\nf 1 2 3\n', "cannot read the coordinate '0,5'", 1);
  add('two_coordinates.obj', 'a vertex with 2 coordinates', 'v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n', 'a vertex needs 3 coordinates, this one has 2', 2);
  add('vertex_no_coordinates.obj', 'a bare v', 'v 0 0 0\nv\nv 0 1 0\nf 1 2 3\n', 'a vertex needs 3 coordinates, this one has 0', 2);
  add('trailing_text_on_vertex.obj', 'text after the coordinates', 'v 0 0 0 red\nv 1 0 0\nv 0 1 0\nf 1 2 3\n', "cannot read the vertex value 'red'", 1);
  // OBJ: no faces, truncation
  add('points_only.obj', 'a point cloud', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n', 'the file has no faces (4 points only)');
  add('lines_only.obj', 'polylines, no faces', tri + 'l 1 2\nl 2 3\n', 'the file has no faces (3 points, 2 lines only)');
  add('truncated_in_face.obj', 'a cube cut inside its last face', cube8 + 'f 1 2 3 4\nf 5 6', 'a face needs at least 3 vertices, this one has 2', 10);
  add('truncated_in_vertex.obj', 'cut inside a vertex line', cube8 + 'f 1 2 3 4\nv 0.5 0.25', 'a vertex needs 3 coordinates, this one has 2', 10);
  // other formats by content or extension
  add('cube.stl', 'an ASCII STL', 'solid cube\n facet normal 0 0 1\n  outer loop\n', 'STL files are not supported');
  add('points.xyz', 'an unknown format', '0 0 0\n1 0 0\n0 1 0\n', "unknown mesh format '.xyz'");
  // PLY
  add('ply_no_end_header.ply', 'a header that never ends', 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n', "no 'end_header' line");
  add('ply_bad_format.ply', 'an unknown data format', 'ply\nformat binary_middle_endian 1.0\nend_header\n', "unknown format 'binary_middle_endian'", 2);
  add('ply_bad_type.ply', 'a misspelt property type', 'ply\nformat ascii 1.0\nelement vertex 3\nproperty flot x\nend_header\n', 'unknown property type', 4);
  add('ply_no_z.ply', 'vertices without z',
    'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n', "the vertex element has no 'z' property");
  add('ply_no_face_list.ply', 'a face element without indices',
    'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty int material\nend_header\n0 0 0\n1 0 0\n0 1 0\n0\n',
    "the face element has no 'vertex_indices' list");
  add('ply_property_before_element.ply', 'a property outside any element', 'ply\nformat ascii 1.0\nproperty float x\nend_header\n', 'comes before any element', 3);
  add('ply_ascii_truncated.ply', 'ASCII data cut in the vertices', asciiPlyHeader(8, 6) + '0 0 0\n1 0 0\n1 1 0\n0 1', 'the file ends early (in vertex 4 of 8)');
  add('ply_ascii_index_out_of_range.ply', 'an ASCII face index past the vertices', asciiPlyHeader(3, 1) + '0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n',
    'vertex index 3 out of range (the file has 3 vertices; PLY indices start at 0)', 13);
  add('ply_ascii_nan.ply', 'an ASCII NaN coordinate', asciiPlyHeader(3, 1) + '0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n', "the coordinate 'nan' is not a finite number", 11);
  add('ply_ascii_face_two.ply', 'an ASCII face with 2 vertices', asciiPlyHeader(3, 1) + '0 0 0\n1 0 0\n0 1 0\n2 0 1\n', 'face 1 has 2 vertices (a face needs at least 3)');
  add('ply_no_faces.ply', 'a PLY point cloud',
    'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n', 'the file has no faces (3 points only)');
  add('ply_binary_truncated_vertices.ply', 'binary data cut in the vertices', binaryPly(cubeVerts, cubeFaces, { cutAt: 50 }), 'the binary data ends early');
  add('ply_binary_truncated_faces.ply', 'binary data cut in the faces', binaryPly(cubeVerts, cubeFaces, { cutAt: 96 + 2 * 17 + 5 }), 'the binary data ends early (in face 3 of 6)');
  add('ply_binary_huge_count.ply', 'a vertex count far beyond the data', binaryPly(cubeVerts, cubeFaces, { declaredVertices: 4_000_000 }),
    'the binary data ends early: 4000000 vertex records need at least 48000000 bytes');
  add('ply_binary_bad_index.ply', 'a binary face index past the vertices', binaryPly(cubeVerts, [[0, 1, 2], [0, 2, 99]]),
    'face 2 uses vertex index 99, out of range (the file has 8 vertices');
  add('ply_binary_nan.ply', 'a binary NaN coordinate', binaryPly([0, 0, 0, 1, NaN, 0, 0, 1, 0], [[0, 1, 2]]), 'vertex 2 has a non-finite coordinate (NaN)');
  // OFF
  add('off_fewer_faces.off', 'the header declares more faces than the file has',
    'OFF\n8 6 12\n' + cubeOffVertices + cubeOffFaces.slice(0, 5).join('\n') + '\n', 'the file ends after 5 of the 6 faces the header declares');
  add('off_more_faces.off', 'the header declares fewer faces than the file has',
    'OFF\n8 4 12\n' + cubeOffVertices + cubeOffFaces.join('\n') + '\n', 'more data after the 8 vertices and 4 faces the header declares', 15);
  add('off_fewer_vertices.off', 'the header declares more vertices than the file has', 'OFF\n9 0 0\n' + cubeOffVertices,
    'the file ends after 8 of the 9 vertices the header declares');
  add('off_index_out_of_range.off', 'an index past the vertices (OFF starts at 0)',
    'OFF\n8 6 12\n' + cubeOffVertices + cubeOffFaces.slice(0, 5).join('\n') + '\n4 3 0 4 8\n', 'face index 8 out of range (the file has 8 vertices; OFF indices start at 0)', 16);
  add('off_face_short.off', 'a face listing fewer indices than its size', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n', 'the face lists 3 of its 4 vertices', 6);
  add('off_face_two.off', 'a face of 2 vertices', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n', 'a face needs at least 3 vertices, this one has 2', 6);
  add('off_bad_header.off', 'a misspelt header', 'OFX\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n', "does not start with an OFF header (found 'OFX')", 1);
  add('off_binary.off', 'binary OFF', concat(text('OFF BINARY\n'), new Uint8Array([0, 0, 0, 3, 0, 0, 0, 1])), 'binary OFF files are not supported', 1);
  add('off_4d.off', 'a 4D OFF', '4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n', '4OFF files (vertices that are not 3D) are not supported', 1);
  add('off_nan.off', 'a NaN coordinate', 'OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n', "the coordinate 'NaN' is not a finite number", 4);
  add('off_no_faces.off', 'an OFF point set', 'OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n', 'the file has no faces (3 points only)');
  add('off_counts_missing.off', 'a header without counts', 'OFF\n', 'the file ends before the vertex count');
  return cases;
}

export const malformedDir = fileURLToPath(new URL('../../fixtures/malformed/', import.meta.url));

/** Writes the corpus and EXPECTED.json into tests/fixtures/malformed/. */
export function writeMalformedCorpus(dir = malformedDir): void {
  mkdirSync(dir, { recursive: true });
  const expected: Record<string, { about: string; message: string; line?: number }> = {};
  for (const c of malformedCases()) {
    writeFileSync(dir + c.file, c.bytes);
    expected[c.file] = { about: c.about, message: c.message, ...(c.line === undefined ? {} : { line: c.line }) };
  }
  writeFileSync(dir + 'EXPECTED.json', JSON.stringify(expected, null, 2) + '\n');
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) writeMalformedCorpus();
