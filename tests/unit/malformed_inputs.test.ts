import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MAX_FACES, MAX_MESH_FILE_BYTES, MAX_VERTICES, MeshFormatError } from '../../web/core/mesh_types';
import { parseMeshFile } from '../../web/core/parse_mesh';
import { malformedCases, malformedDir } from './support/malformed_corpus';

const text = (s: string): Uint8Array => new TextEncoder().encode(s);
const assimpDir = fileURLToPath(new URL('../../../shared/data/malformed/', import.meta.url));

interface Expected { about: string; message: string; line?: number }
const expected: Record<string, Expected> = JSON.parse(readFileSync(malformedDir + 'EXPECTED.json', 'utf8'));

function refusal(name: string, bytes: Uint8Array): MeshFormatError {
  try {
    parseMeshFile(name, bytes);
  } catch (e) {
    if (e instanceof MeshFormatError) return e;
    throw e;
  }
  throw new Error(`${name} was read without complaint`);
}

describe('malformed corpus (tests/fixtures/malformed/, see EXPECTED.json)', () => {
  const files = readdirSync(malformedDir).filter((f) => f !== 'EXPECTED.json').sort();

  it('holds at least 30 files, each listed in EXPECTED.json, and matches its generator', () => {
    expect(files.length).toBeGreaterThanOrEqual(30);
    expect(files).toEqual(Object.keys(expected).sort());
    for (const c of malformedCases()) {
      expect(new Uint8Array(readFileSync(malformedDir + c.file)), c.file).toEqual(c.bytes);
      expect(expected[c.file].message).toBe(c.message);
    }
  });

  for (const file of files) {
    const e = expected[file];
    it(`${file} (${e?.about}): "${e?.message}"${e?.line ? ` at line ${e.line}` : ''}`, () => {
      const err = refusal(file, new Uint8Array(readFileSync(malformedDir + file)));
      expect(err.file).toBe(file);
      expect(err.message.startsWith(file)).toBe(true);
      expect(err.reason).toContain(e.message);
      expect(err.line).toBe(e.line);
      if (e.line !== undefined) expect(err.message).toContain(`${file}, line ${e.line}: `);
    });
  }
});

// The assimp OBJ edge cases: each is read (with the stated counts) or refused with a reason.
// v = vertices, f = faces in the file, t = triangles after triangulation.
const assimp: Record<string, { v: number; f: number; t: number } | { refused: string; line?: number }> = {
  'WusonOBJ.obj': { v: 2117, f: 3732, t: 3732 },
  'box.obj': { v: 8, f: 6, t: 12 },
  'box_UTF16BE.obj': { refused: 'the file is UTF-16 text (it starts with a byte order mark)' },
  // Its long face walks the 4 corners of one side dozens of times: not a polygon.
  'box_longline.obj': { refused: 'the face visits vertex 1 more than twice (not a polygon)', line: 24 },
  'box_mat_with_spaces.obj': { v: 8, f: 6, t: 12 },
  'box_without_lineending.obj': { v: 8, f: 6, t: 12 },
  'concave_polygon.obj': { v: 64, f: 1, t: 64 }, // a 66-corner keyhole polygon (see obj_parser.test.ts)
  'cube_mtllib_after_g.obj': { v: 8, f: 12, t: 12 },
  'cube_usemtl.obj': { v: 8, f: 12, t: 12 },
  'cube_with_vertexcolors.obj': { v: 8, f: 12, t: 12 },
  'cube_with_vertexcolors_uni.obj': { v: 8, f: 12, t: 12 },
  'empty_mat.obj': { v: 130, f: 256, t: 256 },
  'multiple_spaces.obj': { v: 4, f: 1, t: 1 },
  // "3.1+e2" is not a number (assimp reads 3.1 and drops the rest).
  'number_formats.obj': { refused: "cannot read the coordinate '3.1+e2' (not a number)", line: 11 },
  'point_cloud.obj': { refused: 'the file has no faces (3 points only)' },
  'regr01.obj': { v: 2108, f: 2710, t: 2710 },
  'regr_3429812.obj': { v: 4, f: 3, t: 4 },
  'space_in_material_name.obj': { v: 64, f: 1, t: 64 },
  'spider.obj': { v: 762, f: 1368, t: 1368 },
  'testline.obj': { refused: 'the file has no faces (8 points, 6 lines only)' },
  'testmixed.obj': { v: 8, f: 6, t: 12 }, // its l and p elements are skipped
  'testpoints.obj': { refused: 'the file has no faces (8 points, 6 point elements only)' },
};

describe.skipIf(!existsSync(assimpDir))('assimp OBJ edge cases (../shared/data/malformed)', () => {
  it('lists every file of the folder', () => {
    expect(readdirSync(assimpDir).filter((f) => f.endsWith('.obj')).sort()).toEqual(Object.keys(assimp).sort());
  });

  for (const [file, outcome] of Object.entries(assimp)) {
    const label = 'refused' in outcome ? `refuses: ${outcome.refused}` : `reads ${outcome.v} v, ${outcome.f} f, ${outcome.t} triangles`;
    it(`${file} ${label}`, () => {
      const bytes = new Uint8Array(readFileSync(assimpDir + file));
      if ('refused' in outcome) {
        const err = refusal(file, bytes);
        expect(err.reason).toContain(outcome.refused);
        expect(err.line).toBe(outcome.line);
        return;
      }
      const m = parseMeshFile(file, bytes);
      expect(m.positions.length).toBe(3 * outcome.v);
      expect(m.polygonCount).toBe(outcome.f);
      expect(m.triangles.length).toBe(3 * outcome.t);
      for (const x of m.positions) expect(Number.isFinite(x)).toBe(true);
      for (const i of m.triangles) expect(i >= 0 && i < outcome.v).toBe(true);
    });
  }

  it('reads what the tricky files are about: colours ignored, names with spaces, CRLF, Latin-1', () => {
    const read = (f: string) => parseMeshFile(f, new Uint8Array(readFileSync(assimpDir + f)));
    const colours = read('cube_with_vertexcolors.obj');
    expect(Array.from(colours.positions.subarray(0, 6))).toEqual([0, 0, 0, 0, 0, 1]);
    expect(read('box_mat_with_spaces.obj').obj!.statements.map((s) => s.text)).toContain('usemtl Material name with many, many spaces');
    expect(read('cube_mtllib_after_g.obj').obj!.statements.map((s) => s.text)).toEqual(['g Object', 'mtllib cube_mtllib_after_g.mat', 'usemtl MyMaterial']);
    expect(read('regr01.obj').obj!.statements.map((s) => s.text)).toContain('usemtl Terraindæk');
    const spaces = read('multiple_spaces.obj');
    expect(Array.from(spaces.positions)).toEqual([1, 2, 3, 2, 3, 1, 3, 1, 2, 1, 2, 3]);
    expect(Array.from(spaces.obj!.texcoordOffsets)).toEqual([0, 3, 6, 9, 12]);
  });
});

describe('size limits', () => {
  it('refuses files above MAX_MESH_FILE_BYTES before reading them', () => {
    const big = new Uint8Array(16);
    Object.defineProperty(big, 'length', { value: MAX_MESH_FILE_BYTES + 1 }); // no need to allocate 256 MiB
    for (const name of ['huge.obj', 'huge.ply', 'huge.off']) {
      expect(refusal(name, big).reason).toBe('the file is 256.0 MiB, more than the 256 MiB limit');
    }
  });

  it('refuses vertex and face counts above the limits (MAX_VERTICES by default, or lower ones)', () => {
    const tri = text('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n');
    expect(() => parseMeshFile('t.obj', tri, { maxVertices: 2 })).toThrow('t.obj, line 3: the mesh has more than 2 vertices (the limit)');
    expect(() => parseMeshFile('t.obj', tri, { maxFaces: 1 })).toThrow('t.obj, line 5: the mesh has more than 1 faces (the limit)');
    expect(parseMeshFile('t.obj', tri, { maxVertices: 3, maxFaces: 2 }).polygonCount).toBe(2);
    const plyHeader = (v: number, f: number) => text(`ply\nformat ascii 1.0\nelement vertex ${v}\nproperty float x\nproperty float y\n` +
      `property float z\nelement face ${f}\nproperty list uchar int vertex_indices\nend_header\n`);
    expect(refusal('a.ply', plyHeader(MAX_VERTICES + 1, 1)).reason).toBe('the mesh has 5,000,001 vertices, more than the limit of 5,000,000');
    expect(refusal('a.ply', plyHeader(3, MAX_FACES + 1)).reason).toBe('the mesh has 10,000,001 faces, more than the limit of 10,000,000');
    expect(refusal('a.off', text(`OFF\n${MAX_VERTICES + 1} 1 0\n`)).reason).toBe('the header declares 5,000,001 vertices, more than the limit of 5,000,000');
  });
});

describe('random damage', () => {
  // Any damaged file is either read into a valid mesh or refused with a MeshFormatError: never
  // another exception, never NaN, never an index out of range.
  const cube = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvt 0 0\nvt 1 0\n' +
    'f 1/1 4/2 3/1 2/2\nf 5 6 7 8\nf 1 2 6 5\nf -7 -6 -2 -3\nf 3 4 8 7\nf 4 1 5 8\n';
  const plyAscii = 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n' +
    'element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n';
  const off = 'OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n4 0 1 2 3\n';
  const plyBinary = (() => {
    const head = text('ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n' +
      'element face 2\nproperty list uchar uint vertex_indices\nend_header\n');
    const body = new DataView(new ArrayBuffer(96 + 2 * 13));
    [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0].forEach((x, i) => body.setFloat64(8 * i, x));
    [[0, 1, 2], [0, 2, 3]].forEach((f, k) => { body.setUint8(96 + 13 * k, 3); f.forEach((i, j) => body.setUint32(97 + 13 * k + 4 * j, i)); });
    return new Uint8Array([...head, ...new Uint8Array(body.buffer)]);
  })();
  const sources: Array<[string, Uint8Array]> = [['c.obj', text(cube)], ['p.ply', text(plyAscii)], ['o.off', text(off)], ['b.ply', plyBinary]];

  it('reads each damaged file correctly or refuses it with a MeshFormatError', () => {
    fc.assert(fc.property(
      fc.integer({ min: 0, max: sources.length - 1 }),
      fc.array(fc.tuple(fc.nat(), fc.integer({ min: 0, max: 255 }), fc.integer({ min: 0, max: 2 })), { minLength: 1, maxLength: 4 }),
      (which, edits) => {
        const [name, source] = sources[which];
        let bytes = source.slice();
        for (const [at, value, op] of edits) {
          const i = at % (bytes.length + 1);
          if (op === 0 && i < bytes.length) bytes[i] = value; // replace
          else if (op === 1) bytes = new Uint8Array([...bytes.subarray(0, i), value, ...bytes.subarray(i)]); // insert
          else bytes = bytes.subarray(0, i); // truncate
        }
        let mesh;
        try {
          mesh = parseMeshFile(name, bytes);
        } catch (e) {
          expect(e).toBeInstanceOf(MeshFormatError);
          expect((e as MeshFormatError).message.startsWith(name)).toBe(true);
          return;
        }
        const n = mesh.positions.length / 3;
        for (const x of mesh.positions) expect(Number.isFinite(x)).toBe(true);
        for (const i of mesh.triangles) expect(Number.isInteger(i) && i >= 0 && i < n).toBe(true);
        expect(mesh.triangles.length).toBeGreaterThan(0);
      }), { numRuns: 3000 });
  });
});
