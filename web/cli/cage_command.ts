// `cagedeform cage MESH [--sparseness S | --faces F] --out CAGE.obj`: an automatic coarse
// bounding cage, with its quality measured independently of how it was made.
import { writeFile } from 'node:fs/promises';
import { parse, numberOption } from './args';
import { CliError, loadNodeCore, readMesh } from './node_core';
import { evaluateCage, generateCage } from '../core/cage';
import { writeCageObj } from '../core/obj_writer';

export const cageHelp = 'cage MESH [--sparseness S | --faces F] --out CAGE.obj   generate a bounding cage';

export async function cageCommand(args: string[]): Promise<object> {
  const { values, files } = parse(
    args,
    { out: { type: 'string' }, sparseness: { type: 'string' }, faces: { type: 'string' } },
    ['MESH'],
  );
  if (typeof values.out !== 'string') throw new CliError('--out CAGE.obj is required');
  if (values.sparseness !== undefined && values.faces !== undefined) throw new CliError('give --sparseness or --faces, not both');
  const sparseness = numberOption(values.sparseness, 'sparseness', 0.01, 4);
  const targetFaces = numberOption(values.faces, 'faces', 12, 100000);
  const mesh = readMesh(files[0]);
  const core = await loadNodeCore();
  const start = performance.now();
  const cage = generateCage(core, mesh.positions, mesh.triangles, targetFaces ? { targetFaces: Math.round(targetFaces) } : { sparseness: sparseness ?? 0.5 });
  const seconds = (performance.now() - start) / 1000;
  const quality = evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles);
  await writeFile(values.out, writeCageObj(cage.positions, cage.triangles, `cage of ${mesh.name} by cagedeform`));
  return {
    vertices: cage.positions.length / 3,
    faces: cage.triangles.length / 3,
    seconds: Math.round(seconds * 1e4) / 1e4,
    closed: quality.closed,
    manifold: quality.manifold,
    outward: quality.outward,
    inside: quality.insideFraction,
    intersections: quality.intersections,
    timings: cage.timings,
  };
}
