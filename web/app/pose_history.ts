// Undo/redo of cage edits. Every edit (drag, stretch, reset) is stored as the pose snapshot
// before and after it, so undo and redo restore exact positions (no replay of gestures, no
// accumulated rounding). Edits that change nothing are not recorded.
import { samePose, type PoseSnapshot } from './cage_pose';

export interface PoseEdit {
  label: string;
  before: PoseSnapshot;
  after: PoseSnapshot;
}

export class PoseHistory {
  private readonly done: PoseEdit[] = [];
  private readonly undone: PoseEdit[] = [];

  /** @param limit  oldest edits are forgotten beyond this many */
  constructor(readonly limit = 200) {}

  /** Records an edit; clears what could be redone. Returns false when nothing changed. */
  record(label: string, before: PoseSnapshot, after: PoseSnapshot): boolean {
    if (samePose(before, after)) return false;
    this.done.push({ label, before: copy(before), after: copy(after) });
    if (this.done.length > this.limit) this.done.shift();
    this.undone.length = 0;
    return true;
  }

  /** The edit to revert (restore its `before`), or null when there is none. */
  undo(): PoseEdit | null {
    const edit = this.done.pop();
    if (!edit) return null;
    this.undone.push(edit);
    return edit;
  }

  /** The edit to reapply (restore its `after`), or null when there is none. */
  redo(): PoseEdit | null {
    const edit = this.undone.pop();
    if (!edit) return null;
    this.done.push(edit);
    return edit;
  }

  get canUndo(): boolean {
    return this.done.length > 0;
  }

  get canRedo(): boolean {
    return this.undone.length > 0;
  }

  clear(): void {
    this.done.length = 0;
    this.undone.length = 0;
  }
}

/**
 * Collects one continuous edit (e.g. a slider being dragged) into one history entry: begin()
 * takes the snapshot the first time, commit() records it against the current state.
 */
export class PendingEdit {
  private before: PoseSnapshot | null = null;

  constructor(
    private readonly history: PoseHistory,
    private readonly current: () => PoseSnapshot,
  ) {}

  begin(): void {
    if (!this.before) this.before = this.current();
  }

  get active(): boolean {
    return this.before !== null;
  }

  commit(label: string): boolean {
    if (!this.before) return false;
    const before = this.before;
    this.before = null;
    return this.history.record(label, before, this.current());
  }

  cancel(): void {
    this.before = null;
  }
}

function copy(s: PoseSnapshot): PoseSnapshot {
  return { pose: s.pose.slice(), stretch: [...s.stretch] };
}
