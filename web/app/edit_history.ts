// Undo/redo. An edit knows how to undo and redo itself, so the history holds any kind of edit
// (cage poses, animation keys, an edit cage mode session that binds another cage) in one order.
// Edits store exact states (no replay of gestures, no accumulated rounding).
//
// An edit whose undo or redo takes time (binding a cage in the workers) returns a promise: the
// history is `pending` until it settles, and moves the edit only once it resolved true; resolved
// false (cancelled, failed) it stays where it was, since nothing changed.
export interface Edit {
  readonly label: string;
  /** Undoes the edit; a promise resolves true once done, false when nothing changed (cancelled). */
  undo(): void | Promise<boolean>;
  redo(): void | Promise<boolean>;
}

export class EditHistory {
  private readonly done: Edit[] = [];
  private readonly undone: Edit[] = [];
  private inFlight: Promise<boolean> | null = null;
  private recordedMeanwhile = false;

  /** @param limit  oldest edits are forgotten beyond this many */
  constructor(readonly limit = 200) {}

  /** Records an edit that was just made; clears what could be redone. */
  record(edit: Edit): void {
    this.done.push(edit);
    if (this.done.length > this.limit && !this.inFlight) this.done.shift();
    if (this.inFlight) this.recordedMeanwhile = true; // redo is cleared once the step has settled
    else this.undone.length = 0;
  }

  /** Undoes the newest edit and returns it, or null when there is none or one is pending. */
  undo(): Edit | null {
    return this.step(this.done, this.undone, 'undo');
  }

  /** Redoes the newest undone edit and returns it, or null when there is none or one is pending. */
  redo(): Edit | null {
    return this.step(this.undone, this.done, 'redo');
  }

  /** The undo or redo in flight (resolves whether it was done), or null. */
  get pending(): Promise<boolean> | null {
    return this.inFlight;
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

  private step(from: Edit[], to: Edit[], how: 'undo' | 'redo'): Edit | null {
    const edit = from.at(-1);
    if (!edit || this.inFlight) return null;
    const result = edit[how]();
    if (!(result instanceof Promise)) {
      to.push(from.pop()!);
      return edit;
    }
    const doneMark = this.done.length;
    const settled = (stepped: boolean) => {
      this.inFlight = null;
      const meanwhile = this.recordedMeanwhile;
      this.recordedMeanwhile = false;
      if (!stepped) {
        if (meanwhile) this.undone.length = 0; // edits on what is still shown: as if recorded now
        return false;
      }
      // Edits recorded meanwhile were made on what the step replaced: they go with it.
      this.done.length = Math.min(this.done.length, doneMark);
      if (from.at(-1) === edit) to.push(from.pop()!); // else the history was cleared meanwhile
      return true;
    };
    this.inFlight = result.then(settled, () => settled(false));
    return edit;
  }
}
