// Baking, for deformations that are not linear in the cage (Green coordinates: x' depends on
// the deformed faces' normals and stretch). There mesh(t) ≠ Σ b_k(t) mesh_k between keys, so
// the exact keys-as-morph-targets form of glb_writer.ts does not hold. Instead the animation is
// sampled and the samples' meshes M_k become the morph targets, played back by glTF's
// CUBICSPLINE weights: on [t_k, t_{k+1}], h = t_{k+1} − t_k, s = (t − t_k) / h,
//   mesh(t) = H00 M_k + h H10 Σ_j out_kj M_j + H01 M_{k+1} + h H11 Σ_j in_{k+1,j} M_j
// (the Hermite basis of cage_curve.ts), where out_k / in_k are the weight tangents stored at
// sample k. They are the derivative at t_k of the polynomial through up to 5 samples nearest
// to t_k (Lagrange weights), taken only from samples on the same side of every break — the
// start times (keys, 0, the duration), where the motion is only C¹ (spline) or C⁰ (linear) —
// so in- and out-tangents differ across a break. With tangents of order h⁴ the Hermite
// segments converge as h⁴ (Catmull–Rom tangents, the earlier choice, converge as h³ and needed
// more samples). Every interval is checked at its eighths against the true mesh; each interval
// off by more than the tolerance (3/4 of the bound: between checks 1/8 apart a Hermite
// segment's error curve cannot rise by another quarter) gets its midpoint as a new sample;
// this repeats until all pass.

export interface BakedSamples {
  times: number[];
  /** The mesh at each time (copies). */
  meshes: Float32Array[];
  /** Per sample, the slope of every sample's weight arriving at it (K numbers each). */
  inSlopes: Float64Array[];
  /** Per sample, the slope of every sample's weight leaving it (K numbers each). */
  outSlopes: Float64Array[];
}

/** Baking stopped at `maxSamples` with the error still above the bound. */
export class BakeLimitError extends Error {}

/** Where each interval is checked (fractions of it), and the error allowed there (of the bound). */
const CHECKS = [0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875];
const TOLERANCE = 0.75;

/** Samples used for one tangent (the derivative of their interpolating polynomial). */
const STENCIL = 5;

/**
 * Weights w_j of the derivative at x[at] of the polynomial through (x_j, f_j): f'(x[at]) ≈ Σ w_j f_j.
 * For j ≠ i: w_j = 1/(x_j − x_i) · Π_{l≠i,j} (x_i − x_l)/(x_j − x_l); w_i = Σ_{l≠i} 1/(x_i − x_l).
 */
export function derivativeWeights(x: readonly number[], at: number): number[] {
  const xi = x[at];
  return x.map((xj, j) => {
    if (j === at) return x.reduce((sum, xl, l) => (l === at ? sum : sum + 1 / (xi - xl)), 0);
    let w = 1 / (xj - xi);
    for (let l = 0; l < x.length; l++) if (l !== at && l !== j) w *= (xi - x[l]) / (xj - x[l]);
    return w;
  });
}

/**
 * The weight slopes at sample k from samples lo..hi (a piece between two breaks, lo ≤ k ≤ hi):
 * the STENCIL samples nearest to k in that piece.
 */
function slopesAt(times: readonly number[], k: number, lo: number, hi: number, out: Float64Array): void {
  out.fill(0);
  if (hi <= lo) return;
  const size = Math.min(STENCIL, hi - lo + 1);
  const first = Math.min(Math.max(k - (size >> 1), lo), hi - size + 1);
  const nodes = times.slice(first, first + size);
  derivativeWeights(nodes, k - first).forEach((w, j) => (out[first + j] = w));
}

/** Tangents of every sample; `isBreak[k]` marks samples the stencils must not reach across. */
export function sampleSlopes(times: readonly number[], isBreak: readonly boolean[]): { inSlopes: Float64Array[]; outSlopes: Float64Array[] } {
  const K = times.length;
  const prevBreak = (i: number) => { while (i > 0 && !isBreak[i]) i--; return i; };
  const nextBreak = (i: number) => { while (i < K - 1 && !isBreak[i]) i++; return i; };
  const inSlopes: Float64Array[] = [], outSlopes: Float64Array[] = [];
  for (let k = 0; k < K; k++) {
    const inS = new Float64Array(K), outS = new Float64Array(K);
    if (k > 0) slopesAt(times, k, prevBreak(k - 1), nextBreak(k), inS);
    if (k < K - 1) slopesAt(times, k, prevBreak(k), nextBreak(k + 1), outS);
    inSlopes.push(inS);
    outSlopes.push(outS);
  }
  return { inSlopes, outSlopes };
}

/**
 * What a glTF player shows between samples k and k+1 at fraction s: the CUBICSPLINE form above.
 * @param[out] out  3N numbers
 */
export function playBaked(baked: BakedSamples, k: number, s: number, out: Float64Array): void {
  const { times, meshes, inSlopes, outSlopes } = baked;
  const h = times[k + 1] - times[k];
  const s2 = s * s, s3 = s2 * s;
  const h00 = 2 * s3 - 3 * s2 + 1, h01 = -2 * s3 + 3 * s2;
  const h10 = h * (s3 - 2 * s2 + s), h11 = h * (s3 - s2);
  out.fill(0);
  const add = (j: number, w: number) => {
    if (w === 0) return;
    const m = meshes[j];
    for (let i = 0; i < out.length; i++) out[i] += w * m[i];
  };
  for (let j = 0; j < times.length; j++) {
    add(j, (j === k ? h00 : 0) + (j === k + 1 ? h01 : 0) + h10 * outSlopes[k][j] + h11 * inSlopes[k + 1][j]);
  }
}

/** Where a bake is: after each mesh it asked for. */
export interface BakeProgress {
  /** Samples so far. */
  samples: number;
  /** Meshes evaluated so far (samples and check points). */
  evaluated: number;
}

/**
 * @param startTimes  increasing times that must be samples (the keys, 0, the duration); they are
 *                    also the breaks where the motion may not be smooth
 * @param meshAt      the mesh the app shows at time t (a copy the baker may keep)
 * @param bound       largest coordinate error allowed (e.g. 1e-4 × the bounding-box diagonal)
 * @param minGap      intervals shorter than this are not split further (e.g. a tenth of a frame)
 * @throws BakeLimitError beyond maxSamples
 */
export function bakeSamples(
  startTimes: readonly number[],
  meshAt: (t: number) => Float32Array,
  bound: number,
  minGap: number,
  maxSamples = 256,
): BakedSamples {
  const steps = bakeSteps(startTimes, meshAt, bound, minGap, maxSamples);
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
  }
}

/** How an asynchronous bake shares the thread: see bakeSamplesAsync. */
export interface BakePacing {
  /** Called before each pause, with where the bake is. */
  progress?(progress: BakeProgress): void;
  /** Called after each pause; throws to stop the bake (e.g. the user cancelled). */
  check?(): void;
  /** Longest run between pauses, in ms (default 30). */
  sliceMs?: number;
}

/**
 * bakeSamples in slices: after each mesh, once `sliceMs` have passed since the last pause, it
 * reports progress and gives the event loop a turn, so a page stays responsive and can cancel.
 * The samples are exactly bakeSamples' (the same steps in the same order).
 */
export async function bakeSamplesAsync(
  startTimes: readonly number[],
  meshAt: (t: number) => Float32Array,
  bound: number,
  minGap: number,
  pacing: BakePacing,
  maxSamples = 256,
): Promise<BakedSamples> {
  const sliceMs = pacing.sliceMs ?? 30;
  const steps = bakeSteps(startTimes, meshAt, bound, minGap, maxSamples);
  let since = performance.now();
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
    if (performance.now() - since < sliceMs) continue;
    pacing.progress?.(step.value);
    await new Promise<void>((resolve) => setTimeout(resolve, 0));
    pacing.check?.();
    since = performance.now();
  }
}

/** The bake, one mesh evaluation per step. */
function* bakeSteps(
  startTimes: readonly number[],
  meshAt: (t: number) => Float32Array,
  bound: number,
  minGap: number,
  maxSamples: number,
): Generator<BakeProgress, BakedSamples, void> {
  const progress: BakeProgress = { samples: 0, evaluated: 0 };
  const evaluate = (t: number) => {
    const mesh = meshAt(t);
    progress.evaluated++;
    return mesh;
  };
  const tolerance = TOLERANCE * bound;
  const breaks = new Set(startTimes);
  let times = [...startTimes];
  let meshes: Float32Array[] = [];
  for (const t of times) {
    meshes.push(evaluate(t));
    progress.samples = meshes.length;
    yield progress;
  }
  const blend = new Float64Array(meshes[0].length);
  // The true meshes at the last round's check points: after a split they are the new samples
  // and the new intervals' midpoints, and unchanged intervals are checked again.
  let checked = new Map<number, Float32Array>();
  for (;;) {
    const baked: BakedSamples = { times, meshes, ...sampleSlopes(times, times.map((t) => breaks.has(t))) };
    const seen = new Map<number, Float32Array>();
    const truth = (t: number) => {
      const m = seen.get(t) ?? checked.get(t) ?? evaluate(t);
      seen.set(t, m);
      return m;
    };
    const split: number[] = [];
    for (let k = 0; k + 1 < times.length; k++) {
      const gap = times[k + 1] - times[k];
      if (gap <= minGap) continue;
      for (const s of CHECKS) {
        const before = progress.evaluated;
        const want = truth(times[k] + s * gap);
        playBaked(baked, k, s, blend);
        let off = false;
        for (let i = 0; i < blend.length && !off; i++) off = Math.abs(blend[i] - want[i]) > tolerance;
        if (progress.evaluated !== before) yield progress;
        if (off) {
          split.push(k);
          break;
        }
      }
    }
    checked = seen;
    if (split.length === 0) return baked;
    if (times.length + split.length > maxSamples) {
      throw new BakeLimitError(`the animation needs more than ${maxSamples} baked samples to stay within the error bound`);
    }
    const nextTimes: number[] = [], nextMeshes: Float32Array[] = [];
    let next = 0;
    for (let k = 0; k < times.length; k++) {
      nextTimes.push(times[k]);
      nextMeshes.push(meshes[k]);
      if (split[next] === k) {
        const mid = times[k] + 0.5 * (times[k + 1] - times[k]);
        nextTimes.push(mid);
        nextMeshes.push(truth(mid));
        next++;
      }
    }
    times = nextTimes;
    meshes = nextMeshes;
    progress.samples = times.length;
    yield progress;
  }
}
