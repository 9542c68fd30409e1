// What a share link carries, as the encoder takes it and the decoder returns it.
import type { CageSettings } from '../cage';
import type { AnimationSettings, KeyData } from '../animation/key_track';
import type { Stretch } from '../animation/cage_stretch';
import type { CoordinateKind } from '../coordinate_kind';
import type { EditedCage, EncodedCageEdit } from './cage_edit_section';

export type ShareMeshRef =
  | { kind: 'sample'; id: string }
  | { kind: 'url'; url: string }
  | { kind: 'file'; name: string; sha256: string };

export type ShareCageRef =
  | { kind: 'sample'; id: string }
  | { kind: 'generated'; settings: CageSettings }
  | { kind: 'file'; name: string; sha256: string };

export type Vec3 = [number, number, number];

export interface ShareCamera {
  position: Vec3;
  target: Vec3;
  up?: Vec3;
  /** Vertical field of view in degrees, in (0, 180). */
  fov?: number;
}

/** The animation a link carries: settings, playhead and keys (full poses, before stretch). */
export interface ShareAnimation {
  settings: AnimationSettings;
  /** Seconds, in [0, duration]. */
  playhead: number;
  keys: KeyData[];
}

/** The keys of a decoded link, quantised, to be applied with applyKeys(). */
export interface EncodedAnimation {
  settings: AnimationSettings;
  playhead: number;
  keys: Array<{ time: number; stretch: Stretch; displacement: CageDisplacement }>;
}

/** What encodeShareLink() needs. */
export interface SharePose {
  /** The format to write: 3 (SHARE_LINK_VERSION) for an edited cage, 2, or 1 for a link without keys that older apps open. */
  version: 1 | 2 | 3;
  mesh: ShareMeshRef;
  cage: ShareCageRef;
  /** #V by 3 rest cage positions (not encoded; the receiver rebuilds them). */
  restCage: Float64Array;
  /** #V by 3 current cage positions (before `stretch`, when one is given). */
  cagePositions: Float64Array;
  camera: ShareCamera;
  /**
   * Per-axis stretch factors about the rest cage's barycentre, applied after the displacement.
   * Kept apart because a stretch moves every vertex: as a displacement it would make the link
   * long, as three numbers it costs 25 bytes. Omitted or [1, 1, 1]: no stretch.
   */
  stretch?: Vec3;
  /** Keyframes, when there are any. */
  animation?: ShareAnimation;
  /** The coordinates the mesh is bound with; omitted (or 'mvc'): mean value coordinates. */
  coordinates?: CoordinateKind;
  /** The rest cage as edited from the one `cage` names (format 3); `restCage` is then its positions. */
  cageEdit?: EditedCage;
}

/** A quantised cage displacement, to be applied with applyDisplacement(). */
export interface CageDisplacement {
  vertexCount: number;
  /** Quantisation step (rest diagonal / SHARE_STEPS_PER_DIAGONAL). */
  step: number;
  /** #V by 3 displacements in steps. */
  steps: Int32Array;
}

/** What decodeShareLink() returns: the pose without the rest cage. */
export interface DecodedSharePose {
  /** The format the link was written in. */
  version: 1 | 2 | 3;
  mesh: ShareMeshRef;
  cage: ShareCageRef;
  displacement: CageDisplacement;
  camera: ShareCamera;
  stretch?: Vec3;
  animation?: EncodedAnimation;
  /** Absent in links made before Green coordinates (and in MVC links): mean value coordinates. */
  coordinates?: CoordinateKind;
  /** The rest cage edited from the one `cage` names: apply with applyCageEdit(), then the displacement. */
  cageEdit?: EncodedCageEdit;
}
