// `cagedeform deform MESH CAGE DEFORMED_CAGE --out OUT.obj [--coordinates mvc|green]`: binds
// the mesh to the rest cage and writes the mesh deformed by the posed cage, with the same
// vertex order and faces.
import { writeFile } from 'node:fs/promises';
import { availableParallelism } from 'node:os';
import { parse } from './args';
import { CliError, loadNodeCore, readMesh } from './node_core';
import { nodeCorePool } from './node_endpoint';
import { prepareCage } from './prepare_cage';
import { Interpolator } from '../core/interpolator';
import { GreenInterpolator } from '../core/green_interpolator';
import { chunkStore } from '../core/coordinate_kind';
import type { BlockValues } from '../core/worker_pool';
import { coordinatesOption } from './bind_command';
import { writeObj } from '../core/obj_writer';

export const deformHelp =
  'deform MESH CAGE DEFORMED_CAGE --out OUT.obj [--coordinates mvc|green]   the mesh moved by a posed cage';

export async function deformCommand(args: string[]): Promise<object> {
  const { values, files } = parse(args, { out: { type: 'string' }, coordinates: { type: 'string' } }, ['MESH', 'CAGE', 'DEFORMED_CAGE']);
  if (typeof values.out !== 'string') throw new CliError('--out OUT.obj is required');
  const kind = coordinatesOption(values.coordinates);
  const mesh = await readMesh(files[0]);
  const cage = await prepareCage(await readMesh(files[1]));
  const posed = await readMesh(files[2]);
  if (posed.positions.length !== cage.positions.length)
    throw new CliError(
      `${posed.name} has ${posed.positions.length / 3} vertices but the cage has ${cage.positions.length / 3}: not a pose of the same cage`,
    );
  const start = performance.now();
  const core = await loadNodeCore();
  const pointCount = mesh.positions.length / 3;
  const green = kind === 'green';
  const interpolator = green
    ? new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { filledByBlocks: true })
    : new Interpolator(core, mesh.positions, cage.positions, { filledByBlocks: true });
  try {
    const pool = nodeCorePool(Math.min(availableParallelism(), 8));
    try {
      await pool.bindChunks<BlockValues>(mesh.positions, cage.positions, cage.triangles, {
        kind,
        chunkPoints: 8192, // whole fixed16 blocks
        store: chunkStore(kind, interpolator.store), // compact chunks are converted in the workers
        reuseBlocks: true, // copied into the interpolator's heap
        consume: (chunk) =>
          interpolator instanceof GreenInterpolator
            ? interpolator.setCoordinateColumns(chunk.firstPoint, chunk.weights, chunk.pointCount)
            : interpolator.setWeightColumns(chunk.firstPoint, chunk.weights, chunk.pointCount),
      });
    } finally {
      pool.dispose();
    }
    const deformed = interpolator.full(posed.positions).slice();
    await writeFile(values.out, writeObj(mesh, deformed, { normals: true }));
  } finally {
    interpolator.dispose();
  }
  return {
    vertices: pointCount,
    triangles: mesh.triangles.length / 3,
    cageVertices: cage.positions.length / 3,
    coordinates: kind,
    seconds: Math.round(performance.now() - start) / 1000,
    out: values.out,
  };
}
