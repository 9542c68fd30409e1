// What the app shows is made of two documents: a mesh and a cage for it. Each says where it
// came from, so a share link or a saved session can name it again.
import type { PoseToolSettings } from './interaction/pose_tools';
import type { ParsedMesh } from '../core/mesh_types';
import type { CageQualityReport } from '../core/worker_protocol';
import type { CageSettings } from '../core/cage';
import type { PoseSnapshot } from './cage_pose';
import type { CoordinateKind } from '../core/coordinate_kind';
import type { WeightStoreChoice } from '../core/weight_store';
import type { AnimationState } from './animation/animator';
import type { MeshLook } from './mesh_look';

export type MeshOrigin =
  | { kind: 'sample'; id: string }
  | { kind: 'url'; url: string }
  /** A user's file; its bytes are kept for saving the session. */
  | { kind: 'file'; bytes: ArrayBuffer };

export interface MeshDocument {
  mesh: ParsedMesh;
  origin: MeshOrigin;
  /** How it looks (materials, textures, colours; mesh_look.ts); none: plain. */
  look?: MeshLook;
  /** A URL's glTF bytes (a file's are its origin's): the export starts from them. */
  urlBytes?: ArrayBuffer;
  /** Files given with the mesh file (an OBJ's .mtl and images), by lower-case name. */
  companions?: Map<string, Uint8Array>;
}

/** The bytes of the glTF file the mesh was read from, when it was one. */
export function gltfSourceBytes(doc: MeshDocument): Uint8Array | null {
  if (!doc.mesh.gltf) return null;
  const bytes = doc.origin.kind === 'file' ? doc.origin.bytes : doc.urlBytes;
  return bytes ? new Uint8Array(bytes) : null;
}

/** 'edited': made in edit cage mode from another cage (CageDocument.edit says which). */
export type CageSource = 'sample' | 'file' | 'generated' | 'edited';

/** Where an edited cage came from: links carry it as edits on top of `base` (cage_edit_section.ts). */
export interface CageEditOrigin {
  /** The cage a link can name (sample, generated or file; never itself edited). */
  base: CageDocument;
  /** Base index of each of the first keptVertices.length vertices of the edited cage, ascending. */
  keptVertices: Int32Array;
}

/** What a generated cage carries to prove which mesh it was made for (cage_check.ts generatedForMesh). */
export interface GeneratorProof {
  mesh: ParsedMesh;
  /** Copies of the generator's output, so a cage changed since is not taken for it. */
  positions: Float64Array;
  triangles: Int32Array;
  /** The cage side of the check, measured by the generator through its own tree (GeneratedCageResult.cageSide). */
  cageSide?: CageQualityReport;
}

export interface CageDocument {
  name: string;
  positions: Float64Array;
  triangles: Int32Array;
  source: CageSource;
  /** How a generated cage was made (generation is deterministic, so a link can name it). */
  settings?: CageSettings;
  /** SHA-256 of the file a user's cage came from, so a share link can ask for it. */
  sha256?: string;
  quality?: CageQualityReport;
  /** Vertices of a user's cage that no face uses (they can be dragged but move nothing). */
  unusedVertices?: number;
  timings?: Record<string, number>;
  /** Set for an edited cage (source 'edited'). */
  edit?: CageEditOrigin;
  /** Set for a cage generated here: the mesh it was made for (the check then skips what the generator guarantees: cage_check.ts). */
  generatedFor?: GeneratorProof;
}

/** Camera placement as links and sessions record it. */
export interface CameraState {
  position: [number, number, number];
  target: [number, number, number];
  up?: [number, number, number];
  /** Vertical field of view in degrees. */
  fov?: number;
}

/**
 * Everything a share link or a saved session records about what is shown. A new recorded field
 * (e.g. animation keys, a coordinates kind) goes here and into both mappings: sharing.ts
 * (links) and session_format.ts (sessions).
 */
export interface ShownState {
  mesh: MeshDocument;
  cage: CageDocument;
  pose: PoseSnapshot;
  camera: CameraState;
  /** The coordinates the mesh is bound with. */
  coordinates: CoordinateKind;
  /** The weight store asked for (the panel's Precision; AUTO_WEIGHT_STORE by size). Sessions record it; links do not (it is this machine's choice). */
  weightStore: WeightStoreChoice;
  /** Keys, settings and playhead, when there are keys. */
  animation?: AnimationState;
  /** The posing tools' settings (mirror, soft selection, pivot, gizmo). Sessions record them; links do not. */
  poseTools?: PoseToolSettings;
}

/** A mesh's identity for remembering view choices: its sample, URL, or file name and size. */
export function meshKey(doc: MeshDocument): string {
  const o = doc.origin;
  if (o.kind === 'sample') return 'sample:' + o.id;
  if (o.kind === 'url') return 'url:' + o.url;
  return `file:${doc.mesh.name}:${doc.mesh.positions.length / 3}:${doc.mesh.triangles.length / 3}`;
}
