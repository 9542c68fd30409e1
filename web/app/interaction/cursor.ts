// The canvas cursor shows what a press would do: crosshair to pick a joint, grab for a group or
// a vertex under the pointer, grabbing while dragging, cell while box-selecting.
import type { Mode } from './keyboard_modes';

export interface CursorState {
  mode: Mode;
  dragging: boolean;
  boxSelecting: boolean;
  /** A cage vertex marker is under the pointer (a plain press would drag it). */
  overVertex: boolean;
}

export function cursorFor(s: CursorState): string {
  if (s.dragging) return 'grabbing';
  if (s.boxSelecting) return 'crosshair';
  if (s.mode === 'joint') return 'crosshair';
  if (s.mode === 'group') return 'grab';
  if (s.overVertex) return 'grab';
  return '';
}

/** Sets the cursor only when it changes (style writes are not free during a drag). */
export class CursorControl {
  private current = '';

  constructor(private readonly element: HTMLElement) {}

  show(s: CursorState): void {
    const next = cursorFor(s);
    if (next === this.current) return;
    this.current = next;
    this.element.style.cursor = next;
  }
}
