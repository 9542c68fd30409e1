// Samples a glTF file's morph weight animation at a time, the way a glTF player does, written
// from the glTF 2.0 specification (§3.11 Animations and Appendix C "Interpolation") and
// independent of the app's own curve (cage_curve.ts), so that it checks exported files:
// - the time is clamped to the sampler's first and last keyframe;
// - STEP holds the keyframe value, LINEAR blends the two keyframes linearly;
// - CUBICSPLINE stores (in-tangent a, value v, out-tangent b) per keyframe and evaluates, with
//   td = t_{k+1} − t_k and s = (t − t_k) / td,
//   p(s) = (2s³ − 3s² + 1) v_k + td (s³ − 2s² + s) b_k + (−2s³ + 3s²) v_{k+1} + td (s³ − s²) a_{k+1}.
// Only 'weights' channels are sampled (node transforms stay at rest).
import type { Document, Node } from '@gltf-transform/core';

/** A weight channel of the first animation, sampled. */
export interface SampledWeights {
  /** Morph weights per animated node at the time. */
  weights: Map<Node, number[]>;
  /** The clip's span: the earliest and latest keyframe time of the animation. */
  start: number;
  end: number;
}

/**
 * @param document  as read by readGltfDocument (already checked)
 * @param time      seconds
 * @returns null when the file has no animation
 */
export function sampleMorphWeights(document: Document, time: number): SampledWeights | null {
  const animation = document.getRoot().listAnimations()[0];
  if (!animation) return null;
  let start = Infinity, end = -Infinity;
  for (const sampler of animation.listSamplers()) {
    const input = sampler.getInput()!;
    start = Math.min(start, input.getScalar(0));
    end = Math.max(end, input.getScalar(input.getCount() - 1));
  }
  const weights = new Map<Node, number[]>();
  for (const channel of animation.listChannels()) {
    const node = channel.getTargetNode();
    const sampler = channel.getSampler();
    if (channel.getTargetPath() !== 'weights' || !node || !sampler) continue;
    const input = sampler.getInput()!, output = sampler.getOutput()!;
    const frames = input.getCount();
    const cubic = sampler.getInterpolation() === 'CUBICSPLINE';
    const perFrame = output.getCount() * output.getElementSize() / frames;
    const targets = cubic ? perFrame / 3 : perFrame;
    if (!Number.isInteger(targets) || targets < 1) throw new RangeError('a weights sampler output does not hold whole keyframes');
    const value = (frame: number, part: number, j: number): number => output.getScalar(frame * perFrame + (cubic ? part * targets : 0) + j);
    const t = Math.min(Math.max(time, input.getScalar(0)), input.getScalar(frames - 1));
    let k = 0;
    while (k < frames - 2 && input.getScalar(k + 1) <= t) k++;
    const t0 = input.getScalar(k), t1 = frames > 1 ? input.getScalar(k + 1) : t0;
    const td = t1 - t0;
    const s = td > 0 ? Math.min(Math.max((t - t0) / td, 0), 1) : 0;
    const out: number[] = [];
    for (let j = 0; j < targets; j++) {
      if (frames === 1 || sampler.getInterpolation() === 'STEP') {
        out.push(value(t >= t1 && frames > 1 ? k + 1 : k, 1, j));
      } else if (!cubic) {
        out.push((1 - s) * value(k, 0, j) + s * value(k + 1, 0, j));
      } else {
        const s2 = s * s, s3 = s2 * s;
        out.push((2 * s3 - 3 * s2 + 1) * value(k, 1, j) + td * (s3 - 2 * s2 + s) * value(k, 2, j) +
          (-2 * s3 + 3 * s2) * value(k + 1, 1, j) + td * (s3 - s2) * value(k + 1, 0, j));
      }
    }
    weights.set(node, out);
  }
  return { weights, start, end };
}
