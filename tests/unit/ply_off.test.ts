import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { MeshFormatError } from '../../web/core/mesh_types';
import { parseOff } from '../../web/core/off_parser';
import { detectMeshFormat, parseMeshFile, readMeshFile } from '../../web/core/parse_mesh';
import { parsePly } from '../../web/core/ply_parser';

const humanBody = fileURLToPath(new URL('../../../shared/data/seed/HumanBody_3670.ply', import.meta.url));
const text = (s: string): Uint8Array => new TextEncoder().encode(s);

// A unit cube: 8 vertices, 6 outward quads (0-based), and the fan triangulation of those quads.
const cubeP = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1];
const cubeQ = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]];
const cubeT = cubeQ.flatMap(([a, b, c, d]) => [a, b, c, a, c, d]);

type Scalar = 'int8' | 'uint8' | 'int16' | 'uint16' | 'int32' | 'uint32' | 'float32' | 'float64';
interface Prop { name: string; type: Scalar; value?: (row: number) => number }
const sizes: Record<Scalar, number> = { int8: 1, uint8: 1, int16: 2, uint16: 2, int32: 4, uint32: 4, float32: 4, float64: 8 };
const setters: Record<Scalar, (v: DataView, o: number, x: number, le: boolean) => void> = {
  int8: (v, o, x) => v.setInt8(o, x), uint8: (v, o, x) => v.setUint8(o, x),
  int16: (v, o, x, le) => v.setInt16(o, x, le), uint16: (v, o, x, le) => v.setUint16(o, x, le),
  int32: (v, o, x, le) => v.setInt32(o, x, le), uint32: (v, o, x, le) => v.setUint32(o, x, le),
  float32: (v, o, x, le) => v.setFloat32(o, x, le), float64: (v, o, x, le) => v.setFloat64(o, x, le),
};

/**
 * Writes a binary PLY with DataView: a `material` element before the vertices (scalars and a
 * list, to be skipped), vertices with x, y, z of mixed types in a scrambled order between other
 * properties, and faces with a uint8/uint16 count and int32/uint32 indices plus a trailing flag.
 */
function binaryCubePly(littleEndian: boolean): Uint8Array {
  const vertexProps: Prop[] = [
    { name: 'nx', type: 'float32', value: () => 0.5 },
    { name: 'z', type: 'float64', value: (r) => cubeP[3 * r + 2] },
    { name: 'red', type: 'uint8', value: (r) => 10 * r },
    { name: 'x', type: 'int16', value: (r) => cubeP[3 * r] },
    { name: 'quality', type: 'uint32', value: () => 7 },
    { name: 'y', type: 'float32', value: (r) => cubeP[3 * r + 1] },
  ];
  const countType: Scalar = littleEndian ? 'uint8' : 'uint16';
  const indexType: Scalar = littleEndian ? 'int32' : 'uint32';
  const header =
    `ply\nformat ${littleEndian ? 'binary_little_endian' : 'binary_big_endian'} 1.0\ncomment made by the test\n` +
    'element material 2\nproperty uchar id\nproperty list uchar float weights\nproperty double shine\n' +
    'element vertex 8\n' + vertexProps.map((p) => `property ${p.type} ${p.name}\n`).join('') +
    `element face 6\nproperty list ${countType} ${indexType} vertex_index\nproperty uchar flags\nend_header\n`;
  const bytes = new Uint8Array(4096);
  const view = new DataView(bytes.buffer);
  let o = 0;
  const put = (type: Scalar, x: number): void => { setters[type](view, o, x, littleEndian); o += sizes[type]; };
  for (let m = 0; m < 2; m++) {
    put('uint8', m);
    put('uint8', m + 1);
    for (let k = 0; k <= m; k++) put('float32', 0.25 * k);
    put('float64', 3.5);
  }
  for (let r = 0; r < 8; r++) for (const p of vertexProps) put(p.type, p.value!(r));
  for (const q of cubeQ) {
    put(countType, q.length);
    for (const i of q) put(indexType, i);
    put('uint8', 255);
  }
  const head = text(header);
  const out = new Uint8Array(head.length + o);
  out.set(head);
  out.set(bytes.subarray(0, o), head.length);
  return out;
}

describe('parsePly', () => {
  it('reads ASCII PLY with extra properties, an extra element and polygons', () => {
    const ply =
      'ply\r\nformat ascii 1.0\r\ncomment hello\r\nobj_info test\r\nelement vertex 8\r\nproperty float x\r\nproperty float y\r\n' +
      'property float z\r\nproperty uchar red\r\nelement face 6\r\nproperty list uchar int vertex_indices\r\n' +
      'element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\nend_header\r\n' +
      cubeP.map((x, i) => (i % 3 === 2 ? `${x} 200\r\n` : `${x} `)).join('') +
      cubeQ.map((q) => `4 ${q.join(' ')}\r\n`).join('') + '0 1\r\n';
    const m = parsePly('cube.ply', text(ply));
    expect(Array.from(m.positions)).toEqual(cubeP);
    expect(Array.from(m.triangles)).toEqual(cubeT);
    expect(m.polygonCount).toBe(6);
    expect(m.obj).toBeUndefined();
  });

  for (const littleEndian of [true, false]) {
    it(`reads binary_${littleEndian ? 'little' : 'big'}_endian written with DataView (mixed types, skipped properties and elements)`, () => {
      const m = parsePly('cube.ply', binaryCubePly(littleEndian));
      expect(Array.from(m.positions)).toEqual(cubeP);
      expect(Array.from(m.triangles)).toEqual(cubeT);
      expect(m.polygonCount).toBe(6);
    });
  }

  it('refuses the cube with a byte missing, and with the wrong endianness named', () => {
    const whole = binaryCubePly(true);
    expect(() => parsePly('cut.ply', whole.subarray(0, whole.length - 1))).toThrow(/the binary data ends early \(in face 6 of 6\)/);
    const swapped = new TextDecoder('latin1').decode(whole).replace('binary_little_endian', 'binary_big_endian  ');
    // Same length header, data read big endian: uint8 counts are fine but int32 indices become huge.
    const bytes = Uint8Array.from(swapped, (c) => c.charCodeAt(0));
    expect(() => parsePly('swapped.ply', bytes)).toThrow(MeshFormatError);
  });

  it.skipIf(!existsSync(humanBody))('reads the real binary PLY HumanBody_3670.ply (3670 vertices, 7336 triangles)', () => {
    const bytes = new Uint8Array(readFileSync(humanBody));
    const m = parseMeshFile('HumanBody_3670.ply', bytes);
    expect(m.positions.length).toBe(3 * 3670);
    expect(m.triangles.length).toBe(3 * 7336);
    // Check against a direct read of its layout (float x y z; uchar count + int indices).
    const start = new TextDecoder('latin1').decode(bytes.subarray(0, 1000)).indexOf('end_header\n') + 11;
    const view = new DataView(bytes.buffer, bytes.byteOffset);
    for (const v of [0, 1234, 3669]) {
      for (let k = 0; k < 3; k++) expect(m.positions[3 * v + k]).toBe(view.getFloat32(start + 12 * v + 4 * k, true));
    }
    const faces = start + 12 * 3670;
    for (const f of [0, 5000, 7335]) {
      expect(view.getUint8(faces + 13 * f)).toBe(3);
      for (let k = 0; k < 3; k++) expect(m.triangles[3 * f + k]).toBe(view.getInt32(faces + 13 * f + 1 + 4 * k, true));
    }
  });
});

describe('parseOff', () => {
  it('reads OFF with comments, counts on the header line and polygon faces', () => {
    const off = '# a cube\nOFF 8 6 12 # counts here\n\n' + cubeP.map((x, i) => (i % 3 === 2 ? `${x}\n` : `${x} `)).join('') +
      '# faces\n' + cubeQ.map((q) => `4 ${q.join(' ')}`).join('\n');
    const m = parseOff('cube.off', off);
    expect(Array.from(m.positions)).toEqual(cubeP);
    expect(Array.from(m.triangles)).toEqual(cubeT);
    expect(m.polygonCount).toBe(6);
  });

  it('skips per-vertex colours (COFF), normals (NOFF) and per-face colours', () => {
    const coff = 'COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 0.5 0.5 0.5\n';
    const noff = 'NOFF\n3 1\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n';
    for (const [name, src] of [['c.off', coff], ['n.off', noff]]) {
      const m = parseOff(name, src);
      expect(Array.from(m.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
      expect(Array.from(m.triangles)).toEqual([0, 1, 2]);
    }
  });
});

describe('parseMeshFile', () => {
  const offCube = 'OFF\n8 6 0\n' + cubeP.map((x, i) => (i % 3 === 2 ? `${x}\n` : `${x} `)).join('') + cubeQ.map((q) => `4 ${q.join(' ')}\n`).join('');
  const objCube = cubeP.map((x, i) => (i % 3 === 0 ? `v ${x}` : i % 3 === 2 ? ` ${x}\n` : ` ${x}`)).join('') +
    cubeQ.map((q) => `f ${q.map((i) => i + 1).join(' ')}\n`).join('');

  it('reads every format to the same cube, by extension or by content', () => {
    for (const [name, bytes] of [
      ['cube.obj', text(objCube)], ['cube.OFF', text(offCube)], ['cube.ply', binaryCubePly(true)],
      ['no-extension', text(offCube)], ['no-extension', binaryCubePly(false)], ['mesh.txt', text(objCube)],
      ['misnamed.obj', binaryCubePly(true)], ['misnamed.obj', text(offCube)],
    ] as const) {
      const m = parseMeshFile(name, bytes);
      expect(Array.from(m.positions), name).toEqual(cubeP);
      expect(Array.from(m.triangles), name).toEqual(cubeT);
    }
    expect(parseMeshFile('cube.obj', text(objCube)).obj).toBeDefined();
  });

  it('names the format it recognises and refuses others with the reason', async () => {
    expect(detectMeshFormat('a.obj', text('# x\nv 0 0 0'))).toBe('obj');
    expect(detectMeshFormat('a', text('\n\n# c\nCOFF\n'))).toBe('off');
    expect(detectMeshFormat('a.bin', text('ply\r\nformat ascii 1.0'))).toBe('ply');
    expect(detectMeshFormat('a.glb', text('glTF....'))).toBe('gltf');
    await expect(readMeshFile('a.glb', text('glTF....'))).rejects.toThrow(/a\.glb: the GLB header is cut off \(8 of 12 bytes\)/);
    expect(() => parseMeshFile('a.fbx', text('Kaydara FBX Binary  \0'))).toThrow(/FBX files are not supported/);
    expect(() => parseMeshFile('a.stl', text('solid a\n'))).toThrow(/STL files are not supported/);
    expect(() => parseMeshFile('readme.md', text('# Title\nSome words.\n'))).toThrow(/readme\.md: unknown mesh format '\.md'/);
    expect(() => parseMeshFile('a.ply', text('v 0 0 0\n'))).toThrow(/a\.ply, line 1: bad PLY header: the file does not start with 'ply'/);
  });
});
