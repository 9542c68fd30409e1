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
export function dragRotationScale(joint: Vec3, start: Vec3, current: Vec3, n: Vec3, out: RotationScale = { angle: 0, scale: 1 }): RotationScale {
  // a = ⊥(S − J), b = ⊥(P − J), written out so that nothing is allocated per pointer event.
  const sx = start[0] - joint[0], sy = start[1] - joint[1], sz = start[2] - joint[2];
  const px = current[0] - joint[0], py = current[1] - joint[1], pz = current[2] - joint[2];
  const ks = sx * n[0] + sy * n[1] + sz * n[2], kp = px * n[0] + py * n[1] + pz * n[2];
  const ax = sx - ks * n[0], ay = sy - ks * n[1], az = sz - ks * n[2];
  const bx = px - kp * n[0], by = py - kp * n[1], bz = pz - kp * n[2];
  const la = Math.sqrt(ax * ax + ay * ay + az * az);
  const lb = Math.sqrt(bx * bx + by * by + bz * bz);
  // Relative to the drag's own size, so the threshold does not depend on the model's units;
  // a start on the joint's view axis has no angle to turn from.
  const reach = Math.sqrt(sx * sx + sy * sy + sz * sz); // not Math.hypot: its arguments are boxed
  out.angle = 0;
  out.scale = 1;
  if (!(la > 1e-9 * Math.max(reach, lb)) || !Number.isFinite(la + lb)) return out;
  const crossN = n[0] * (ay * bz - az * by) + n[1] * (az * bx - ax * bz) + n[2] * (ax * by - ay * bx);
  out.angle = Math.atan2(crossN, ax * bx + ay * by + az * bz);
  out.scale = lb / la;
  return out;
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
  const nx = n[0], ny = n[1], nz = n[2]; // no destructuring: it runs the array iterator
  for (let i = 0; i < indices.length; i++) {
    const v = indices[i];
    const dx = source[3 * v] - joint[0], dy = source[3 * v + 1] - joint[1], dz = source[3 * v + 2] - joint[2];
    const depth = dx * nx + dy * ny + dz * nz;
    const px = dx - depth * nx, py = dy - depth * ny, pz = dz - depth * nz; // p = ⊥(d)
    // Rodrigues for a vector perpendicular to the axis: R p = cos θ p + sin θ (n × p).
    const qx = ny * pz - nz * py, qy = nz * px - nx * pz, qz = nx * py - ny * px;
    out[3 * i] = joint[0] + depth * nx + c * px + s * qx;
    out[3 * i + 1] = joint[1] + depth * ny + c * py + s * qy;
    out[3 * i + 2] = joint[2] + depth * nz + c * pz + s * qz;
  }
}
