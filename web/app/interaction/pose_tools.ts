// The posing tools' settings (one owner: their type, defaults and validation are here), the
// mirror pairs of the shown cage, and the pivot an edit turns and scales about.
import { MIRROR_AXES, axisIndex, meanEdgeLength, mirrorPairs, type MirrorAxis, type MirrorPairs } from './mirror';
import { FALLOFFS, type Falloff } from './soft_selection';
import { EditSpread } from './edit_spread';
import type { Vec3 } from './joint_group_selection';

const PIVOTS = ['centre', 'joint', 'active'] as const;
const GIZMO_MODES = ['off', 'translate', 'rotate', 'scale'] as const;
const GIZMO_SPACES = ['world', 'view'] as const;
export type PivotChoice = (typeof PIVOTS)[number];
export type GizmoMode = (typeof GIZMO_MODES)[number];
export type GizmoSpace = (typeof GIZMO_SPACES)[number];

export interface PoseToolSettings {
  mirror: MirrorAxis;
  /** Soft-selection radius in model units; 0 = off. */
  softRadius: number;
  falloff: Falloff;
  pivot: PivotChoice;
  gizmo: GizmoMode;
  gizmoSpace: GizmoSpace;
  /** Gizmo snapping while Ctrl is held: move step (units) and turn step (degrees). */
  snapMove: number;
  snapDegrees: number;
}

export function defaultPoseToolSettings(): PoseToolSettings {
  return { mirror: 'off', softRadius: 0, falloff: 'smooth', pivot: 'centre', gizmo: 'off', gizmoSpace: 'world', snapMove: 0.05, snapDegrees: 15 };
}

/**
 * Settings read from a stored record (a session of any version): each valid field taken, each
 * missing or invalid one at its default.
 */
export function poseToolSettingsFrom(value: unknown): PoseToolSettings {
  const settings = defaultPoseToolSettings();
  if (typeof value !== 'object' || value === null) return settings;
  const v = value as Record<string, unknown>;
  const oneOf = <T extends string>(x: unknown, allowed: readonly T[], fallback: T): T => (allowed.includes(x as T) ? (x as T) : fallback);
  const within = (x: unknown, lo: number, hi: number, fallback: number): number =>
    typeof x === 'number' && Number.isFinite(x) && x >= lo && x <= hi ? x : fallback;
  settings.mirror = oneOf(v.mirror, MIRROR_AXES, settings.mirror);
  settings.softRadius = within(v.softRadius, 0, Number.MAX_VALUE, settings.softRadius);
  settings.falloff = oneOf(v.falloff, FALLOFFS, settings.falloff);
  settings.pivot = oneOf(v.pivot, PIVOTS, settings.pivot);
  settings.gizmo = oneOf(v.gizmo, GIZMO_MODES, settings.gizmo);
  settings.gizmoSpace = oneOf(v.gizmoSpace, GIZMO_SPACES, settings.gizmoSpace);
  settings.snapMove = within(v.snapMove, 0.001, 1, settings.snapMove);
  settings.snapDegrees = within(v.snapDegrees, 1, 90, settings.snapDegrees);
  return settings;
}

export const PIVOT_LABELS: Record<string, PivotChoice> = { 'Selection centre': 'centre', Joint: 'joint', 'Active vertex': 'active' };
export const FALLOFF_LABELS: Record<string, Falloff> = Object.fromEntries(FALLOFFS.map((f) => [f[0].toUpperCase() + f.slice(1), f]));

/** The radius after `notches` wheel notches (up = larger), never below a tiny positive floor. */
export function radiusAfterWheel(radius: number, notches: number, floor: number): number {
  return Math.max(floor, (radius > 0 ? radius : floor) * Math.pow(1.15, notches));
}

/** What the tools need to know about the shown cage. */
export interface ToolScene {
  /** Rest cage positions and triangles. */
  readonly rest: Float64Array;
  readonly triangles: ArrayLike<number>;
  /** Centre of the mesh's bounding box. */
  readonly meshCentre: Vec3;
}

export class PoseTools {
  readonly settings = defaultPoseToolSettings();
  private pairsScene: ToolScene | null = null;
  private pairsAxis: MirrorAxis = 'off';
  private pairs: MirrorPairs | null = null;
  private edgeScene: ToolScene | null = null;
  private edge = 0;

  /** Mean cage edge (the pairing tolerance is a quarter of it). */
  meanEdge(scene: ToolScene): number {
    if (this.edgeScene !== scene) {
      this.edgeScene = scene;
      this.edge = meanEdgeLength(scene.rest, scene.triangles);
    }
    return this.edge;
  }

  /** The mirror pairs for the current setting (cached per scene and axis), or null when off. */
  mirrorPairs(scene: ToolScene): MirrorPairs | null {
    const axis = this.settings.mirror;
    if (axis === 'off') return null;
    if (this.pairsScene !== scene || this.pairsAxis !== axis) {
      this.pairsScene = scene;
      this.pairsAxis = axis;
      this.pairs = mirrorPairs(scene.rest, axisIndex(axis), scene.meshCentre, this.meanEdge(scene) / 4);
    }
    return this.pairs;
  }

  /** The status text of the mirror setting: how many cage vertices pair. */
  mirrorSummary(scene: ToolScene): string {
    const pairs = this.mirrorPairs(scene);
    if (!pairs) return 'Mirror off.';
    const count = pairs.partner.length;
    return `Mirror ${this.settings.mirror.toUpperCase()}: ${count - pairs.unpaired} of ${count} cage vertices paired, ${pairs.unpaired} unpaired.`;
  }

  /** The vertices an edit of `selection` moves (soft selection and mirror from the settings). */
  spread(scene: ToolScene, source: ArrayLike<number>, selection: ArrayLike<number>): EditSpread {
    return new EditSpread(source, selection, { radius: this.settings.softRadius, falloff: this.settings.falloff, pairs: this.mirrorPairs(scene) });
  }
}

/**
 * The pivot of a turn or scale: the selection's centre (mean), the joint, or the active vertex
 * (the last one pressed or toggled); the centre when the chosen one is not set.
 * @param[out] out  receives the pivot (no allocation when given)
 */
export function pivotPoint(
  choice: PivotChoice, display: ArrayLike<number>, selection: ArrayLike<number>, joint: number | null, active: number | null,
  out: [number, number, number] = [0, 0, 0],
): [number, number, number] {
  const one = choice === 'joint' ? joint : choice === 'active' ? active : null;
  if (one !== null) {
    out[0] = display[3 * one], out[1] = display[3 * one + 1], out[2] = display[3 * one + 2];
    return out;
  }
  out[0] = out[1] = out[2] = 0;
  for (let i = 0; i < selection.length; i++) for (let k = 0; k < 3; k++) out[k] += display[3 * selection[i] + k];
  const n = Math.max(1, selection.length);
  out[0] /= n, out[1] /= n, out[2] /= n;
  return out;
}
