// Automatic cage generation and cage quality through the wasm core (wasm/src/cage,
// wasm/bindings/cage_api.cpp).
import type { CoreModule } from './wasm_module';
import { CoreError, STATUS } from './status';
import { check, readF64, readI32, withHeap } from './wasm_heap';
import { abiIndex, abiNames } from './abi_names';

/**
 * How coarse a generated cage is: Xian et al.'s sparseness s_F, or a target face count (the
 * resolution is chosen and the cage simplified to about this many faces). From generator 5, s_F
 * only chooses the face count (that of the voxel surface with n = sqrt(#V · s_F / 6) cells across
 * the longest side) and the cage is made as for that target; before, that voxel surface smoothed
 * was the cage. The one description of it: the panel, the worker
 * protocol, share links, saved sessions and the CLI all use this type, default and check.
 */
export type CageSettings = ({ kind: 'sparseness'; value: number } | { kind: 'faces'; value: number }) & {
  /**
   * Which generator pipeline (wasm/src/cage/generate_cage.h, CageParams::generatorVersion):
   * one version always gives the same cage, so links and files that name a generated cage
   * record it. Absent: CAGE_GENERATOR_VERSION (settings made now); formats always fill it.
   */
  generator?: number;
  /**
   * A cage mirrored about the plane through the mesh's bounding-box centre normal to this world
   * axis, so that mirror editing pairs its vertices (CageParams::symmetryAxis; generator 5 on).
   * Absent: none.
   */
  symmetry?: CageSymmetry;
};
export type CageSettingsKind = CageSettings['kind'];
export const CAGE_SYMMETRY_AXES = ['x', 'y', 'z'] as const;
export type CageSymmetry = (typeof CAGE_SYMMETRY_AXES)[number];
/** The first generator version with the symmetry option. */
export const CAGE_SYMMETRY_MIN_GENERATOR = 5;

/** The generator version cages are made with by default (the wasm's cd_cage_generator_version). */
export const CAGE_GENERATOR_VERSION = 6;
/**
 * The newest generator version this app builds (the wasm's cd_cage_generator_max_version): 7
 * redistributes the faces after 6's pipeline, a little tighter and about twice as slow; 8 then
 * optimises the cage's vertices jointly, tighter still and nearly four times as slow as 6;
 * each is chosen with `generator: N` (docs/cage-generator.md). Newer versions are refused
 * ("update the app").
 */
export const CAGE_GENERATOR_MAX_VERSION = 8;
/** The oldest version still built: 1, the generator before the tighter cages of 2026-12-15. */
export const CAGE_GENERATOR_MIN_VERSION = 1;

/**
 * The versions a user chooses between when generating (older ones are built for old links and
 * files only), each with what it gives: the page's Generator list.
 */
export const CAGE_GENERATOR_CHOICES: Readonly<Record<number, string>> = {
  6: 'standard',
  7: 'tighter, about 2× slower',
  8: 'tightest, about 4× slower',
};

/** The generator version `settings` names. */
export function cageGeneratorOf(settings: CageSettings): number {
  return settings.generator ?? CAGE_GENERATOR_VERSION;
}

/**
 * Accepted values per kind (what the core accepts: s_F in (0, 100], at least a tetrahedron),
 * and the value a control starts at.
 */
export const CAGE_SETTINGS_LIMITS = {
  sparseness: { min: 0.01, max: 100, initial: 0.5 },
  faces: { min: 4, max: 1_000_000, initial: 400 },
} as const satisfies Record<CageSettingsKind, { min: number; max: number; initial: number }>;

/** What a new mesh gets: a face budget keeps the weights small even for dense meshes. */
export const DEFAULT_CAGE_SETTINGS: CageSettings = { kind: 'faces', value: CAGE_SETTINGS_LIMITS.faces.initial };

/** Why `settings` cannot be used, in plain words, or null when it can. */
export function cageSettingsProblem(settings: unknown): string | null {
  const s = settings as { kind?: unknown; value?: unknown } | null;
  if (typeof s !== 'object' || s === null || (s.kind !== 'sparseness' && s.kind !== 'faces')) {
    return 'the cage settings must be a sparseness or a target face count';
  }
  const { min, max } = CAGE_SETTINGS_LIMITS[s.kind];
  const value = s.value;
  if (s.kind === 'sparseness') {
    if (typeof value !== 'number' || !Number.isFinite(value) || value < min || value > max) {
      return `the cage sparseness ${String(value)} is not a number from ${min} to ${max}`;
    }
  } else if (typeof value !== 'number' || !Number.isInteger(value) || value < min || value > max) {
    return `the cage target face count ${String(value)} is not a whole number from ${min} to ${max.toLocaleString('en')}`;
  }
  const generator = (s as { generator?: unknown }).generator;
  if (generator !== undefined && (typeof generator !== 'number' || !Number.isInteger(generator) || generator < CAGE_GENERATOR_MIN_VERSION)) {
    return `the cage generator version ${String(generator)} is not a whole number from ${CAGE_GENERATOR_MIN_VERSION}`;
  }
  if (generator !== undefined && generator > CAGE_GENERATOR_MAX_VERSION) {
    return `the cage generator version ${generator} is newer than this app's (versions ${CAGE_GENERATOR_MIN_VERSION} to ${CAGE_GENERATOR_MAX_VERSION}); update the app`;
  }
  const symmetry = (s as { symmetry?: unknown }).symmetry;
  if (symmetry !== undefined && !(CAGE_SYMMETRY_AXES as readonly unknown[]).includes(symmetry)) {
    return `the cage symmetry ${String(symmetry)} is not one of ${CAGE_SYMMETRY_AXES.join(', ')}`;
  }
  if (symmetry !== undefined && (generator ?? CAGE_GENERATOR_VERSION) < CAGE_SYMMETRY_MIN_GENERATOR) {
    return `the cage symmetry needs generator version ${CAGE_SYMMETRY_MIN_GENERATOR} or later (got ${String(generator)})`;
  }
  return null;
}

/** `settings` itself when it is valid; otherwise throws a CoreError (invalid argument) saying why. */
export function checkCageSettings(settings: CageSettings): CageSettings {
  const problem = cageSettingsProblem(settings);
  if (problem) throw new CoreError(STATUS.invalidArgument, 'generating a cage (' + problem + ')');
  return settings;
}

/**
 * Settings from the shape used before CageSettings (share links and saved sessions of version 1):
 * optional `sparseness` and `targetFaces`, where a target face count > 0 wins and nothing at
 * all meant s_F = 0.5; made by generator version 1. Not validated here; check the result.
 */
export function cageSettingsFromLegacy(params: { sparseness?: number; targetFaces?: number } | undefined): CageSettings {
  if (params?.targetFaces !== undefined && params.targetFaces > 0) return { kind: 'faces', value: params.targetFaces, generator: 1 };
  return { kind: 'sparseness', value: params?.sparseness ?? 0.5, generator: 1 };
}

/** `settings` with its generator version written out (absent: `generator`). */
export function withCageGenerator(settings: CageSettings, generator: number): CageSettings {
  return settings.generator !== undefined ? settings : { ...settings, generator };
}

/** Short text for reports and status lines, e.g. "400 target faces" or "s_F 0.5". */
export function describeCageSettings(settings: CageSettings): string {
  const size = settings.kind === 'faces' ? `${settings.value} target faces` : `s_F ${settings.value}`;
  const text = settings.symmetry ? `${size}, symmetric in ${settings.symmetry}` : size;
  const generator = cageGeneratorOf(settings);
  return generator === CAGE_GENERATOR_VERSION ? text : `${text}, generator ${generator}`;
}

export interface GeneratedCageResult {
  positions: Float64Array;
  triangles: Int32Array;
  /** Seconds per step, keys as the wasm names them (cd_cage_timing_name: the steps, then 'total'). */
  timings: Record<string, number>;
  /**
   * With `rateCageSide`: the cage side of the check of this cage, what evaluateCage(…, { part:
   * 'cage', generatedForMesh: true }) gives bit for bit, measured through the generator's own
   * tree of the mesh (the check then runs only its mesh side: cage_check.ts).
   */
  cageSide?: CageQuality;
}

export interface CageQuality {
  closed: boolean;
  manifold: boolean;
  outward: boolean;
  /** Fraction of mesh vertices where the cage's winding number is >= 0.5. */
  insideFraction: number;
  /** Intersecting (cage triangle, mesh triangle) pairs. */
  intersections: number;
  /** Pairs of cage triangles that meet beyond shared corners or edges. */
  selfIntersections: number;
  /** Mean distance of the cage vertices to the mesh surface over the mesh's bbox diagonal. */
  meanDistance: number;
  /**
   * Hausdorff distance between the cage and mesh surfaces (the larger of the two one-sided
   * distances) over the diagonal, at most 0.001 of it below the true value.
   */
  hausdorff: number;
  /** Cage volume over mesh volume (divergence theorem; 0 when the mesh encloses no volume). */
  volumeRatio: number;
}

/** Fields of CageQuality that are yes/no (the wasm writes 0 or 1). */
const QUALITY_FLAGS = ['closed', 'manifold', 'outward'] as const satisfies readonly (keyof CageQuality)[];
/** The numeric fields; with the flags, every field the wasm must report (tests check the sets are equal). */
const QUALITY_NUMBERS = ['insideFraction', 'intersections', 'selfIntersections', 'meanDistance', 'hausdorff', 'volumeRatio'] as const satisfies readonly (keyof CageQuality)[];
export const CAGE_QUALITY_FIELDS: readonly (keyof CageQuality)[] = [...QUALITY_FLAGS, ...QUALITY_NUMBERS];

type ProgressHook = { onCageProgress?: (step: number, fraction: number) => boolean };

/**
 * Generates a closed, manifold, outward cage that encloses every mesh vertex and intersects
 * neither the mesh nor itself. `onProgress` returning false cancels (throws a CoreError with
 * status 7). Throws a CoreError with a readable message on bad input.
 */
export function generateCage(
  core: CoreModule,
  positions: Float64Array,
  triangles: Int32Array,
  settings: CageSettings = DEFAULT_CAGE_SETTINGS,
  onProgress?: (step: string, fraction: number) => boolean,
  rateCageSide = false,
): GeneratedCageResult {
  checkCageSettings(settings);
  // The C ABI's two parameters: a target face count > 0 wins over the sparseness.
  const sparseness = settings.kind === 'sparseness' ? settings.value : CAGE_SETTINGS_LIMITS.sparseness.initial;
  const targetFaces = settings.kind === 'faces' ? settings.value : 0;
  if (positions.length % 3 !== 0 || triangles.length % 3 !== 0) {
    throw new CoreError(STATUS.invalidArgument, 'generating a cage (array lengths must be multiples of 3)');
  }
  const hooks = core as unknown as ProgressHook;
  const steps = abiNames(core, 'cage_step');
  if (onProgress) hooks.onCageProgress = (step, fraction) => onProgress(steps[step] ?? String(step), fraction);
  try {
    return withHeap(core, (heap) => {
      const handleSlot = heap.alloc(4);
      check(
        core._cd_generate_cage(
          heap.copyIn(positions), positions.length / 3, heap.copyIn(triangles), triangles.length / 3,
          sparseness, targetFaces, cageGeneratorOf(settings),
          settings.symmetry ? CAGE_SYMMETRY_AXES.indexOf(settings.symmetry) : -1, rateCageSide ? 1 : 0, handleSlot,
        ),
        'generating a cage',
      );
      const handle = readI32(core, handleSlot, 1)[0];
      try {
        const vertexCount = core._cd_cage_vertex_count(handle);
        const triangleCount = core._cd_cage_triangle_count(handle);
        const keys = abiNames(core, 'cage_timing');
        const seconds = readF64(core, core._cd_cage_timings(handle), keys.length);
        const timings: Record<string, number> = {};
        keys.forEach((key, k) => (timings[key] = seconds[k]));
        const result: GeneratedCageResult = {
          positions: readF64(core, core._cd_cage_vertices(handle), 3 * vertexCount),
          triangles: readI32(core, core._cd_cage_triangles(handle), 3 * triangleCount),
          timings,
        };
        if (rateCageSide) result.cageSide = readQuality(core, readF64(core, core._cd_cage_side_quality(handle), abiNames(core, 'cage_quality_field').length));
        return result;
      } finally {
        core._cd_cage_free(handle);
      }
    });
  } finally {
    if (onProgress) delete hooks.onCageProgress;
  }
}

/**
 * Fraction of the cage's vertices whose reflection across the plane `axis` = `centre` has a cage
 * vertex within a quarter of the cage's mean edge (the pairing of mirror editing, issue 22).
 */
export function cageMirrorPairedFraction(
  core: CoreModule, cagePositions: Float64Array, cageTriangles: Int32Array, axis: CageSymmetry, centre: number,
): number {
  return withHeap(core, (heap) => {
    const fraction = core._cd_cage_mirror_paired_fraction(
      heap.copyIn(cagePositions), cagePositions.length / 3, heap.copyIn(cageTriangles), cageTriangles.length / 3,
      CAGE_SYMMETRY_AXES.indexOf(axis), centre,
    );
    if (fraction < 0) throw new CoreError(1, 'pairing cage vertices (not a cage)');
    return fraction;
  });
}

/**
 * The halves of the cage check (wasm/src/cage/cage_quality.h CageQualityPart), measured apart
 * (on two workers) and merged by mergeCageQuality into what 'all' gives, bit for bit:
 * 'cage' builds the mesh's tree (intersections, mean distance, cage → mesh distance, volume),
 * 'mesh' needs only the cage's (inside fraction, mesh → cage distance).
 */
export type CageQualityPart = 'cage' | 'mesh' | 'all';
const QUALITY_PARTS: Record<CageQualityPart, number> = { cage: 1, mesh: 2, all: 3 };

export interface CageCheckOptions {
  /** Which half of the report; default 'all'. */
  part?: CageQualityPart;
  /**
   * The cage is generateCage's output for this very mesh (its bytes unchanged): its enclosure
   * and the absence of intersections are the generator's guarantees, reported (inside fraction
   * 1, no intersections) without measuring them again. Topology and tightness are measured.
   */
  generatedForMesh?: boolean;
}

/** The whole report from its two halves: the cage side's figures, the mesh side's inside fraction, the larger directed distance. */
export function mergeCageQuality(cageSide: CageQuality, meshSide: CageQuality): CageQuality {
  return { ...cageSide, insideFraction: meshSide.insideFraction, hausdorff: Math.max(cageSide.hausdorff, meshSide.hausdorff) };
}

/** Topology, enclosure, intersections and tightness of any cage for a mesh (or one half of that: CageCheckOptions). */
export function evaluateCage(
  core: CoreModule,
  meshPositions: Float64Array,
  meshTriangles: Int32Array,
  cagePositions: Float64Array,
  cageTriangles: Int32Array,
  options: CageCheckOptions = {},
): CageQuality {
  const parts = QUALITY_PARTS[options.part ?? 'all'];
  return withHeap(core, (heap) => {
    const names = abiNames(core, 'cage_quality_field');
    const out = heap.alloc(names.length * 8);
    check(
      core._cd_evaluate_cage(
        heap.copyIn(meshPositions), meshPositions.length / 3, heap.copyIn(meshTriangles), meshTriangles.length / 3,
        heap.copyIn(cagePositions), cagePositions.length / 3, heap.copyIn(cageTriangles), cageTriangles.length / 3,
        parts, options.generatedForMesh ? 1 : 0, out,
      ),
      'evaluating a cage',
    );
    return readQuality(core, readF64(core, out, names.length));
  });
}

/** A report from the doubles the wasm writes (cd_cage_quality_field_name names them). */
function readQuality(core: CoreModule, r: Float64Array): CageQuality {
  const field = (name: string) => r[abiIndex(core, 'cage_quality_field', name)];
  const quality = {} as Record<string, number | boolean>;
  for (const name of QUALITY_FLAGS) quality[name] = field(name) !== 0;
  for (const name of QUALITY_NUMBERS) quality[name] = field(name);
  return quality as unknown as CageQuality;
}
