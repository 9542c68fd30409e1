// The morph-weights animation both GLB writers add (glb_writer.ts for a mesh the app wrote,
// document_export.ts for the user's own glTF): one sampler whose values are the app's curve
// itself. At target k the weights are e_k; for the spline (CUBICSPLINE) the in- and
// out-tangents are the basis slopes b_j'(t_k) (cage_curve.ts explains why this is exact), for a
// bake the samples' own tangents (bake.ts); for linear, LINEAR. When the clip is longer than the
// targets, a frame at 0 and one at the duration hold the first and last, so a looping player
// loops over the same span as the app. Every node given gets one channel on that sampler.
import type { Buffer, Document, Node } from '@gltf-transform/core';
import { basisSlopesAtKey } from '../animation/cage_curve';
import type { AnimationSettings } from '../animation/key_track';
import type { BakedSamples } from './bake';

/** Name of the animation the app writes (a re-export replaces it). */
export const CAGE_ANIMATION_NAME = 'cage animation';

/**
 * @param targetTimes  time of each morph target (K, increasing)
 * @param baked        when the targets are baked samples (always spline)
 */
export function addWeightsAnimation(
  document: Document,
  buffer: Buffer,
  nodes: readonly Node[],
  targetTimes: readonly number[],
  settings: AnimationSettings,
  baked?: BakedSamples,
): void {
  const K = targetTimes.length;
  // Keyframes: the targets, plus holding frames at 0 and at the duration when the clip is longer.
  const frames: { time: number; key: number; slopes: boolean }[] = [];
  const f32 = Math.fround;
  if (f32(targetTimes[0]) > 0) frames.push({ time: 0, key: 0, slopes: false });
  targetTimes.forEach((time, k) => frames.push({ time, key: k, slopes: true }));
  if (f32(settings.duration) > f32(targetTimes[K - 1])) frames.push({ time: settings.duration, key: K - 1, slopes: false });

  const spline = settings.interpolation === 'spline' || baked !== undefined;
  const perFrame = spline ? 3 * K : K;
  const output = new Float32Array(frames.length * perFrame);
  const slopes = new Float64Array(K);
  frames.forEach((frame, f) => {
    const o = f * perFrame;
    if (!spline) { output[o + frame.key] = 1; return; }
    // CUBICSPLINE element layout per keyframe: in-tangents, values, out-tangents.
    if (baked && frame.slopes) {
      const inS = baked.inSlopes[frame.key], outS = baked.outSlopes[frame.key];
      for (let j = 0; j < K; j++) { output[o + j] = inS[j]; output[o + 2 * K + j] = outS[j]; }
    } else {
      if (frame.slopes) basisSlopesAtKey(targetTimes, K, frame.key, 'spline', slopes); else slopes.fill(0);
      for (let j = 0; j < K; j++) { output[o + j] = slopes[j]; output[o + 2 * K + j] = slopes[j]; }
    }
    output[o + K + frame.key] = 1;
  });
  const sampler = document.createAnimationSampler()
    .setInput(document.createAccessor().setType('SCALAR').setArray(Float32Array.from(frames, (f) => f.time)).setBuffer(buffer))
    .setOutput(document.createAccessor().setType('SCALAR').setArray(output).setBuffer(buffer))
    .setInterpolation(spline ? 'CUBICSPLINE' : 'LINEAR');
  const animation = document.createAnimation(CAGE_ANIMATION_NAME).addSampler(sampler);
  for (const node of nodes) animation.addChannel(document.createAnimationChannel().setTargetNode(node).setTargetPath('weights').setSampler(sampler));
}
