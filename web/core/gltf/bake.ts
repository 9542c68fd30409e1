// Baking, for deformations that are not linear in the cage (Green coordinates: x' depends on
// the deformed faces' normals and stretch). There mesh(t) ≠ Σ b_k(t) mesh_k between keys, so
// the exact keys-as-morph-targets form of glb_writer.ts does not hold. Instead the animation is
// sampled and the samples' meshes become the morph targets, played back by the same spline
// (cage_curve.ts, here over the sample meshes: exact as CUBICSPLINE weights, see there).
// Samples start at the given times (keys, 0, the duration); every interval is checked at 1/4,
// 1/2 and 3/4 of it against the true mesh, and each interval that is off by more than the
// tolerance (half the bound, for the points between checks) gets its midpoint as a new sample;
// this repeats until all pass. Cubic Hermite samples converge as h⁴, so few are needed.
import { CurveEvaluator } from '../animation/cage_curve';

export interface BakedSamples {
  times: number[];
  /** The mesh at each time (copies). */
  meshes: Float32Array[];
}

/** Baking stopped at `maxSamples` with the error still above the bound. */
export class BakeLimitError extends Error {}

/**
 * @param startTimes  increasing times that must be samples (the keys, 0, the duration)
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
  const tolerance = bound / 2;
  let times = [...startTimes];
  let meshes = times.map((t) => meshAt(t));
  const curve = new CurveEvaluator();
  const blend = new Float64Array(meshes[0].length);
  const offBy = (t: number, truth: Float32Array): number => {
    curve.evaluate(times, meshes, 'spline', t, blend);
    let worst = 0;
    for (let i = 0; i < blend.length; i++) worst = Math.max(worst, Math.abs(blend[i] - truth[i]));
    return worst;
  };
  for (;;) {
    const split: number[] = [];
    for (let k = 0; k + 1 < times.length; k++) {
      const gap = times[k + 1] - times[k];
      if (gap <= minGap) continue;
      if ([0.5, 0.25, 0.75].some((s) => offBy(times[k] + s * gap, meshAt(times[k] + s * gap)) > tolerance)) split.push(k);
    }
    if (split.length === 0) return { times, meshes };
    if (times.length + split.length > maxSamples) {
      throw new BakeLimitError(`the animation needs more than ${maxSamples} baked samples to stay within the error bound`);
    }
    const nextTimes: number[] = [], nextMeshes: Float32Array[] = [];
    let s = 0;
    for (let k = 0; k < times.length; k++) {
      nextTimes.push(times[k]);
      nextMeshes.push(meshes[k]);
      if (split[s] === k) {
        const mid = (times[k] + times[k + 1]) / 2;
        nextTimes.push(mid);
        nextMeshes.push(meshAt(mid));
        s++;
      }
    }
    times = nextTimes;
    meshes = nextMeshes;
  }
}
