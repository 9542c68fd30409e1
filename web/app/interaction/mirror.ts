// Mirror editing: pairs of cage vertices across a plane, and the mirrored displacement (pure).
//
// Definitions. a ∈ {0, 1, 2} is the mirror axis (x, y, z), c the centre of the mesh's bounding
// box, and the plane is x_a = c_a. The reflection of p is
//   M(p) = p with p_a replaced by 2 c_a − p_a,
// and of a displacement d (a vector): M(d) = d with d_a replaced by −d_a.
// With τ the pairing tolerance (τ = mean cage edge / 4 by default), the partner of v is
//   m(v) = argmin_w |M(p_v) − p_w|   if that distance is ≤ τ, else none (v is unpaired).
// m(v) = v means v lies on the plane (within τ/2): it stays on it, i.e. its displacement loses its
// a-component. An edit that moves a set A of vertices by displacements d_v then moves each partner
// m(v) ∉ A by M(d_v); a partner that is itself in A keeps its own displacement.

import type { Vec3 } from './joint_group_selection';

export type MirrorAxis = 'off' | 'x' | 'y' | 'z';

export const MIRROR_AXES: readonly MirrorAxis[] = ['off', 'x', 'y', 'z'];

export function axisIndex(axis: Exclude<MirrorAxis, 'off'>): 0 | 1 | 2 {
  return axis === 'x' ? 0 : axis === 'y' ? 1 : 2;
}

/** Mean length of the cage's distinct edges. */
export function meanEdgeLength(positions: ArrayLike<number>, triangles: ArrayLike<number>): number {
  const seen = new Set<number>();
  const count = positions.length / 3;
  let total = 0, edges = 0;
  for (let t = 0; t + 2 < triangles.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[t + k], b = triangles[t + ((k + 1) % 3)];
      if (a === b) continue;
      const key = Math.min(a, b) * count + Math.max(a, b);
      if (seen.has(key)) continue;
      seen.add(key);
      total += Math.hypot(positions[3 * a] - positions[3 * b], positions[3 * a + 1] - positions[3 * b + 1], positions[3 * a + 2] - positions[3 * b + 2]);
      edges++;
    }
  }
  return edges > 0 ? total / edges : 0;
}

export interface MirrorPairs {
  axis: 0 | 1 | 2;
  /** c_a: the plane's coordinate on the axis. */
  plane: number;
  /** m(v), or −1 when v is unpaired; m(v) = v on the plane. */
  partner: Int32Array;
  unpaired: number;
}

/**
 * m(v) for every vertex (see the file comment). Brute force, once per cage and axis.
 * @param[in] positions  #V×3 (the rest cage)
 * @param[in] centre  c, the centre of the mesh's bounding box
 * @param[in] tolerance  τ
 */
export function mirrorPairs(positions: ArrayLike<number>, axis: 0 | 1 | 2, centre: Vec3, tolerance: number): MirrorPairs {
  const count = positions.length / 3;
  const partner = new Int32Array(count).fill(-1);
  const plane = centre[axis];
  const limit = tolerance * tolerance;
  let unpaired = 0;
  for (let v = 0; v < count; v++) {
    const r0 = positions[3 * v], r1 = positions[3 * v + 1], r2 = positions[3 * v + 2];
    const rx = axis === 0 ? 2 * plane - r0 : r0, ry = axis === 1 ? 2 * plane - r1 : r1, rz = axis === 2 ? 2 * plane - r2 : r2;
    let best = -1, bestDistance = Infinity;
    for (let w = 0; w < count; w++) {
      const dx = positions[3 * w] - rx, dy = positions[3 * w + 1] - ry, dz = positions[3 * w + 2] - rz;
      const d = dx * dx + dy * dy + dz * dz;
      if (d < bestDistance) {
        bestDistance = d;
        best = w;
      }
    }
    if (best >= 0 && bestDistance <= limit) partner[v] = best;
    else unpaired++;
  }
  return { axis, plane, partner, unpaired };
}

/** The vertices an edit moves once mirrored: `indices` (the edit's own), then the partners it adds. */
export interface MirrorSpread {
  indices: Int32Array;
  /** For each added partner (indices[own + j]), the slot i of the vertex it mirrors. */
  from: Int32Array;
  /** How many of `indices` are the edit's own. */
  own: number;
  /** For each own slot: 1 when the vertex is on the plane (its a-displacement is dropped). */
  onPlane: Uint8Array;
}

/** The partners an edit of `indices` adds (see MirrorSpread); pairs null or none: just the indices. */
export function mirrorSpread(indices: ArrayLike<number>, pairs: MirrorPairs | null): MirrorSpread {
  const own = indices.length;
  const all = Array.from(indices);
  const from: number[] = [];
  const onPlane = new Uint8Array(own);
  if (pairs) {
    const inEdit = new Set(all);
    for (let i = 0; i < own; i++) {
      const m = pairs.partner[indices[i]];
      if (m < 0) continue;
      if (m === indices[i]) onPlane[i] = 1;
      else if (!inEdit.has(m)) {
        inEdit.add(m);
        all.push(m);
        from.push(i);
      }
    }
  }
  return { indices: Int32Array.from(all), from: Int32Array.from(from), own, onPlane };
}

/**
 * Completes `out` for the spread: out[3i..3i+2] for i < own is the edit's result for indices[i]
 * (on-plane vertices get their a-coordinate back from `source`); for each partner j the result is
 * source + M(displacement of the vertex it mirrors). In place, allocates nothing.
 * @param[in] source  #V×3 positions at the start of the edit
 */
export function applyMirror(source: ArrayLike<number>, spread: MirrorSpread, axis: 0 | 1 | 2, out: Float64Array): void {
  const { indices, from, own, onPlane } = spread;
  for (let i = 0; i < own; i++) if (onPlane[i]) out[3 * i + axis] = source[3 * indices[i] + axis];
  for (let j = 0; j < from.length; j++) {
    const i = from[j], u = indices[i], m = indices[own + j];
    for (let k = 0; k < 3; k++) {
      const d = out[3 * i + k] - source[3 * u + k];
      out[3 * (own + j) + k] = source[3 * m + k] + (k === axis ? -d : d);
    }
  }
}
