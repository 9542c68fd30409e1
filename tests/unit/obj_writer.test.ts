import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import type { ParsedMesh } from '../../web/core/mesh_types';
import { parseObj } from '../../web/core/obj_parser';
import { parseOff } from '../../web/core/off_parser';
import { writeCageObj, writeObj } from '../../web/core/obj_writer';

const fixtures = fileURLToPath(new URL('../fixtures/', import.meta.url));
const shared = fileURLToPath(new URL('../../../shared/data/', import.meta.url));

/** Every OBJ of tests/fixtures/ and, when present, of ../shared/data/{meshes,cages,pairs,deformed}. */
function roundTripFiles(): string[] {
  const dirs = [fixtures, ...['meshes', 'cages', 'pairs', 'deformed'].map((d) => shared + d + '/')];
  return dirs.filter((d) => existsSync(d)).flatMap((d) =>
    readdirSync(d).filter((f) => f.endsWith('.obj')).map((f) => d + f));
}

function sameArray(a: ArrayLike<number>, b: ArrayLike<number>, what: string): void {
  expect(a.length, what + ' count').toBe(b.length);
  for (let i = 0; i < a.length; i++) {
    if (a[i] !== b[i]) expect(`${what}[${i}] = ${b[i]}`).toBe(`${what}[${i}] = ${a[i]}`);
  }
}

/** Same v, vt and f records, same groups and materials in the same places. */
function expectSameRecords(a: ParsedMesh, b: ParsedMesh): void {
  sameArray(a.positions, b.positions, 'v');
  sameArray(a.obj!.texcoords, b.obj!.texcoords, 'vt');
  sameArray(a.obj!.texcoordOffsets, b.obj!.texcoordOffsets, 'vt offsets');
  sameArray(a.obj!.faceOffsets, b.obj!.faceOffsets, 'face offsets');
  sameArray(a.obj!.cornerVertex, b.obj!.cornerVertex, 'f vertex');
  sameArray(a.obj!.cornerTexcoord, b.obj!.cornerTexcoord, 'f texcoord');
  sameArray(a.triangles, b.triangles, 'triangles');
  const placed = (m: ParsedMesh) => m.obj!.statements.filter((s) => !s.text.startsWith('mtllib'));
  expect(placed(b)).toEqual(placed(a));
  const libs = (m: ParsedMesh) => m.obj!.statements.filter((s) => s.text.startsWith('mtllib')).map((s) => s.text);
  expect(libs(b)).toEqual(libs(a));
}

describe('writeObj round trip: parse -> write rest pose -> parse gives identical v/vt/f records', () => {
  const files = roundTripFiles();
  it('finds the fixtures', () => expect(files.length).toBeGreaterThanOrEqual(15));
  for (const path of files) {
    it(path.replace(/.*\/(shared\/data|fixtures)\//, '$1/'), () => {
      const name = path.slice(path.lastIndexOf('/') + 1);
      const a = parseObj(name, readFileSync(path));
      const text = writeObj(a, a.positions);
      const b = parseObj(name, text);
      expectSameRecords(a, b);
      // Writing again is a fixed point: byte-identical text.
      expect(writeObj(b, b.positions)).toBe(text);
    });
  }
});

describe('writeObj', () => {
  const source = [
    'mtllib m.mtl', 'v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'v 0.5 0.5 1',
    'vt 0 0', 'vt 1 0', 'vt 1 1', 'vt 0 1 0.5',
    'g base', 'usemtl stone', 'f -5/1 -2/4 -3/3 -4/2', 'g roof', 'usemtl tile',
    'f 1/1 2/2 5/3', 'f 2 3 5', 'f 3 4 5', 'f 4 1 5', 's 1',
  ].join('\n');

  it('writes polygons as in the file with positive indices, vt, groups and materials (golden text)', () => {
    const m = parseObj('pyramid.obj', source);
    expect(writeObj(m, m.positions)).toBe([
      '# pyramid.obj: 5 vertices, 5 faces (written by cagedeform)',
      'mtllib m.mtl', 'v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'v 0.5 0.5 1',
      'vt 0 0', 'vt 1 0', 'vt 1 1', 'vt 0 1 0.5',
      'g base', 'usemtl stone', 'f 1/1 4/4 3/3 2/2', 'g roof', 'usemtl tile',
      'f 1/1 2/2 5/3', 'f 2 3 5', 'f 3 4 5', 'f 4 1 5', 's 1', '',
    ].join('\n'));
  });

  it('writes deformed positions in the original vertex order', () => {
    const m = parseObj('pyramid.obj', source);
    const moved = m.positions.map((x, i) => (i % 3 === 2 ? x * 2 + 0.1 : x - 1 / 3));
    const back = parseObj('p.obj', writeObj(m, moved));
    sameArray(back.positions, moved, 'v');
    sameArray(back.obj!.cornerVertex, m.obj!.cornerVertex, 'f vertex');
  });

  it('writes float32 positions with the fewest digits that read back to the same float32', () => {
    const m = parseObj('pyramid.obj', source);
    const f32 = Float32Array.from(m.positions, (x, i) => x + 0.1 * i);
    const text = writeObj(m, f32);
    expect(text).toContain('v 0 0.1 0.2\nv 1.3 0.4 0.5\n'); // not 0.10000000149011612
    const back = parseObj('p.obj', text);
    sameArray(Float32Array.from(back.positions), f32, 'v');
  });

  it('adds area-weighted unit normals that faces reference by vertex index', () => {
    // An octahedron: by symmetry the normal at each vertex is the vertex's own direction.
    const octa = 'v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n' +
      'f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n';
    const m = parseObj('octa.obj', octa);
    const text = writeObj(m, m.positions, { normals: true });
    expect(text).toContain('f 1//1 3//3 5//5\n');
    const back = parseObj('o.obj', text);
    expect(back.obj!.normalCount).toBe(6);
    sameArray(back.obj!.cornerNormal, back.obj!.cornerVertex, 'f normal');
    const vn = text.split('\n').filter((l) => l.startsWith('vn ')).map((l) => l.slice(3));
    expect(vn).toEqual(['1 0 0', '-1 0 0', '0 1 0', '0 -1 0', '0 0 1', '0 0 -1']);
    // Area weighting: vertex 1 is shared by a triangle of area 1 facing +z and one of area 0.05
    // facing +x, so its normal is (0.1, 0, 2) normalised, not the unweighted (1, 0, 1).
    const hinge = parseObj('hinge.obj', 'v 0 0 0\nv 2 0 0\nv 0 1 0\nv 0 0 0.1\nf 1 2 3\nf 1 3 4\n');
    const vn1 = writeObj(hinge, hinge.positions, { normals: true }).split('\n').find((l) => l.startsWith('vn '))!;
    expect(vn1).toBe(`vn ${Math.round(1e6 * 0.1 / Math.hypot(0.1, 2)) / 1e6} 0 ${Math.round(1e6 * 2 / Math.hypot(0.1, 2)) / 1e6}`);
    // With texture coordinates the normal goes third: v/vt/vn.
    const p = parseObj('pyramid.obj', source);
    expect(writeObj(p, p.positions, { normals: true })).toContain('f 1/1/1 2/2/2 5/3/5\nf 2//2 3//3 5//5\n');
  });

  it('writes meshes without OBJ records (PLY, OFF) as triangles', () => {
    const m = parseOff('sq.off', 'OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n');
    expect(writeObj(m, m.positions)).toBe('# sq.off: 4 vertices, 2 faces (written by cagedeform)\n' +
      'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n');
    expect(writeObj(m, m.positions, { normals: true })).toContain('vn 0 0 1\n');
  });

  it('refuses positions of the wrong length or with NaN', () => {
    const m = parseObj('pyramid.obj', source);
    expect(() => writeObj(m, new Float64Array(12))).toThrow(/4 positions given for a mesh of 5 vertices/);
    const bad = m.positions.slice();
    bad[7] = NaN;
    expect(() => writeObj(m, bad)).toThrow(/vertex 3 has a non-finite coordinate/);
  });
});

describe('writeCageObj', () => {
  it('writes a triangle cage that reads back to the same arrays', () => {
    const P = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1.0000000000000002]);
    const T = new Int32Array([0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3]);
    const text = writeCageObj(P, T, 'tetra\ncage');
    expect(text.split('\n')[0]).toBe('# tetra cage');
    const back = parseObj('cage.obj', text);
    sameArray(back.positions, P, 'v');
    sameArray(back.triangles, T, 'f');
  });

  it('refuses indices out of range', () => {
    expect(() => writeCageObj(new Float64Array(9), new Int32Array([0, 1, 3]))).toThrow(/triangle 1 has an index out of range/);
  });
});
