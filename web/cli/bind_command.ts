// `cagedeform bind MESH CAGE --out W.f32 [--workers N]`: the mean value coordinates of every
// mesh vertex, written as a raw little-endian float32 matrix, one row per mesh vertex (file
// order) and one column per cage vertex (file order). Rows are streamed to disk chunk by chunk.
import { open, unlink } from 'node:fs/promises';
import { availableParallelism } from 'node:os';
import { parse, numberOption } from './args';
import { CliError, readMesh } from './node_core';
import { bindInChunks } from './bind_pool';
import { prepareCage } from './prepare_cage';

export const bindHelp = 'bind MESH CAGE --out W.f32 [--workers N]   mean value coordinates as a float32 matrix';

/** Points per chunk: big enough to keep the workers busy, small enough to bound memory. */
const CHUNK_POINTS = 8192;

export async function bindCommand(args: string[]): Promise<object> {
  const { values, files } = parse(args, { out: { type: 'string' }, workers: { type: 'string' } }, ['MESH', 'CAGE']);
  if (typeof values.out !== 'string') throw new CliError('--out W.f32 is required');
  const workers = numberOption(values.workers, 'workers', 1, 64) ?? Math.min(availableParallelism(), 8);
  const mesh = readMesh(files[0]);
  const cage = await prepareCage(readMesh(files[1]));
  const vertices = mesh.positions.length / 3;
  const cageVertices = cage.positions.length / 3;

  const file = await open(values.out, 'w');
  let start = performance.now();
  try {
    const rows = new Float32Array(CHUNK_POINTS * cageVertices);
    await bindInChunks(mesh.positions, cage.positions, cage.triangles, Math.floor(workers), CHUNK_POINTS, async (chunk) => {
      // Transpose the cage-vertex-major chunk into rows.
      const n = chunk.pointCount;
      for (let c = 0; c < cageVertices; c++) {
        for (let p = 0; p < n; p++) rows[p * cageVertices + c] = chunk.weights[c * n + p];
      }
      const bytes = new Uint8Array(rows.buffer, 0, n * cageVertices * 4);
      await file.write(bytes, 0, bytes.length, chunk.firstPoint * cageVertices * 4);
    }, () => (start = performance.now()));
  } catch (error) {
    await file.close();
    await unlink(values.out).catch(() => undefined); // no truncated matrix left behind
    throw error;
  }
  await file.close();
  const seconds = (performance.now() - start) / 1000;
  const cageTriangles = cage.triangles.length / 3;
  return {
    vertices,
    cageVertices,
    cageTriangles,
    seconds: round(seconds, 4),
    nsPerPair: round((seconds * 1e9) / (vertices * cageTriangles), 2),
    workers: Math.floor(workers),
  };
}

function round(x: number, digits: number): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
