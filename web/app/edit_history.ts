// Undo/redo. An edit knows how to undo and redo itself, so the history holds any kind of edit
// (cage poses today; later others, e.g. animation keys) in one order. Edits store exact states
// (no replay of gestures, no accumulated rounding).
export interface Edit {
  readonly label: string;
  undo(): void;
  redo(): void;
}

export class EditHistory {
  private readonly done: Edit[] = [];
  private readonly undone: Edit[] = [];

  /** @param limit  oldest edits are forgotten beyond this many */
  constructor(readonly limit = 200) {}

  /** Records an edit that was just made; clears what could be redone. */
  record(edit: Edit): void {
    this.done.push(edit);
    if (this.done.length > this.limit) this.done.shift();
    this.undone.length = 0;
  }

  /** Undoes the newest edit and returns it, or null when there is none. */
  undo(): Edit | null {
    const edit = this.done.pop();
    if (!edit) return null;
    edit.undo();
    this.undone.push(edit);
    return edit;
  }

  /** Redoes the newest undone edit and returns it, or null when there is none. */
  redo(): Edit | null {
    const edit = this.undone.pop();
    if (!edit) return null;
    edit.redo();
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
