// `cagedeform sample anim.glb --time T --out mesh.obj`: the mesh a glTF player shows at time T
// (morph weights sampled per the glTF specification by gltf_player.ts, not by the app's curve),
// written as OBJ in the source vertex order, so scripts can check exported animations.
import { basename } from 'node:path';
import { writeFile } from 'node:fs/promises';
import { numberOption, parse } from './args';
import { CliError, readBytes } from './node_core';
import { meshFromDocument, readGltfDocument } from '../core/gltf/gltf_reader';
import { sampleMorphWeights } from '../core/gltf/gltf_player';
import { writeObj } from '../core/obj_writer';
import { MeshFormatError } from '../core/mesh_types';

export const sampleHelp = 'sample FILE.glb --time T --out mesh.obj   the mesh a glTF player shows at time T (morph weight animation)';

export async function sampleCommand(args: string[]): Promise<object> {
  const { values, files } = parse(args, { out: { type: 'string' }, time: { type: 'string' } }, ['FILE.glb']);
  if (typeof values.out !== 'string') throw new CliError('--out mesh.obj is required');
  const time = numberOption(values.time, 'time', -1e6, 1e6);
  if (time === undefined) throw new CliError('--time T (seconds) is required');
  const name = basename(files[0]);
  const bytes = readBytes(files[0]);
  try {
    const document = await readGltfDocument(name, bytes);
    const sampled = sampleMorphWeights(document, time);
    const { mesh } = meshFromDocument(name, document, { weights: (node) => sampled?.weights.get(node) });
    await writeFile(values.out, writeObj(mesh, mesh.positions, { normals: true }));
    return {
      time,
      animated: sampled !== null,
      clipStart: sampled?.start ?? null,
      clipEnd: sampled?.end ?? null,
      vertices: mesh.positions.length / 3,
      triangles: mesh.triangles.length / 3,
      out: values.out,
    };
  } catch (error) {
    throw error instanceof MeshFormatError ? new CliError(error.message) : error;
  }
}
