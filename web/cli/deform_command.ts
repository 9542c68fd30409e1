// `cagedeform deform MESH CAGE DEFORMED_CAGE --out OUT.obj`: binds the mesh to the rest cage
// and writes the mesh deformed by the posed cage, with the same vertex order and faces.
import { writeFile } from 'node:fs/promises';
import { availableParallelism } from 'node:os';
import { parse } from './args';
import { CliError, loadNodeCore, readMesh } from './node_core';
import { bindInChunks } from './bind_pool';
import { prepareCage } from './prepare_cage';
import { Interpolator } from '../core/interpolator';
import { writeObj } from '../core/obj_writer';

export const deformHelp = 'deform MESH CAGE DEFORMED_CAGE --out OUT.obj   the mesh moved by a posed cage';

export async function deformCommand(args: string[]): Promise<object> {
  const { values, files } = parse(args, { out: { type: 'string' } }, ['MESH', 'CAGE', 'DEFORMED_CAGE']);
  if (typeof values.out !== 'string') throw new CliError('--out OUT.obj is required');
  const mesh = readMesh(files[0]);
  const cage = await prepareCage(readMesh(files[1]));
  const posed = readMesh(files[2]);
  if (posed.positions.length !== cage.positions.length)
    throw new CliError(
      `${posed.name} has ${posed.positions.length / 3} vertices but the cage has ${cage.positions.length / 3}: not a pose of the same cage`,
    );
  const start = performance.now();
  const core = await loadNodeCore();
  const pointCount = mesh.positions.length / 3;
  const interpolator = new Interpolator(core, pointCount, cage.positions.length / 3);
  try {
    await bindInChunks(mesh.positions, cage.positions, cage.triangles, Math.min(availableParallelism(), 8), 8192, (chunk) =>
      interpolator.setWeightColumns(chunk.firstPoint, chunk.weights, chunk.pointCount),
    );
    const deformed = interpolator.full(posed.positions).slice();
    await writeFile(values.out, writeObj(mesh, deformed, { normals: true }));
  } finally {
    interpolator.dispose();
  }
  return {
    vertices: pointCount,
    triangles: mesh.triangles.length / 3,
    cageVertices: cage.positions.length / 3,
    seconds: Math.round(performance.now() - start) / 1000,
    out: values.out,
  };
}
