// The group drag about a joint (pure math, no three.js).
//
// Definitions. n is the unit view direction (camera forward), J the joint, S = C_S the 3D click
// point and P the current pointer mapped onto the plane through S perpendicular to n. Let
//   ⊥(x) = x − (x·n) n          (component in the view plane)
//   a = ⊥(S − J),  b = ⊥(P − J)
//   θ = atan2(n · (a × b), a · b)   signed angle from a to b, counter-clockwise about n
//   s = |b| / |a|                  drag-length ratio
// Each group vertex v, with d = v − J, moves to
//   v' = J + (d·n) n + s · R_n(θ) ⊥(d)
// i.e. it turns by θ about the axis through the joint along the view direction, stays in its own
// plane parallel to the view plane (its depth offset d·n is kept), and its distance to that axis
// is multiplied by s. The click point itself goes exactly to the pointer: S' = P. The joint
// (d = 0) does not move. With |a| ≈ 0 (click at the joint) the transform is the identity.

import type { Vec3 } from './joint_group_selection';

export interface RotationScale {
  /** Signed angle θ in radians, counter-clockwise about the view direction. */
  angle: number;
  /** Length ratio s = |b| / |a| (≥ 0). */
  scale: number;
}

function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** ⊥(x): x minus its component along the unit vector n. */
export function inViewPlane(x: Vec3, n: Vec3): Vec3 {
  const k = dot(x, n);
  return [x[0] - k * n[0], x[1] - k * n[1], x[2] - k * n[2]];
}

/**
 * θ and s of the drag from S to P about J (see the file comment).
 * @param[in] joint  J
 * @param[in] start  S = C_S
 * @param[in] current  P
 * @param[in] n  unit view direction
 */
export function dragRotationScale(joint: Vec3, start: Vec3, current: Vec3, n: Vec3): RotationScale {
  const a = inViewPlane([start[0] - joint[0], start[1] - joint[1], start[2] - joint[2]], n);
  const b = inViewPlane([current[0] - joint[0], current[1] - joint[1], current[2] - joint[2]], n);
  const la = Math.sqrt(dot(a, a));
  const lb = Math.sqrt(dot(b, b));
  // Relative to the drag's own size, so the threshold does not depend on the model's units;
  // a start on the joint's view axis has no angle to turn from.
  const reach = Math.hypot(start[0] - joint[0], start[1] - joint[1], start[2] - joint[2]);
  if (!(la > 1e-9 * Math.max(reach, lb)) || !Number.isFinite(la + lb)) return { angle: 0, scale: 1 };
  const angle = Math.atan2(dot(n, cross(a, b)), dot(a, b));
  return { angle, scale: lb / la };
}

/**
 * Applies v' = J + (d·n) n + s R_n(θ) ⊥(d) to the listed vertices.
 * @param[in] source  #V×3 positions before the drag
 * @param[in] indices  vertices to move
 * @param[in] joint  J
 * @param[in] n  unit view direction
 * @param[in] t  θ and s
 * @param[out] out  receives the moved coordinates: out[3i..3i+2] for indices[i]
 */
export function rotateScaleAboutJoint(
  source: ArrayLike<number>,
  indices: ArrayLike<number>,
  joint: Vec3,
  n: Vec3,
  t: RotationScale,
  out: Float64Array,
): void {
  const c = Math.cos(t.angle) * t.scale;
  const s = Math.sin(t.angle) * t.scale;
  for (let i = 0; i < indices.length; i++) {
    const v = indices[i];
    const d: Vec3 = [source[3 * v] - joint[0], source[3 * v + 1] - joint[1], source[3 * v + 2] - joint[2]];
    const depth = dot(d, n);
    const p = inViewPlane(d, n);
    // Rodrigues for a vector perpendicular to the axis: R p = cos θ p + sin θ (n × p).
    const q = cross(n, p);
    for (let k = 0; k < 3; k++) out[3 * i + k] = joint[k] + depth * n[k] + c * p[k] + s * q[k];
  }
}
