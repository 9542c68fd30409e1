import { describe, expect, it } from 'vitest';
import { CagePose, type Stretch } from '../../web/app/cage_pose';
import { EditHistory } from '../../web/app/edit_history';
import { PoseEditor } from '../../web/app/pose_editor';

/** An editor on a real CagePose, recording what it tells the page. */
function editorOn(rest: number[]) {
  const pose = new CagePose(new Float64Array(rest));
  const shown: Stretch[] = [];
  const notes: string[] = [];
  let invalidations = 0;
  const editor = new PoseEditor({ shown: (s) => shown.push([...s]), changed: () => {}, note: (t) => notes.push(t) });
  editor.attach({ pose, invalidate: () => invalidations++ });
  return { pose, editor, shown, notes, invalidations: () => invalidations };
}

describe('PoseEditor', () => {
  it('undoes and redoes edits to exact poses, newest first', () => {
    const { pose, editor, shown } = editorOn([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const s0 = pose.snapshot();
    pose.setDisplayed(1, 2, 0.1, 0.3);
    const s1 = pose.snapshot();
    expect(editor.recordPose('drag', s0)).toBe(true);
    editor.stretchChanged(0, 1.7, true);
    const s2 = pose.snapshot();

    expect(editor.undo()).toBe(true);
    expect(Array.from(pose.pose)).toEqual(Array.from(s1.pose));
    expect(pose.stretch).toEqual([1, 1, 1]);
    expect(shown.at(-1)).toEqual([1, 1, 1]);
    expect(editor.undo()).toBe(true);
    expect(pose.atRest).toBe(true);
    expect(editor.undo()).toBe(false);

    editor.redo();
    editor.redo();
    expect(Array.from(pose.pose)).toEqual(Array.from(s2.pose));
    expect(shown.at(-1)).toEqual([1.7, 1, 1]);
    expect(Array.from(pose.display)).toEqual(Array.from(s2.pose).map((x, i) => (i % 3 === 0 ? pose.barycentre[0] + 1.7 * (x - pose.barycentre[0]) : x)));
    expect(editor.redo()).toBe(false);
  });

  it('keeps its own copies: later changes of the snapshots do not change recorded edits', () => {
    const { pose, editor } = editorOn([0, 0, 0, 1, 1, 1]);
    const before = pose.snapshot();
    pose.setDisplayed(0, 5, 5, 5);
    const after = pose.snapshot();
    editor.recordPose('drag', before, after);
    after.pose[0] = 42;
    before.stretch[1] = 9;
    editor.undo();
    expect(pose.stretch).toEqual([1, 1, 1]);
    editor.redo();
    expect(pose.pose[0]).toBe(5);
  });

  it('does not record edits that change nothing, and a new edit clears redo', () => {
    const { pose, editor } = editorOn([0, 0, 0]);
    expect(editor.recordPose('nothing', pose.snapshot())).toBe(false);
    expect(editor.history.canUndo).toBe(false);
    const s0 = pose.snapshot();
    pose.setDisplayed(0, 1, 0, 0);
    editor.recordPose('a', s0);
    editor.undo();
    expect(editor.history.canRedo).toBe(true);
    editor.recordPose('b', s0, { pose: new Float64Array([2, 0, 0]), stretch: [1, 1, 1] });
    expect(editor.history.canRedo).toBe(false);
  });

  it('collects a moving stretch slider into one edit, from its first step to its release', () => {
    const { pose, editor, notes } = editorOn([1, 2, 3, 4, 5, 6]);
    for (const s of [1.1, 1.2, 1.5]) editor.stretchChanged(0, s, false);
    editor.stretchChanged(0, 1.6, true);
    expect(pose.stretch).toEqual([1.6, 1, 1]);
    expect(editor.undo()).toBe(true);
    expect(pose.stretch).toEqual([1, 1, 1]);
    expect(notes.at(-1)).toBe('Undid stretch x.');
    expect(editor.undo()).toBe(false);
  });

  it('records a slider still held when undo is pressed, then undoes it', () => {
    const { pose, editor } = editorOn([1, 2, 3, 4, 5, 6]);
    editor.stretchChanged(2, 2, false);
    expect(editor.undo()).toBe(true);
    expect(pose.stretch).toEqual([1, 1, 1]);
    editor.redo();
    expect(pose.stretch).toEqual([1, 1, 2]);
  });

  it('resets as an undoable edit, and waits while a gesture edits the pose', () => {
    const { pose, editor } = editorOn([0, 0, 0, 1, 0, 0]);
    const s0 = pose.snapshot();
    pose.setDisplayed(1, 3, 0, 0);
    editor.recordPose('drag', s0);
    editor.gestureActive = true;
    editor.reset();
    expect(editor.undo()).toBe(false);
    expect(pose.pose[3]).toBe(3);
    editor.gestureActive = false;
    editor.reset();
    expect(pose.atRest).toBe(true);
    editor.undo();
    expect(pose.pose[3]).toBe(3);
  });

  it('keeps other kinds of edits in the same order as pose edits', () => {
    const { pose, editor } = editorOn([0, 0, 0]);
    const log: string[] = [];
    const s0 = pose.snapshot();
    pose.setDisplayed(0, 1, 0, 0);
    editor.recordPose('drag', s0);
    editor.record({ label: 'key', undo: () => void log.push('undo key'), redo: () => void log.push('redo key') });
    editor.undo();
    expect(log).toEqual(['undo key']);
    expect(pose.pose[0]).toBe(1);
    editor.undo();
    expect(pose.pose[0]).toBe(0);
    editor.redo();
    editor.redo();
    expect(log).toEqual(['undo key', 'redo key']);
  });

  it('starts an empty history for a new target', () => {
    const { pose, editor } = editorOn([0, 0, 0]);
    const s0 = pose.snapshot();
    pose.setDisplayed(0, 1, 0, 0);
    editor.recordPose('drag', s0);
    editor.attach({ pose: new CagePose(new Float64Array([0, 0, 0])), invalidate: () => {} });
    expect(editor.history.canUndo).toBe(false);
  });
});

describe('EditHistory', () => {
  it('forgets the oldest edits beyond its limit', () => {
    const history = new EditHistory(3);
    for (let i = 0; i < 5; i++) history.record({ label: 'e' + i, undo: () => {}, redo: () => {} });
    expect([history.undo()!.label, history.undo()!.label, history.undo()!.label, history.undo()]).toEqual(['e4', 'e3', 'e2', null]);
  });
});

/** An edit whose undo and redo take time: each returns a promise the test settles. */
function slowEdit(label: string, log: string[]) {
  const settle: ((done: boolean) => void)[] = [];
  const edit = {
    label,
    undo: () => new Promise<boolean>((resolve) => (log.push('undo ' + label), settle.push(resolve))),
    redo: () => new Promise<boolean>((resolve) => (log.push('redo ' + label), settle.push(resolve))),
  };
  return { edit, settle: (done: boolean) => settle.shift()!(done) };
}

describe('EditHistory with edits that take time', () => {
  const quick = (label: string, log: string[]) => ({ label, undo: () => void log.push('undo ' + label), redo: () => void log.push('redo ' + label) });

  it('moves a slow edit only once it resolved true; resolved false it stays, and nothing else runs meanwhile', async () => {
    const log: string[] = [];
    const history = new EditHistory();
    history.record(quick('a', log));
    const slow = slowEdit('b', log);
    history.record(slow.edit);
    expect(history.undo()).toBe(slow.edit);
    expect(history.pending).not.toBeNull();
    expect(history.undo()).toBeNull(); // 'a' waits for 'b'
    expect(history.redo()).toBeNull();
    slow.settle(false); // cancelled: 'b' is still the newest edit
    expect(await history.pending).toBe(false);
    expect(history.pending).toBeNull();
    expect(history.canRedo).toBe(false);
    expect(history.undo()).toBe(slow.edit);
    slow.settle(true);
    expect(await history.pending).toBe(true);
    expect(history.canRedo).toBe(true);
    expect(history.undo()!.label).toBe('a');
    expect(history.redo()!.label).toBe('a');
    expect(history.redo()).toBe(slow.edit);
    slow.settle(true);
    await history.pending;
    expect(history.canRedo).toBe(false);
    expect(log).toEqual(['undo b', 'undo b', 'undo a', 'redo a', 'redo b']);
  });

  it('drops edits recorded while a slow step ran once it is done (they edited what it replaced), keeps them when it was cancelled', async () => {
    const log: string[] = [];
    const history = new EditHistory();
    const slow = slowEdit('s', log);
    history.record(slow.edit);
    history.undo();
    history.record(quick('during', log));
    slow.settle(true);
    await history.pending;
    expect(history.canUndo).toBe(false);
    expect(history.redo()).toBe(slow.edit); // the redo survived the edit made meanwhile
    history.record(quick('during redo', log));
    slow.settle(false);
    await history.pending;
    expect(history.canRedo).toBe(false); // the edit made meanwhile stands, as if just made
    expect(history.undo()!.label).toBe('during redo');
    expect(history.undo()).toBeNull(); // 'during' went with the undone step
  });

  it('a clear while a slow step runs leaves the history empty', async () => {
    const history = new EditHistory();
    const slow = slowEdit('s', []);
    history.record(slow.edit);
    history.undo();
    history.clear();
    slow.settle(true);
    expect(await history.pending).toBe(true);
    expect(history.canUndo || history.canRedo).toBe(false);
  });
});

describe('PoseEditor nested history (edit cage mode)', () => {
  it('sets the posing history aside for the mode and gives it back as it was', () => {
    const { pose, editor, notes } = editorOn([0, 0, 0, 1, 0, 0]);
    const s0 = pose.snapshot();
    pose.setDisplayed(1, 2, 0, 0);
    editor.recordPose('pose drag', s0);
    const posing = editor.history;
    const rest = new CagePose(new Float64Array([0, 0, 0, 1, 0, 0]));
    editor.beginNested({ pose: rest, invalidate: () => {} });
    expect(editor.history).not.toBe(posing);
    expect(editor.undo()).toBe(false);
    expect(notes.at(-1)).toMatch(/Nothing to undo in edit cage mode/);
    const r0 = rest.snapshot();
    rest.setDisplayed(0, 0, 0, 3);
    editor.recordPose('rest drag', r0);
    editor.undo();
    expect(rest.atRest).toBe(true);
    expect(Array.from(pose.pose)).toEqual([0, 0, 0, 2, 0, 0]); // the posing target is untouched
    editor.endNested();
    editor.retarget({ pose, invalidate: () => {} });
    expect(editor.history).toBe(posing);
    expect(editor.history.canRedo).toBe(false);
    expect(editor.undo()).toBe(true);
    expect(pose.atRest).toBe(true);
  });

  it('keeps the history through one attach after keepHistoryOnAttach; the next attach clears it', () => {
    const { pose, editor } = editorOn([0, 0, 0]);
    const s0 = pose.snapshot();
    pose.setDisplayed(0, 1, 0, 0);
    editor.recordPose('drag', s0);
    const other = new CagePose(new Float64Array([0, 0, 0]));
    editor.keepHistoryOnAttach();
    editor.attach({ pose: other, invalidate: () => {} });
    expect(editor.history.canUndo).toBe(true);
    editor.undo();
    expect(Array.from(other.pose)).toEqual([0, 0, 0]); // undo shows on what is attached now
    editor.attach({ pose, invalidate: () => {} });
    expect(editor.history.canUndo || editor.history.canRedo).toBe(false);
  });

  it('waits for a slow undo: a second undo is refused with a note; the note names the outcome', async () => {
    const { editor, notes } = editorOn([0, 0, 0]);
    const slow = slowEdit('edit cage', []);
    editor.record(slow.edit);
    expect(editor.undo()).toBe(true);
    expect(editor.undo()).toBe(false);
    expect(notes.at(-1)).toMatch(/Wait for the undo or redo in progress/);
    slow.settle(false);
    await editor.history.pending;
    await Promise.resolve();
    expect(notes.at(-1)).toBe('Undo of edit cage did not finish (cancelled or failed); nothing changed.');
    editor.undo();
    slow.settle(true);
    await editor.history.pending;
    await Promise.resolve();
    expect(notes.at(-1)).toBe('Undid edit cage.');
  });
});
