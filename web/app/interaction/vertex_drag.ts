// Plain drag of cage vertices in the view plane (pure math, no three.js): the pressed vertex
// follows the pointer on the plane through it perpendicular to the view direction, and every
// other dragged vertex moves by the same offset (a translation, so the group keeps its shape).

// `out` parameters let the pointer path reuse its arrays (no allocation per pointer event).
import type { Vec3 } from './joint_group_selection';

/**
 * Where the ray origin + t·direction (t ≥ 0) meets the plane through `point` with normal `normal`.
 * @returns the intersection, or null when the ray is parallel to the plane or points away from it
 */
export function intersectRayPlane(origin: Vec3, direction: Vec3, point: Vec3, normal: Vec3, out: [number, number, number] = [0, 0, 0]): Vec3 | null {
  const denom = direction[0] * normal[0] + direction[1] * normal[1] + direction[2] * normal[2];
  const num = (point[0] - origin[0]) * normal[0] + (point[1] - origin[1]) * normal[1] + (point[2] - origin[2]) * normal[2];
  if (Math.abs(denom) < 1e-12) return null;
  const t = num / denom;
  if (!(t >= 0) || !Number.isFinite(t)) return null;
  for (let k = 0; k < 3; k++) out[k] = origin[k] + t * direction[k];
  return out;
}

/**
 * Moves the listed vertices by `offset`.
 * @param[in] source  #V×3 positions before the drag
 * @param[in] indices  vertices to move
 * @param[in] offset  translation
 * @param[out] out  out[3i..3i+2] = source of indices[i] + offset
 */
export function translateVertices(source: ArrayLike<number>, indices: ArrayLike<number>, offset: Vec3, out: Float64Array): void {
  for (let i = 0; i < indices.length; i++) {
    const v = indices[i];
    for (let k = 0; k < 3; k++) out[3 * i + k] = source[3 * v + k] + offset[k];
  }
}

/**
 * The offset that takes the grab point to the pointer ray's hit on the grab point's view plane
 * (zero when the ray misses that plane, so a vertex never jumps to infinity).
 * @param[in] grab  the pressed vertex's position at the start of the drag
 * @param[in] n  unit view direction (normal of the drag plane)
 * @param[in] origin  pointer ray origin
 * @param[in] direction  pointer ray direction
 */
export function viewPlaneOffset(grab: Vec3, n: Vec3, origin: Vec3, direction: Vec3, out: [number, number, number] = [0, 0, 0]): Vec3 {
  const hit = intersectRayPlane(origin, direction, grab, n, out);
  if (!hit) out[0] = out[1] = out[2] = 0;
  else for (let k = 0; k < 3; k++) out[k] -= grab[k];
  return out;
}
