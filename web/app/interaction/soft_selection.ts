// Soft selection (Blender's proportional editing), pure math, no three.js.
//
// Definitions. S is the selection, r > 0 the radius, p_v the position of cage vertex v at the
// start of the edit. Each vertex gets the distance to the nearest selected vertex
//   d(v) = min_{s ∈ S} |p_v − p_s|        (0 for v ∈ S)
// and the weight
//   w(v) = f(1 − d(v)/r)   for d(v) ≤ r,   0 beyond r,
// with x = 1 − d/r ∈ [0, 1] and the falloff f one of
//   smooth    f(x) = 3x² − 2x³   (f(0) = 0, f(1) = 1, flat at both ends)
//   linear    f(x) = x
//   sharp     f(x) = x²
//   constant  f(x) = 1
// An edit T (move, turn, scale) then takes each weighted vertex to
//   p'_v = p_v + w(v) · (T(p_v) − p_v)
// so the selection (w = 1) moves exactly by T, and a translation by t moves v by w(v)·t.

export type Falloff = 'smooth' | 'linear' | 'sharp' | 'constant';

export const FALLOFFS: readonly Falloff[] = ['smooth', 'linear', 'sharp', 'constant'];

/** f(x) for x = 1 − d/r ∈ [0, 1] (see the file comment). */
export function falloffWeight(falloff: Falloff, x: number): number {
  if (!(x >= 0)) return 0;
  const t = Math.min(1, x);
  switch (falloff) {
    case 'smooth':
      return t * t * (3 - 2 * t);
    case 'linear':
      return t;
    case 'sharp':
      return t * t;
    case 'constant':
      return 1;
  }
}

/** The vertices an edit moves and how much: the selection first (weight 1), then the rest within r. */
export interface SoftWeights {
  indices: Int32Array;
  weights: Float64Array;
  /** How many of `indices` are the selection (its distinct vertices, listed first). */
  selected: number;
}

/**
 * w(v) for every vertex with a non-zero weight (see the file comment). Brute force over
 * selection × vertices, once per edit (not per pointer event).
 * @param[in] positions  #V×3 positions at the start of the edit
 * @param[in] selection  selected vertices (weight 1, listed first in this order)
 * @param[in] radius  r; 0 (or less) means no soft selection: just the selection
 */
export function softWeights(positions: ArrayLike<number>, selection: ArrayLike<number>, radius: number, falloff: Falloff): SoftWeights {
  const count = positions.length / 3;
  const chosen = new Uint8Array(count);
  const indices: number[] = [];
  const weights: number[] = [];
  for (let i = 0; i < selection.length; i++) {
    const s = selection[i];
    if (chosen[s]) continue;
    chosen[s] = 1;
    indices.push(s);
    weights.push(1);
  }
  const selected = indices.length;
  if (radius > 0 && Number.isFinite(radius)) {
    for (let v = 0; v < count; v++) {
      if (chosen[v]) continue;
      let best = Infinity;
      for (let i = 0; i < selected; i++) {
        const s = indices[i];
        const dx = positions[3 * v] - positions[3 * s], dy = positions[3 * v + 1] - positions[3 * s + 1], dz = positions[3 * v + 2] - positions[3 * s + 2];
        best = Math.min(best, dx * dx + dy * dy + dz * dz);
      }
      const d = Math.sqrt(best);
      if (!(d <= radius)) continue;
      const w = falloffWeight(falloff, 1 - d / radius);
      if (w > 0) {
        indices.push(v);
        weights.push(w);
      }
    }
  }
  return { indices: Int32Array.from(indices), weights: Float64Array.from(weights), selected };
}

/**
 * p'_v = p_v + w(v) (T(p_v) − p_v) in place: `out` holds T(p_v) for indices[i] at out[3i..3i+2]
 * and receives the weighted result.
 * @param[in] source  #V×3 positions at the start of the edit
 */
export function blendByWeight(source: ArrayLike<number>, indices: ArrayLike<number>, weights: ArrayLike<number>, out: Float64Array): void {
  for (let i = 0; i < indices.length; i++) {
    const w = weights[i];
    if (w === 1) continue;
    const v = indices[i];
    for (let k = 0; k < 3; k++) out[3 * i + k] = source[3 * v + k] + w * (out[3 * i + k] - source[3 * v + k]);
  }
}
