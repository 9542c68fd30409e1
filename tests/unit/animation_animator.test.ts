// The page's Animator without a page: a real CagePose and PoseEditor, a stand-in for the
// Deformer (the pose is what is checked), and a fake clock for playback.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { Animator } from '../../web/app/animation/animator';
import { PoseEditor } from '../../web/app/pose_editor';
import { CagePose } from '../../web/app/cage_pose';
import type { Deformer } from '../../web/app/deformer';

const rest = Float64Array.of(0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 2);

function setup() {
  const pose = new CagePose(rest);
  const deformer = { pose, invalidate: vi.fn(), showKeyBlend: vi.fn() } as unknown as Deformer;
  const errors: string[] = [];
  let animator!: Animator;
  const editor = new PoseEditor({ shown: () => undefined, changed: () => undefined, note: () => undefined, poseEdited: (b, a) => animator.poseEdited(b, a) });
  animator = new Animator(editor, { changed: () => undefined, requestFrame: () => undefined, showStretch: () => undefined, note: () => undefined, error: (t) => errors.push(t) });
  editor.attach(deformer);
  animator.attach(deformer);
  /** A user's edit of the pose: vertex 1 moved to x, recorded like a drag. */
  const drag = (x: number) => {
    const before = pose.snapshot();
    pose.setDisplayed(1, x, 0, 0);
    editor.recordPose('vertex drag', before);
  };
  return { pose, editor, animator, errors, drag };
}

let now = 0;
beforeEach(() => { now = 1000; vi.spyOn(performance, 'now').mockImplementation(() => now); });
afterEach(() => vi.restoreAllMocks());

describe('Animator', () => {
  it('adds keys at the playhead, shows the curve between them, and undoes key edits in the pose history', () => {
    const { pose, editor, animator, drag } = setup();
    animator.addKey();
    animator.setTime(2);
    drag(4);
    expect(animator.addKey()).toBe(1);
    expect(animator.keys.map((k) => k.time)).toEqual([0, 2]);
    animator.setTime(1); // halfway; the spline eases: the x of vertex 1 is between 2 and 4
    expect(pose.display[3]).toBeCloseTo(3, 12); // symmetric ease: exactly half at the middle
    animator.setTime(0.5);
    expect(pose.display[3]).toBeGreaterThan(2);
    expect(pose.display[3]).toBeLessThan(2.5);
    editor.undo(); // the second key
    expect(animator.keys.map((k) => k.time)).toEqual([0]);
    editor.redo();
    expect(animator.keys.map((k) => k.time)).toEqual([0, 2]);
  });

  it('an edit while the playhead sits on a key updates that key; one undo reverts both', () => {
    const { pose, editor, animator, drag } = setup();
    animator.addKey();
    animator.setTime(2);
    drag(4);
    animator.addKey();
    drag(5); // on the key at 2 s
    animator.setTime(3); // after the last key the curve holds it
    expect(pose.display[3]).toBe(5);
    editor.undo();
    animator.setTime(3);
    expect(pose.display[3]).toBe(4);
    // Off a key, an edit changes the pose only.
    animator.setTime(1);
    drag(9);
    animator.setTime(3);
    expect(pose.display[3]).toBe(4);
  });

  it('refuses a retime onto another key and a duration shorter than the last key, with a message', () => {
    const { animator, errors } = setup();
    animator.addKey(0);
    animator.addKey(1);
    expect(animator.retimeKey(1, 0.0004)).toBe(1);
    expect(errors.pop()).toMatch(/not after the previous key/);
    expect(animator.keys.map((k) => k.time)).toEqual([0, 1]);
    expect(animator.changeSettings({ duration: 0.5 })).toBe(false);
    expect(errors.pop()).toMatch(/cannot be shorter than the last key \(1\.00 s\)/);
    expect(animator.settings.duration).toBe(4);
    expect(animator.changeSettings({ duration: 2, fps: 10 })).toBe(true);
    expect(animator.snap(0.34)).toBeCloseTo(0.3, 12);
  });

  it('plays on the frame grid, loops, or stops at the end; a grabbed cage pauses it', () => {
    const { editor, animator } = setup();
    animator.addKey(0);
    animator.changeSettings({ duration: 2, fps: 10, loop: true });
    animator.play();
    now += 1234;
    animator.tick(now);
    expect(animator.time).toBeCloseTo(1.2, 12);
    now += 1000;
    animator.tick(now);
    expect(animator.time).toBeCloseTo(0.2, 12); // 2.234 s wraps to 0.234, on the grid 0.2
    animator.changeSettings({ loop: false });
    now += 5000;
    animator.tick(now);
    expect(animator.time).toBe(2);
    expect(animator.playing).toBe(false);
    animator.play(); // from the end, a non-looping clip starts over
    expect(animator.time).toBe(0);
    editor.gestureActive = true;
    now += 100;
    animator.tick(now);
    expect(animator.playing).toBe(false);
  });

  it('restores recorded keys as a whole, or refuses them leaving the keys as they were', () => {
    const { animator } = setup();
    animator.addKey(0);
    const state = { settings: { duration: 3, fps: 24, loop: false, interpolation: 'linear' as const }, playhead: 1.5, keys: [{ time: 0, pose: rest, stretch: [1, 1, 1] as [number, number, number] }, { time: 3, pose: rest.map((x) => 2 * x), stretch: [1, 1, 1] as [number, number, number] }] };
    animator.restore(state);
    expect(animator.state()).toEqual(state);
    expect(() => animator.restore({ ...state, keys: [...state.keys].reverse() })).toThrow(/key 2 is at 0 s/);
    expect(animator.state()).toEqual(state);
  });
});
