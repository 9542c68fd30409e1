// The animation section (format 2): settings, playhead and every key, each key's displacement
// written against the previous key or the current pose, whichever differs in fewer vertices.
import type { AnimationSettings, KeyData } from '../animation/key_track';
import type { Stretch } from '../animation/cage_stretch';
import { damaged } from './errors';
import type { ByteReader, ByteWriter } from './bytes';
import { ANIMATION_TAG } from './formats';
import { applyDisplacement, movedBetween, quantize, readRuns, writeRuns } from './displacement';
import { checkAnimation } from './validation';
import type { CageDisplacement, EncodedAnimation, ShareAnimation } from './types';

export function writeAnimation(w: ByteWriter, a: ShareAnimation, settings: AnimationSettings, rest: Float64Array, step: number, current: Int32Array): void {
  const n = rest.length / 3;
  w.u8(ANIMATION_TAG);
  w.u8((settings.loop ? 1 : 0) | (settings.interpolation === 'linear' ? 2 : 0));
  w.f64(settings.duration);
  w.f64(settings.fps);
  w.f64(a.playhead);
  w.varint(a.keys.length);
  let previous: Int32Array = new Int32Array(rest.length);
  a.keys.forEach((key, k) => {
    const steps = quantize(rest, key.pose, step, `key ${k + 1}`);
    const stretched = key.stretch.some((x) => x !== 1);
    // Each key is written against the previous key or the current pose, whichever is closer
    // (the current pose is often one of the keys).
    const fromCurrent = movedBetween(steps, current) < movedBetween(steps, previous);
    const reference = fromCurrent ? current : previous;
    w.f64(key.time);
    w.u8((stretched ? 1 : 0) | (fromCurrent ? 2 : 0));
    if (stretched) for (const x of key.stretch) w.f64(x);
    const delta = new Int32Array(rest.length);
    for (let i = 0; i < delta.length; i++) delta[i] = steps[i] - reference[i];
    writeRuns(w, delta, n);
    previous = steps;
  });
}

export function readAnimation(r: ByteReader, displacement: CageDisplacement): EncodedAnimation {
  const flags = r.u8();
  if (flags > 3) damaged('unknown animation options');
  const settings = { loop: (flags & 1) !== 0, interpolation: flags & 2 ? 'linear' : 'spline', duration: r.f64(), fps: r.f64() } as AnimationSettings;
  const playhead = r.f64();
  const count = r.varint();
  if (count > 4096) damaged('too many keys');
  const n = displacement.vertexCount;
  let previous: Int32Array = new Int32Array(3 * n);
  const keys: EncodedAnimation['keys'] = [];
  for (let k = 0; k < count; k++) {
    const time = r.f64();
    const options = r.u8();
    if (options > 3) damaged(`key ${k + 1} has unknown options`);
    const stretch: Stretch = options & 1 ? [r.f64(), r.f64(), r.f64()] : [1, 1, 1];
    const reference = options & 2 ? displacement.steps : previous;
    const delta = readRuns(r, n);
    const steps = new Int32Array(3 * n);
    for (let i = 0; i < steps.length; i++) {
      const x = reference[i] + delta[i];
      if (Math.abs(x) > 0x7fffffff) damaged('a displacement is out of range');
      steps[i] = x;
    }
    previous = steps;
    keys.push({ time, stretch, displacement: { vertexCount: n, step: displacement.step, steps } });
  }
  return { settings, playhead, keys };
}

/**
 * The keys of a decoded link on the receiver's rest cage.
 * @throws ShareLinkError when the cage does not match or a key is not valid
 */
export function applyKeys(rest: Float64Array, animation: EncodedAnimation): KeyData[] {
  const keys = animation.keys.map((k) => ({ time: k.time, stretch: k.stretch, pose: applyDisplacement(rest, k.displacement) }));
  checkAnimation({ settings: animation.settings, playhead: animation.playhead, keys }, rest.length / 3);
  return keys;
}
