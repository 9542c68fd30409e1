// Reads a mesh file for tests and benchmarks with the product's own parser (which has its own
// tests), so none of them carries a private OBJ reader.
import { readFileSync } from 'node:fs';
import { basename } from 'node:path';
import { parseMeshFile } from '../../web/core/parse_mesh';

export interface MeshArrays {
  positions: Float64Array;
  triangles: Int32Array;
}

export function readMeshFile(path: string): MeshArrays {
  const bytes = readFileSync(path);
  const mesh = parseMeshFile(basename(path), new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength));
  return { positions: mesh.positions, triangles: mesh.triangles };
}
