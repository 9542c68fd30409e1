// `cagedeform bind MESH CAGE --out W.f32 [--workers N] [--coordinates mvc|green]`: the
// coordinates of every mesh vertex, written as a raw little-endian float32 matrix, one row per
// mesh vertex (file order); columns: one per cage vertex (file order) for MVC, and for Green
// the φ of each cage vertex then the ψ of each cage triangle (file order, after
// triangulation). Each worker writes its chunk's rows into the file at their offset itself
// (BlockOutput, web/core/worker_protocol.ts), so this thread only hands out chunks; the workers
// start (and load the wasm core) while this thread reads the mesh and checks the cage.
import { open, unlink } from 'node:fs/promises';
import { availableParallelism } from 'node:os';
import { parse, numberOption } from './args';
import { CliError, readMesh } from './node_core';
import { nodeCorePool } from './node_endpoint';
import { prepareCage } from './prepare_cage';
import { bindChunkPoints } from '../core/bind';
import { defaultPoolSize } from '../core/worker_pool';
import { coordinateColumns, DEFAULT_COORDINATE_KIND, parseCoordinateKind } from '../core/coordinate_kind';

export const bindHelp =
  'bind MESH CAGE --out W.f32 [--workers N] [--coordinates mvc|green]   coordinates as a float32 matrix (Green: φ columns then ψ columns)';

export async function bindCommand(args: string[]): Promise<object> {
  const { values, files } = parse(args, { out: { type: 'string' }, workers: { type: 'string' }, coordinates: { type: 'string' } }, ['MESH', 'CAGE']);
  if (typeof values.out !== 'string') throw new CliError('--out W.f32 is required');
  const kind = coordinatesOption(values.coordinates);
  const workers = numberOption(values.workers, 'workers', 1, 64) ?? defaultPoolSize(availableParallelism());
  const pool = nodeCorePool(Math.floor(workers));
  const warm = pool.warmUp(kind);
  warm.catch(() => undefined); // awaited below; a failure is reported there
  let file: Awaited<ReturnType<typeof open>> | undefined;
  let start = performance.now();
  let vertices: number, cageVertices: number, cageTriangles: number, columns: number;
  try {
    const mesh = await readMesh(files[0]);
    const cage = await prepareCage(await readMesh(files[1]));
    vertices = mesh.positions.length / 3;
    cageVertices = cage.positions.length / 3;
    cageTriangles = cage.triangles.length / 3;
    const rowBytes = 4 * (columns = coordinateColumns(kind, cageVertices, cageTriangles));
    file = await open(values.out, 'w');
    const fd = file.fd;
    await warm;
    start = performance.now();
    // The workers lay their chunks out point-major (rows) and write them at their offset.
    await pool.bindChunks(mesh.positions, cage.positions, cage.triangles, {
      kind,
      order: 'point-major',
      chunkPoints: bindChunkPoints(vertices, Math.floor(workers)),
      output: (firstPoint) => ({ handle: fd, byteOffset: firstPoint * rowBytes }),
    });
  } catch (error) {
    pool.dispose();
    if (file) {
      await file.close();
      await unlink(values.out).catch(() => undefined); // no truncated matrix left behind
    }
    throw error;
  }
  pool.dispose();
  await file.close();
  const seconds = (performance.now() - start) / 1000;
  return {
    vertices,
    cageVertices,
    cageTriangles,
    seconds: round(seconds, 4),
    nsPerPair: round((seconds * 1e9) / (vertices * cageTriangles), 2),
    workers: Math.floor(workers),
    coordinates: kind,
    columns,
  };
}

/** --coordinates mvc|green (default mvc), with a one-line message for anything else. */
export function coordinatesOption(value: string | boolean | undefined) {
  if (value === undefined) return DEFAULT_COORDINATE_KIND;
  try {
    return parseCoordinateKind(String(value));
  } catch (error) {
    throw new CliError('--coordinates: ' + (error as Error).message);
  }
}

function round(x: number, digits: number): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
