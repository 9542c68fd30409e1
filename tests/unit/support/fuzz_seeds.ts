// The valid files the import fuzzer damages: every mesh fixture of tests/fixtures/ (OBJ), and
// the same meshes in the other formats the app reads, written here by small independent writers
// (PLY ASCII and binary, OFF) or by the app's GLB writer and as a .gltf with its buffer in a
// data: URI, plus the hand-assembled tetrahedron GLB of the malformed glTF corpus.
import { readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { parseMeshFile } from '../../../web/core/parse_mesh';
import { writePoseGlb } from '../../../web/core/gltf/glb_writer';
import type { ParsedMesh } from '../../../web/core/mesh_types';
import { validTetraGlb } from './malformed_gltf_corpus';

export const fixturesDir = fileURLToPath(new URL('../../fixtures/', import.meta.url));

export interface Seed {
  name: string;
  bytes: Uint8Array;
}

const text = (s: string) => new TextEncoder().encode(s);

function plyAscii(mesh: ParsedMesh): Uint8Array {
  const v = mesh.positions.length / 3, t = mesh.triangles.length / 3;
  const lines = ['ply', 'format ascii 1.0', `element vertex ${v}`, 'property float x', 'property float y', 'property float z',
    `element face ${t}`, 'property list uchar int vertex_indices', 'end_header'];
  for (let i = 0; i < v; i++) lines.push(Array.from(mesh.positions.subarray(3 * i, 3 * i + 3)).join(' '));
  for (let i = 0; i < t; i++) lines.push('3 ' + Array.from(mesh.triangles.subarray(3 * i, 3 * i + 3)).join(' '));
  return text(lines.join('\n') + '\n');
}

function plyBinary(mesh: ParsedMesh): Uint8Array {
  const v = mesh.positions.length / 3, t = mesh.triangles.length / 3;
  const head = text(`ply\nformat binary_little_endian 1.0\nelement vertex ${v}\nproperty float x\nproperty float y\nproperty float z\n` +
    `element face ${t}\nproperty list uchar int vertex_indices\nend_header\n`);
  const body = new DataView(new ArrayBuffer(12 * v + 13 * t));
  for (let i = 0; i < 3 * v; i++) body.setFloat32(4 * i, mesh.positions[i], true);
  for (let f = 0; f < t; f++) {
    body.setUint8(12 * v + 13 * f, 3);
    for (let k = 0; k < 3; k++) body.setInt32(12 * v + 13 * f + 1 + 4 * k, mesh.triangles[3 * f + k], true);
  }
  return new Uint8Array([...head, ...new Uint8Array(body.buffer)]);
}

function off(mesh: ParsedMesh): Uint8Array {
  const v = mesh.positions.length / 3, t = mesh.triangles.length / 3;
  const lines = ['OFF', `${v} ${t} 0`];
  for (let i = 0; i < v; i++) lines.push(Array.from(mesh.positions.subarray(3 * i, 3 * i + 3)).join(' '));
  for (let i = 0; i < t; i++) lines.push('3 ' + Array.from(mesh.triangles.subarray(3 * i, 3 * i + 3)).join(' '));
  return text(lines.join('\n') + '\n');
}

/** A GLB as a .gltf: the same JSON with its binary chunk as a base64 data: URI buffer. */
function gltfWithDataUri(glb: Uint8Array): Uint8Array {
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength)));
  const binLength = view.getUint32(20 + jsonLength, true);
  const bin = glb.subarray(28 + jsonLength, 28 + jsonLength + binLength);
  json.buffers[0].uri = 'data:application/octet-stream;base64,' + Buffer.from(bin).toString('base64');
  return text(JSON.stringify(json));
}

/** Every OBJ fixture, and the small meshes in every other format. */
export async function fuzzSeeds(): Promise<Seed[]> {
  const objs = readdirSync(fixturesDir).filter((f) => f.endsWith('.obj')).sort();
  const seeds: Seed[] = objs.map((name) => ({ name, bytes: new Uint8Array(readFileSync(fixturesDir + name)) }));
  for (const source of ['spot_cage200.obj', 'bunny_cage500.obj']) {
    const mesh = parseMeshFile(source, new Uint8Array(readFileSync(fixturesDir + source)));
    const base = source.replace('.obj', '');
    const glb = (await writePoseGlb(mesh, mesh.positions)).bytes;
    seeds.push(
      { name: base + '_ascii.ply', bytes: plyAscii(mesh) },
      { name: base + '_binary.ply', bytes: plyBinary(mesh) },
      { name: base + '.off', bytes: off(mesh) },
      { name: base + '.glb', bytes: glb },
      { name: base + '.gltf', bytes: gltfWithDataUri(glb) },
    );
  }
  seeds.push({ name: 'tetrahedron.glb', bytes: validTetraGlb() });
  return seeds;
}
