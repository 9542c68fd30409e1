import { describe, expect, it } from 'vitest';
import { CagePose } from '../../web/app/cage_pose';
import { PendingEdit, PoseHistory } from '../../web/app/pose_history';

describe('PoseHistory', () => {
  it('undoes and redoes edits to exact snapshots, newest first', () => {
    const pose = new CagePose(new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
    const history = new PoseHistory();
    const s0 = pose.snapshot();
    pose.setDisplayed(1, 2, 0.1, 0.3);
    const s1 = pose.snapshot();
    expect(history.record('drag', s0, s1)).toBe(true);
    pose.stretch[0] = 1.7;
    pose.updateDisplay();
    const s2 = pose.snapshot();
    expect(history.record('stretch', s1, s2)).toBe(true);

    const u1 = history.undo()!;
    expect(u1.label).toBe('stretch');
    pose.restore(u1.before);
    expect(Array.from(pose.pose)).toEqual(Array.from(s1.pose));
    expect(pose.stretch).toEqual([1, 1, 1]);
    const u2 = history.undo()!;
    pose.restore(u2.before);
    expect(pose.atRest).toBe(true);
    expect(history.undo()).toBeNull();

    pose.restore(history.redo()!.after);
    pose.restore(history.redo()!.after);
    expect(Array.from(pose.display)).toEqual(Array.from(s2.pose).map((x, i) => (i % 3 === 0 ? pose.barycentre[0] + 1.7 * (x - pose.barycentre[0]) : x)));
    expect(history.redo()).toBeNull();
  });

  it('keeps its own copies: later edits of the pose do not change recorded snapshots', () => {
    const pose = new CagePose(new Float64Array([0, 0, 0, 1, 1, 1]));
    const history = new PoseHistory();
    const before = pose.snapshot();
    pose.setDisplayed(0, 5, 5, 5);
    const after = pose.snapshot();
    history.record('drag', before, after);
    after.pose[0] = 42;
    before.stretch[1] = 9;
    const edit = history.undo()!;
    expect(edit.after.pose[0]).toBe(5);
    expect(edit.before.stretch).toEqual([1, 1, 1]);
  });

  it('does not record edits that change nothing, and a new edit clears redo', () => {
    const pose = new CagePose(new Float64Array([0, 0, 0]));
    const history = new PoseHistory();
    expect(history.record('nothing', pose.snapshot(), pose.snapshot())).toBe(false);
    expect(history.canUndo).toBe(false);
    const s0 = pose.snapshot();
    pose.setDisplayed(0, 1, 0, 0);
    history.record('a', s0, pose.snapshot());
    history.undo();
    expect(history.canRedo).toBe(true);
    history.record('b', s0, { pose: new Float64Array([2, 0, 0]), stretch: [1, 1, 1] });
    expect(history.canRedo).toBe(false);
  });

  it('forgets the oldest edits beyond its limit', () => {
    const history = new PoseHistory(3);
    for (let i = 0; i < 5; i++) history.record('e' + i, { pose: new Float64Array([i]), stretch: [1, 1, 1] }, { pose: new Float64Array([i + 1]), stretch: [1, 1, 1] });
    expect([history.undo()!.label, history.undo()!.label, history.undo()!.label, history.undo()]).toEqual(['e4', 'e3', 'e2', null]);
  });
});

describe('PendingEdit', () => {
  it('collects a continuous edit into one entry from its first step to its commit', () => {
    const pose = new CagePose(new Float64Array([1, 2, 3, 4, 5, 6]));
    const history = new PoseHistory();
    const pending = new PendingEdit(history, () => pose.snapshot());
    for (const s of [1.1, 1.2, 1.5]) {
      pending.begin();
      pose.stretch[0] = s;
    }
    expect(pending.commit('stretch x')).toBe(true);
    expect(pending.active).toBe(false);
    const edit = history.undo()!;
    expect(edit.before.stretch).toEqual([1, 1, 1]);
    expect(edit.after.stretch).toEqual([1.5, 1, 1]);
    expect(history.undo()).toBeNull();
    expect(pending.commit('nothing pending')).toBe(false);
  });
});
