// `cagedeform cage MESH [--sparseness S | --faces F] --out CAGE.obj`: an automatic coarse
// bounding cage, with its quality measured independently of how it was made.
import { writeFile } from 'node:fs/promises';
import { parse } from './args';
import { CliError, loadNodeCore, readMesh } from './node_core';
import {
  CAGE_GENERATOR_VERSION, CAGE_SYMMETRY_AXES, cageMirrorPairedFraction, cageSettingsProblem, evaluateCage, generateCage,
  DEFAULT_CAGE_SETTINGS, type CageSettings, type CageSymmetry,
} from '../core/cage';
import { writeCageObj } from '../core/obj_writer';

export const cageHelp = `cage MESH [--sparseness S | --faces F] [--symmetry x|y|z] [--generator-version N] --out CAGE.obj   generate a bounding cage (default 400 faces, generator ${CAGE_GENERATOR_VERSION}; --symmetry: mirrored about the plane through the mesh's bounding-box centre)`;

export async function cageCommand(args: string[]): Promise<object> {
  const { values, files } = parse(
    args,
    {
      out: { type: 'string' }, sparseness: { type: 'string' }, faces: { type: 'string' }, symmetry: { type: 'string' },
      'generator-version': { type: 'string' },
    },
    ['MESH'],
  );
  if (typeof values.out !== 'string') throw new CliError('--out CAGE.obj is required');
  if (values.sparseness !== undefined && values.faces !== undefined) throw new CliError('give --sparseness or --faces, not both');
  const settings = generatorOption(symmetryOption(cageSettingsOption(values.sparseness, values.faces), values.symmetry), values['generator-version']);
  const mesh = await readMesh(files[0]);
  const core = await loadNodeCore();
  const start = performance.now();
  const cage = generateCage(core, mesh.positions, mesh.triangles, settings);
  const seconds = (performance.now() - start) / 1000;
  const quality = evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles);
  await writeFile(values.out, writeCageObj(cage.positions, cage.triangles, `cage of ${mesh.name} by cagedeform`));
  return {
    vertices: cage.positions.length / 3,
    faces: cage.triangles.length / 3,
    generatorVersion: settings.generator ?? CAGE_GENERATOR_VERSION,
    seconds: Math.round(seconds * 1e4) / 1e4,
    closed: quality.closed,
    manifold: quality.manifold,
    outward: quality.outward,
    inside: quality.insideFraction,
    intersections: quality.intersections,
    selfIntersections: quality.selfIntersections,
    meanDistance: quality.meanDistance,
    hausdorff: quality.hausdorff,
    volumeRatio: quality.volumeRatio,
    ...(settings.symmetry ? { symmetry: settings.symmetry, mirrorPaired: mirrorPaired(core, mesh.positions, cage, settings.symmetry) } : {}),
    timings: cage.timings,
  };
}

/** Fraction of the cage's vertices that pair with their reflection about the mesh's bbox centre plane. */
function mirrorPaired(core: Parameters<typeof evaluateCage>[0], meshPositions: Float64Array, cage: { positions: Float64Array; triangles: Int32Array }, symmetry: CageSymmetry): number {
  const axis = CAGE_SYMMETRY_AXES.indexOf(symmetry);
  let lo = Infinity, hi = -Infinity;
  for (let i = axis; i < meshPositions.length; i += 3) {
    lo = Math.min(lo, meshPositions[i]);
    hi = Math.max(hi, meshPositions[i]);
  }
  return cageMirrorPairedFraction(core, cage.positions, cage.triangles, symmetry, 0.5 * (lo + hi));
}

/** --symmetry x|y|z on top of the settings, checked by the same owner. */
function symmetryOption(settings: CageSettings, text: string | boolean | undefined): CageSettings {
  if (text === undefined) return settings;
  const withSymmetry = { ...settings, symmetry: text as CageSymmetry };
  const problem = cageSettingsProblem(withSymmetry);
  if (problem) throw new CliError(`--symmetry: ${problem} (got ${String(text)})`);
  return withSymmetry;
}

/** --sparseness S or --faces F (the core's default without either), checked as everywhere else. */
function cageSettingsOption(sparseness: string | boolean | undefined, faces: string | boolean | undefined): CageSettings {
  if (sparseness === undefined && faces === undefined) return DEFAULT_CAGE_SETTINGS;
  const [flag, text] = sparseness !== undefined ? ['--sparseness', sparseness] : ['--faces', faces];
  const settings: CageSettings = { kind: sparseness !== undefined ? 'sparseness' : 'faces', value: typeof text === 'string' && text.trim() !== '' ? Number(text) : NaN };
  const problem = cageSettingsProblem(settings);
  if (problem) throw new CliError(`${flag}: ${problem} (got ${String(text)})`);
  return settings;
}

/** --generator-version N on top of the settings (the current version without it), checked by the same owner. */
function generatorOption(settings: CageSettings, text: string | boolean | undefined): CageSettings {
  if (text === undefined) return settings;
  const withVersion: CageSettings = { ...settings, generator: typeof text === 'string' && text.trim() !== '' ? Number(text) : NaN };
  const problem = cageSettingsProblem(withVersion);
  if (problem) throw new CliError(`--generator-version: ${problem} (got ${String(text)})`);
  return withVersion;
}
