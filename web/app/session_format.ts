// Saved sessions (kept in IndexedDB by persistence.ts): what is shown, mapped to and from the
// stored record. Versioned; older records are upgraded when read, so they keep opening.
//   1: cage.params = { sparseness?, targetFaces? } for generated cages
//   2: cage.settings = CageSettings
//   3: coordinates = CoordinateKind (older records open with mean value coordinates)
//   4: animation = { settings, playhead, keys } (optional); precision = WeightStoreChoice
//      (optional, added later: records without it, or with a value this version does not
//      know, open with 'auto')
//   5: cage.edit = { base, keptVertices } (optional) for a cage edited in edit cage mode: the
//      cage it was edited from (stored as cage is), so links made after a restore still name it
//   6: poseTools = PoseToolSettings (optional; each field checked when read, an invalid one at
//      its default); a file mesh's companions are stored with its bytes (session_store.ts)
// Generated cages' settings name their generator version (CageSettings.generator); records of
// versions 1-3 predate the tighter cages (generator 1), version 4 records without it are
// generator 2 (records are written with it since generator 3). The cage itself is stored, so this matters for links made from a restored session.
import { CAGE_GENERATOR_VERSION, cageSettingsFromLegacy, cageSettingsProblem, withCageGenerator, type CageSettings } from '../core/cage';
import { DEFAULT_COORDINATE_KIND, isCoordinateKind, type CoordinateKind } from '../core/coordinate_kind';
import { isWeightStoreChoice, type WeightStoreChoice } from '../core/weight_store';
import type { PoseSnapshot } from './cage_pose';
import { poseToolSettingsFrom, type PoseToolSettings } from './interaction/pose_tools';
import type { CageDocument, CageSource, ShownState } from './documents';
import type { AnimationState } from './animation/animator';

export const SESSION_VERSION = 6;

export interface SavedCamera {
  position: [number, number, number];
  target: [number, number, number];
  up: [number, number, number];
}

/** A cage as a session stores it. */
export interface SavedCage {
  name: string;
  source: CageSource;
  positions: Float64Array;
  triangles: Int32Array;
  settings?: CageSettings;
  sha256?: string;
}

export interface SavedSession {
  version: typeof SESSION_VERSION;
  /** A file's companions (an OBJ's .mtl and images, keyed by lower-case name) are stored with its bytes. */
  mesh: { kind: 'sample'; id: string } | { kind: 'url'; url: string } | { kind: 'file'; name: string; bytes: ArrayBuffer; companions?: Map<string, Uint8Array> };
  cage: SavedCage & { edit?: { base: SavedCage; keptVertices: Int32Array } };
  pose: PoseSnapshot;
  camera?: SavedCamera;
  coordinates: CoordinateKind;
  /** ShownState.weightStore (the panel's Precision), stored under its version-4 name; absent means AUTO_WEIGHT_STORE. */
  precision?: WeightStoreChoice;
  /** Keys are validated when restored (Animator.restore), like a link's. */
  animation?: AnimationState;
  poseTools?: PoseToolSettings;
  savedAt: number;
}

/** The record to save for what is shown. */
export function sessionOf(state: ShownState): SavedSession {
  const { mesh, cage, camera } = state;
  const origin = mesh.origin;
  return {
    version: SESSION_VERSION,
    mesh: origin.kind === 'file'
      ? { kind: 'file', name: mesh.mesh.name, bytes: origin.bytes, ...(mesh.companions ? { companions: mesh.companions } : {}) }
      : origin,
    // The generator version is written out: a record without it reads as generator 2.
    cage: {
      ...savedCage(cage),
      ...(cage.edit ? { edit: { base: savedCage(cage.edit.base), keptVertices: cage.edit.keptVertices } } : {}),
    },
    pose: state.pose,
    camera: { position: camera.position, target: camera.target, up: camera.up ?? [0, 1, 0] },
    coordinates: state.coordinates,
    precision: state.weightStore,
    animation: state.animation,
    ...(state.poseTools ? { poseTools: state.poseTools } : {}),
    savedAt: Date.now(),
  };
}

function savedCage(cage: CageDocument): SavedCage {
  return {
    name: cage.name, source: cage.source, positions: cage.positions, triangles: cage.triangles,
    settings: cage.settings && withCageGenerator(cage.settings, CAGE_GENERATOR_VERSION), sha256: cage.sha256,
  };
}

function cageDocument(saved: SavedCage): CageDocument {
  const { name, positions, triangles, source, settings, sha256 } = saved;
  return { name, positions, triangles, source, settings, sha256 };
}

/** The cage document a saved session names (its positions as saved; no generation needed). */
export function cageOfSession(saved: SavedSession): CageDocument {
  const cage = cageDocument(saved.cage);
  const edit = saved.cage.edit;
  if (edit) cage.edit = { base: cageDocument(edit.base), keptVertices: edit.keptVertices };
  return cage;
}

/** A stored record of any version as the current version, or null when it cannot be used. */
export function upgradeSession(stored: unknown): SavedSession | null {
  const record = stored as { version?: unknown; cage?: Record<string, unknown> } | null;
  if (typeof record !== 'object' || record === null || typeof record.cage !== 'object' || record.cage === null) return null;
  if (record.version === 1) {
    const { params, ...cage } = record.cage as { params?: { sparseness?: number; targetFaces?: number }; source?: unknown };
    const settings = cage.source === 'generated' ? cageSettingsFromLegacy(params) : undefined;
    return upgradeSession({ ...record, version: 2, cage: { ...cage, settings } });
  }
  if (record.version === 2 || record.version === 3) {
    const upgraded = { ...record, cage: withGenerator(record.cage, 1) };
    if (record.version === 2) return upgradeSession({ ...upgraded, version: 3, coordinates: DEFAULT_COORDINATE_KIND });
    return upgradeSession({ ...upgraded, version: 4 }); // no keys then
  }
  if (record.version === 4) return upgradeSession({ ...record, version: 5 }); // no edited cages then
  if (record.version === 5) return upgradeSession({ ...record, version: 6 }); // no tool settings then
  if (record.version !== SESSION_VERSION) return null;
  if (!isCoordinateKind((record as { coordinates?: unknown }).coordinates)) return null;
  const cage = { ...withGenerator(record.cage, 2) };
  if (cage.settings !== undefined && cageSettingsProblem(cage.settings as CageSettings)) return null;
  const edit = cage.edit as { base?: Record<string, unknown>; keptVertices?: unknown } | undefined;
  if (edit !== undefined) {
    if (typeof edit !== 'object' || edit === null || typeof edit.base !== 'object' || edit.base === null || !(edit.keptVertices instanceof Int32Array)) return null;
    const base = withGenerator(edit.base, 2);
    if (base.settings !== undefined && cageSettingsProblem(base.settings as CageSettings)) return null;
    cage.edit = { ...edit, base };
  }
  const { precision, poseTools, ...rest } = record as { precision?: unknown; poseTools?: unknown };
  return {
    ...rest, cage,
    ...(isWeightStoreChoice(precision) ? { precision } : {}),
    ...(poseTools !== undefined ? { poseTools: poseToolSettingsFrom(poseTools) } : {}),
  } as unknown as SavedSession;
}

/** The stored cage with its settings' generator version filled in when absent. */
function withGenerator(cage: Record<string, unknown>, generator: number): Record<string, unknown> {
  const settings = cage.settings as CageSettings | undefined;
  if (typeof settings !== 'object' || settings === null) return cage;
  return { ...cage, settings: withCageGenerator(settings, generator) };
}
