// The curve the cage follows between keys (pure math, no three.js, no DOM).
//
// Keys k = 0..K−1 at strictly increasing times t_k hold the DISPLAYED cage P_k (every vertex,
// stretch applied), a vector of 3C numbers. The curve is a blend of the keys
//   P(t) = Σ_k b_k(t) · P_k
// whose basis functions b_k depend on the key times only, never on the positions.
//
// Spline (cubic Hermite with Catmull–Rom tangents, non-uniform). On [t_k, t_{k+1}], with
// h = t_{k+1} − t_k and s = (t − t_k) / h ∈ [0, 1]:
//   H00 = 2s³ − 3s² + 1,  H10 = s³ − 2s² + s,  H01 = −2s³ + 3s²,  H11 = s³ − s²
//   P(t) = H00 P_k + h H10 m_k + H01 P_{k+1} + h H11 m_{k+1}
// with the tangents
//   m_k = (P_{k+1} − P_{k−1}) / (t_{k+1} − t_{k−1})   for 0 < k < K−1,
//   m_0 = m_{K−1} = 0                                   (the motion eases in and out),
// so m_k = Σ_j a_kj P_j with slope coefficients a_kj (times only) and Σ_j a_kj = 0. Hence
//   b_j(t) = H00 δ_jk + H01 δ_j,k+1 + h (H10 a_kj + H11 a_{k+1,j}),
//   Σ_j b_j(t) = H00 + H01 = 1                          (partition of unity),
//   b_j(t_k) = δ_jk                                     (the curve passes through every key),
//   b_j'(t_k) = a_kj from both sides                    (C¹ at every key).
// Before t_0 the curve holds P_0 and after t_{K−1} it holds P_{K−1}; the zero end tangents make
// that C¹ as well. Linear: b_j is the hat function of key j (C⁰ only).
//
// Why this form. The mesh is W · cage for a fixed weight matrix W, so with mesh_k = W P_k and
// any rest mesh R:  mesh(t) = W P(t) = Σ_j b_j(t) mesh_j = R + Σ_j b_j(t) (mesh_j − R).
// That is exactly a glTF mesh with one morph target per key (mesh_j − R) whose weights are
// b_j(t). A glTF CUBICSPLINE weight sampler with, at each key k, value e_k (the unit vector) and
// in- and out-tangents (a_k0 … a_k,K−1) evaluates, per the glTF spec, to
//   H00 e_k + h H10 a_k + H01 e_{k+1} + h H11 a_{k+1} = b(t),
// and a LINEAR sampler with values e_k gives the hat functions: the exported animation is the
// app's curve exactly, no baking. Interpolating the displayed cage (not pose and stretch
// apart) keeps the curve linear in the keys, which this argument needs.

export type Interpolation = 'spline' | 'linear';

/** The interpolation kinds, for menus and validation. */
export const INTERPOLATIONS: readonly Interpolation[] = ['spline', 'linear'];

/**
 * Index k of the segment [t_k, t_{k+1}] holding t (0 ≤ k ≤ K−2), −1 before t_0, K−1 at or
 * after t_{K−1}. Binary search: O(log K).
 */
export function segmentAt(times: ArrayLike<number>, count: number, t: number): number {
  if (count === 0 || t < times[0]) return -1;
  if (t >= times[count - 1]) return count - 1;
  let lo = 0, hi = count - 1; // times[lo] <= t < times[hi]
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/**
 * The slope coefficients of key k's tangent, m_k = Σ_j a_kj P_j: at most two are non-zero,
 * a_k,k−1 = −c and a_k,k+1 = +c with c = 1 / (t_{k+1} − t_{k−1}); both end keys have none.
 * @returns c (0 for an end key or for linear interpolation)
 */
export function tangentScale(times: ArrayLike<number>, count: number, k: number, interpolation: Interpolation): number {
  if (interpolation !== 'spline' || k <= 0 || k >= count - 1) return 0;
  return 1 / (times[k + 1] - times[k - 1]);
}

/**
 * The slopes b_j'(t_k) of every basis function at key k (the glTF tangents of key k).
 * @param[out] out  K numbers, overwritten
 */
export function basisSlopesAtKey(times: ArrayLike<number>, count: number, k: number, interpolation: Interpolation, out: Float64Array): void {
  out.fill(0, 0, count);
  const c = tangentScale(times, count, k, interpolation);
  if (c === 0) return;
  out[k - 1] = -c;
  out[k + 1] = c;
}

/**
 * The non-zero basis functions at time t: up to 4 (spline) or 2 (linear) indices and values,
 * b_{index[i]}(t) = value[i]; every other b_j(t) is 0. Allocates nothing.
 * @param[out] index  at least 4 entries
 * @param[out] value  at least 4 entries
 * @returns how many entries were written (1 to 4; 0 when there are no keys)
 */
export function basisAt(
  times: ArrayLike<number>,
  count: number,
  interpolation: Interpolation,
  t: number,
  index: Int32Array,
  value: Float64Array,
): number {
  if (count === 0) return 0;
  const k = segmentAt(times, count, t);
  // On a key (or holding an end) the curve is that key alone, so it comes back bit for bit.
  if (k < 0 || k === count - 1 || t === times[k]) {
    index[0] = k < 0 ? 0 : k;
    value[0] = 1;
    return 1;
  }
  const h = times[k + 1] - times[k];
  const s = (t - times[k]) / h;
  if (interpolation === 'linear') {
    index[0] = k; value[0] = 1 - s;
    index[1] = k + 1; value[1] = s;
    return 2;
  }
  const s2 = s * s, s3 = s2 * s;
  const h00 = 2 * s3 - 3 * s2 + 1, h01 = -2 * s3 + 3 * s2;
  const h10 = h * (s3 - 2 * s2 + s), h11 = h * (s3 - s2);
  const ck = tangentScale(times, count, k, interpolation);
  const ck1 = tangentScale(times, count, k + 1, interpolation);
  // m_k contributes −ck·P_{k−1} + ck·P_{k+1}; m_{k+1} contributes −ck1·P_k + ck1·P_{k+2}.
  let n = 0;
  if (ck !== 0) { index[n] = k - 1; value[n] = -h10 * ck; n++; }
  index[n] = k; value[n] = h00 - h11 * ck1; n++;
  index[n] = k + 1; value[n] = h01 + h10 * ck; n++;
  if (ck1 !== 0) { index[n] = k + 2; value[n] = h11 * ck1; n++; }
  return n;
}

/**
 * Every basis function at time t (K numbers, mostly zero): for tests and exporters.
 * @param[out] out  K numbers, overwritten
 */
export function basisVector(times: ArrayLike<number>, count: number, interpolation: Interpolation, t: number, out: Float64Array): void {
  const index = new Int32Array(4), value = new Float64Array(4);
  out.fill(0, 0, count);
  const n = basisAt(times, count, interpolation, t, index, value);
  for (let i = 0; i < n; i++) out[index[i]] += value[i];
}

/**
 * Evaluates the curve through the displayed key cages into preallocated buffers: one frame of
 * playback allocates nothing.
 */
export class CurveEvaluator {
  private readonly index = new Int32Array(4);
  private readonly value = new Float64Array(4);

  /**
   * out = Σ_j b_j(t) · keys[j]. With no keys, `out` is left as it is.
   * @param[in] times   K strictly increasing key times
   * @param[in] keys    K displayed cages, 3C numbers each
   * @param[out] out    3C numbers
   * @returns the number of keys blended (0 to 4)
   */
  evaluate(times: ArrayLike<number>, keys: readonly ArrayLike<number>[], interpolation: Interpolation, t: number, out: Float64Array): number {
    const n = basisAt(times, keys.length, interpolation, t, this.index, this.value);
    if (n === 0) return 0;
    const first = keys[this.index[0]];
    const w0 = this.value[0];
    for (let i = 0; i < out.length; i++) out[i] = w0 * first[i];
    for (let j = 1; j < n; j++) {
      const key = keys[this.index[j]];
      const w = this.value[j];
      for (let i = 0; i < out.length; i++) out[i] += w * key[i];
    }
    return n;
  }

  /** Σ_j b_j(t) · values[j] for per-key scalars (e.g. one stretch axis). */
  scalar(times: ArrayLike<number>, values: ArrayLike<number>, count: number, interpolation: Interpolation, t: number): number {
    const n = basisAt(times, count, interpolation, t, this.index, this.value);
    let sum = 0;
    for (let j = 0; j < n; j++) sum += this.value[j] * values[this.index[j]];
    return sum;
  }
}
