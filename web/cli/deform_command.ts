// `cagedeform deform MESH CAGE DEFORMED_CAGE --out OUT.obj [--coordinates mvc|green]`: binds
// the mesh to the rest cage and writes the mesh deformed by the posed cage, with the same
// vertex order and faces.
import { writeFile } from 'node:fs/promises';
import { parse } from './args';
import { CliError, readMesh } from './node_core';
import { prepareCage } from './prepare_cage';
import { bindOnThreads } from './thread_bind';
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
  const pointCount = mesh.positions.length / 3;
  const interpolator = await bindOnThreads(mesh.positions, cage, kind);
  try {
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
