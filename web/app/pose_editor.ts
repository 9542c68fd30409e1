// Edits of the cage pose and their history: drags (recorded by the interaction), stretch
// sliders, reset, undo and redo. The one place that shows a whole pose (cage, mesh, sliders),
// whether it comes from undo, a link or a saved session. Other undoable edits (e.g. animation
// keys, the step "edit cage") go into the same history with record(). Edit cage mode edits with
// a nested history over the posing one (beginNested / endNested), and a scene bound by a step of
// the history keeps it (keepHistoryOnAttach); any other new scene starts an empty one.
import { samePose, type CagePose, type PoseSnapshot, type Stretch } from './cage_pose';
import { EditHistory, type Edit } from './edit_history';

/** What the editor edits: a pose and a way to say it changed (the Deformer is one). */
export interface PoseTarget {
  readonly pose: CagePose;
  /** Everything may have changed: recompute from pose and stretch on the next frame. */
  invalidate(): void;
  /** Only the stretch changed, and a slider still moves it (a frame that may be cheaper; the release invalidates). */
  previewStretch?(): void;
}

export interface PoseEditorEvents {
  /** A whole pose was shown (undo, redo, reset, a link...): the sliders show its stretch. */
  shown(stretch: Stretch): void;
  /** The pose changed; draw a frame. */
  changed(): void;
  note(text: string): void;
  /**
   * A pose edit was just made (drag, stretch, reset). Returns the linked change it caused, already
   * applied (e.g. the key under the playhead updated), so that one undo reverts both; or null.
   */
  poseEdited?(before: PoseSnapshot, after: PoseSnapshot): Edit | null;
}

export class PoseEditor {
  private edits = new EditHistory();
  /** The history set aside while a nested one (edit cage mode's) is in use, or null. */
  private outer: EditHistory | null = null;
  /** Set when the scene about to be attached is one a step of this history binds: its history stays. */
  private keepOnAttach = false;
  private target: PoseTarget | null = null;
  /** The pose before a stretch slider started moving; recorded when it is released. */
  private stretchBefore: PoseSnapshot | null = null;
  /** Set while a pointer gesture edits the pose: undo, redo and reset wait for it to end. */
  gestureActive = false;

  constructor(private readonly events: PoseEditorEvents) {}

  /** The history in use (edit cage mode's own while the mode is on). */
  get history(): EditHistory {
    return this.edits;
  }

  /**
   * A new scene is edited (or none): its history starts empty, unless keepHistoryOnAttach was
   * called (a scene bound by leaving edit cage mode, or by undoing or redoing that step).
   */
  attach(target: PoseTarget | null): void {
    this.target = target;
    if (this.keepOnAttach) this.keepOnAttach = false;
    else {
      this.edits = this.outer ?? this.edits;
      this.edits.clear();
      this.outer = null;
    }
    this.stretchBefore = null;
    this.gestureActive = false;
  }

  /** The next attach keeps the history: the scene it shows is the one a step of it binds. */
  keepHistoryOnAttach(): void {
    this.keepOnAttach = true;
  }

  /**
   * Edit cage mode begins: `target` is edited with a history of its own; the one in use is set
   * aside, unchanged, until endNested.
   */
  beginNested(target: PoseTarget): void {
    this.commitStretch();
    if (!this.outer) this.outer = this.edits;
    this.edits = new EditHistory();
    this.target = target;
  }

  /** Edit cage mode ends: the history set aside is in use again (its steps as they were). */
  endNested(): void {
    this.commitStretch();
    if (this.outer) this.edits = this.outer;
    this.outer = null;
  }

  /**
   * Edits another target but keeps the history: edit cage mode swaps the cage it edits on a
   * topology edit, and that edit's undo swaps it back before older edits are undone.
   */
  retarget(target: PoseTarget): void {
    this.commitStretch();
    this.target = target;
  }

  /** Shows a whole pose: cage, mesh and sliders. */
  show(snapshot: PoseSnapshot): void {
    const target = this.target;
    if (!target) return;
    target.pose.restore(snapshot);
    target.invalidate();
    this.events.shown(target.pose.stretch);
    this.events.changed();
  }

  /** Records an edit that moved the pose from `before` to where it is; false when nothing changed. */
  recordPose(label: string, before: PoseSnapshot, after: PoseSnapshot = this.target!.pose.snapshot()): boolean {
    if (samePose(before, after)) return false;
    const from = copy(before), to = copy(after);
    const linked = this.events.poseEdited?.(from, to) ?? null;
    this.edits.record({
      label: linked ? `${label} (${linked.label})` : label,
      undo: () => { linked?.undo(); this.show(from); },
      redo: () => { linked?.redo(); this.show(to); },
    });
    return true;
  }

  /** Records another kind of edit, already made, in the same history. */
  record(edit: Edit): void {
    this.commitStretch();
    this.edits.record(edit);
  }

  /** A stretch slider moved; the edit is recorded once the slider is released (`final`). */
  stretchChanged(axis: 0 | 1 | 2, value: number, final: boolean): void {
    const target = this.target;
    if (!target || !(value > 0)) return;
    this.stretchBefore ??= target.pose.snapshot();
    target.pose.stretch[axis] = value;
    if (!final && target.previewStretch) target.previewStretch();
    else target.invalidate();
    this.events.changed();
    if (final && this.commitStretch('stretch ' + 'xyz'[axis])) this.events.note(`Stretch ${'xyz'[axis]} ×${value} (Ctrl+Z to undo).`);
  }

  /** Reset pose, as an undoable edit. */
  reset(): void {
    const target = this.target;
    if (!target || this.gestureActive) return;
    this.commitStretch();
    const before = target.pose.snapshot();
    this.show({ pose: target.pose.rest, stretch: [1, 1, 1] });
    if (this.recordPose('reset', before)) this.events.note('Pose reset (Ctrl+Z to undo).');
  }

  undo(): boolean {
    if (!this.target || this.gestureActive || this.waiting()) return false;
    this.commitStretch();
    const edit = this.edits.undo();
    if (edit) this.noteStep('Undid ', 'Undo', edit);
    else this.events.note(this.outer ? 'Nothing to undo in edit cage mode; the steps before it can be undone once you leave it (Tab).' : 'Nothing to undo.');
    return edit !== null;
  }

  redo(): boolean {
    if (!this.target || this.gestureActive || this.waiting()) return false;
    const edit = this.edits.redo();
    if (edit) this.noteStep('Redid ', 'Redo', edit);
    else this.events.note('Nothing to redo.');
    return edit !== null;
  }

  /** True (with a note) while an undo or redo that binds a cage is still running. */
  private waiting(): boolean {
    if (this.edits.pending) this.events.note('Wait for the undo or redo in progress to finish (Esc cancels it).');
    return this.edits.pending !== null;
  }

  /** Says what an undo or redo did, once it has (a step that binds a cage says so when it ends). */
  private noteStep(done: string, what: string, edit: Edit): void {
    const pending = this.edits.pending;
    if (!pending) return this.events.note(done + edit.label + '.');
    void pending.then((ok) => this.events.note(ok ? done + edit.label + '.' : `${what} of ${edit.label} did not finish (cancelled or failed); nothing changed.`));
  }

  /** Records the stretch made since the slider started moving; false when there was none. */
  private commitStretch(label = 'stretch'): boolean {
    const before = this.stretchBefore;
    this.stretchBefore = null;
    return before !== null && this.target !== null && this.recordPose(label, before);
  }
}

function copy(s: PoseSnapshot): PoseSnapshot {
  return { pose: s.pose.slice(), stretch: [...s.stretch] };
}
