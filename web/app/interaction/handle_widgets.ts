// The page elements the handle interaction adds: the help overlay, the J / S / undo / redo / help
// toolbar, the box-selection rectangle, and the canvas cursor that shows what a press would do.
import type { HeldMode } from '../keys/keymap';
import { CursorControl, type CursorState } from './cursor';
import { HandleToolbar, HelpOverlay } from './help_overlay';
import type { Mode } from './keyboard_modes';

export interface WidgetActions {
  toggleMode(mode: HeldMode): void;
  undo(): void;
  redo(): void;
}

export class HandleWidgets {
  readonly help: HelpOverlay;
  private readonly toolbar: HandleToolbar;
  private readonly box: HTMLElement;
  private readonly cursor: CursorControl;

  constructor(canvas: HTMLElement, actions: WidgetActions, parent: HTMLElement = document.body) {
    this.cursor = new CursorControl(canvas);
    this.help = new HelpOverlay(parent);
    this.toolbar = new HandleToolbar(parent, {
      toggleMode: (mode) => actions.toggleMode(mode),
      undo: () => actions.undo(),
      redo: () => actions.redo(),
      help: () => this.help.toggle(),
    });
    this.box = document.createElement('div');
    this.box.id = 'selection-box';
    this.box.hidden = true;
    parent.appendChild(this.box);
  }

  /** The box-selection rectangle between the press (x0, y0) and the pointer (x, y), CSS px. */
  showBox(x0: number, y0: number, x: number, y: number): void {
    // The rectangle's style strings are the only allocation of a box-selection move.
    const style = this.box.style;
    style.left = Math.min(x0, x) + 'px';
    style.top = Math.min(y0, y) + 'px';
    style.width = Math.abs(x - x0) + 'px';
    style.height = Math.abs(y - y0) + 'px';
    this.box.hidden = false;
  }

  hideBox(): void {
    this.box.hidden = true;
  }

  showCursor(state: CursorState): void {
    this.cursor.show(state);
  }

  /** Shows which mode is on (held key or latched button). */
  showMode(mode: Mode): void {
    this.toolbar.showMode(mode);
  }

  dispose(): void {
    this.help.dispose();
    this.toolbar.dispose();
    this.box.remove();
  }
}
