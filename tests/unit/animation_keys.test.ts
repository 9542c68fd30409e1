import { describe, expect, it } from 'vitest';
import {
  ANIMATION_LIMITS, AnimationError, DEFAULT_ANIMATION_SETTINGS, KeyTrack, checkAnimationSettings, checkKeys,
} from '../../web/core/animation/key_track';
import { applyStretch, cageBarycentre } from '../../web/core/animation/cage_stretch';

const rest = Float64Array.of(0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 2);
const moved = (dx: number) => rest.map((x, i) => (i % 3 === 0 ? x + dx : x));

function reason(f: () => unknown): string {
  try { f(); } catch (e) { expect(e).toBeInstanceOf(AnimationError); return (e as AnimationError).reason; }
  throw new Error('expected an AnimationError');
}

describe('KeyTrack', () => {
  it('keeps keys sorted by time, replaces a key at the same time, and keeps the displayed cage', () => {
    const track = new KeyTrack(rest);
    expect(track.add(2, moved(1), [1, 1, 1], 4)).toBe(0);
    expect(track.add(0.5, moved(2), [2, 1, 1], 4)).toBe(0);
    expect(track.add(3, moved(3), [1, 1, 1], 4)).toBe(2);
    expect(Array.from(track.times.subarray(0, track.length))).toEqual([0.5, 2, 3]);
    expect(track.add(2 + 1e-4, moved(9), [1, 1, 1], 4)).toBe(1); // replaces the key at 2 s
    expect(track.length).toBe(3);
    expect(track.keys[1].pose[0]).toBe(9);
    const display = new Float64Array(12);
    applyStretch(moved(2), cageBarycentre(rest), [2, 1, 1], display);
    expect(Array.from(track.displayed[0])).toEqual(Array.from(display));
    // Unstretched keys display their pose bit for bit.
    expect(Array.from(track.displayed[2])).toEqual(Array.from(moved(3)));
  });

  it('retimes, refusing a collision without changing anything, and removes', () => {
    const track = new KeyTrack(rest);
    track.add(1, moved(1), [1, 1, 1], 4);
    track.add(2, moved(2), [1, 1, 1], 4);
    expect(track.retime(0, 3, 4)).toBe(1);
    expect(Array.from(track.times.subarray(0, 2))).toEqual([2, 3]);
    expect(track.keys[1].pose[0]).toBe(1);
    const before = track.snapshot();
    expect(reason(() => track.retime(0, 3.0002, 4))).toMatch(/not after the previous key/);
    expect(track.snapshot()).toEqual(before);
    expect(track.retime(0, 99, 4)).toBe(1); // clamped to the duration... which collides? no: 4 ≠ 3
    expect(track.keys[1].time).toBe(4);
    track.remove(0);
    expect(track.length).toBe(1);
    expect(reason(() => track.remove(5))).toMatch(/there is no key 6/);
  });

  it('refuses keys that do not fit, leaving the track as it was', () => {
    const track = new KeyTrack(rest);
    track.add(1, moved(1), [1, 1, 1], 4);
    const before = track.snapshot();
    expect(reason(() => track.add(5, moved(1), [1, 1, 1], 4))).toMatch(/key 2 is at 5 s, outside the clip \(0 to 4 s\)/);
    expect(reason(() => track.add(2, rest.subarray(0, 9), [1, 1, 1], 4))).toMatch(/does not hold 4 cage vertices/);
    expect(reason(() => track.add(2, moved(NaN), [1, 1, 1], 4))).toMatch(/cage vertex 1 is not finite/);
    expect(reason(() => track.add(2, moved(1), [0, 1, 1], 4))).toMatch(/stretch factors/);
    expect(reason(() => track.restore([{ time: 1, pose: moved(1), stretch: [1, 1, 1] }, { time: 0.5, pose: moved(1), stretch: [1, 1, 1] }], 4)))
      .toMatch(/key 2 is at 0.5 s, not after the previous key/);
    expect(track.snapshot()).toEqual(before);
    const many = Array.from({ length: ANIMATION_LIMITS.maxKeys + 1 }, (_, i) => ({ time: i * 0.01, pose: rest, stretch: [1, 1, 1] as [number, number, number] }));
    expect(reason(() => checkKeys(many, 4, 10))).toMatch(/more than the 64/);
  });

  it('validates settings, and the defaults are valid', () => {
    expect(checkAnimationSettings({ ...DEFAULT_ANIMATION_SETTINGS })).toEqual(DEFAULT_ANIMATION_SETTINGS);
    expect(reason(() => checkAnimationSettings({ ...DEFAULT_ANIMATION_SETTINGS, duration: 0 }))).toMatch(/duration 0 is not/);
    expect(reason(() => checkAnimationSettings({ ...DEFAULT_ANIMATION_SETTINGS, fps: 1000 }))).toMatch(/frame rate 1000/);
    expect(reason(() => checkAnimationSettings({ ...DEFAULT_ANIMATION_SETTINGS, interpolation: 'step' }))).toMatch(/unknown interpolation 'step'/);
    expect(reason(() => checkAnimationSettings({ ...DEFAULT_ANIMATION_SETTINGS, loop: 1 }))).toMatch(/loop/);
    expect(reason(() => checkAnimationSettings(null))).toMatch(/missing/);
  });
});
