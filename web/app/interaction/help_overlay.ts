// The help overlay (key ?, or the ? button) listing the gestures, and the small toolbar that
// also makes the modes reachable without a keyboard (touch, pen).

export const GESTURES: readonly [string, string][] = [
  ['Drag empty space', 'orbit the camera (right-drag: pan, wheel / pinch: zoom)'],
  ['Drag a cage vertex', 'move it in the view plane; if it is selected, move the whole selection'],
  ['Hold J + click', 'make the nearest cage vertex the joint (blue); J + click it again to clear'],
  ['Hold S + click', 'select the group around the click (green): cage vertices connected to it and closer to it than the joint'],
  ['Hold S + drag', 'select the group and turn it about the joint in the view plane, scaling it by the drag length'],
  ['Shift + drag', 'add the cage vertices inside the rectangle to the selection'],
  ['Shift + click', 'add or remove one cage vertex'],
  ['Esc', 'clear the joint and the selection; cancel a drag'],
  ['Ctrl+Z · Ctrl+Shift+Z / Ctrl+Y', 'undo · redo every cage edit (drags, stretches, reset) and key edit'],
  ['K', 'store the pose as a key at the playhead (an edit while the playhead is on a key updates it)'],
  ['Space', 'play / pause the animation'],
  ['Timeline', 'drag to scrub; click a key marker to jump to it, drag it to move the key; Delete removes the selected key'],
  ['?', 'show or hide this help'],
];

export class HelpOverlay {
  readonly element: HTMLElement;

  constructor(parent: HTMLElement) {
    this.element = document.createElement('div');
    this.element.id = 'help-overlay';
    this.element.setAttribute('role', 'dialog');
    this.element.setAttribute('aria-label', 'Gestures');
    this.element.hidden = true;
    const title = document.createElement('h2');
    title.textContent = 'Gestures';
    const list = document.createElement('dl');
    for (const [gesture, effect] of GESTURES) {
      const dt = document.createElement('dt');
      dt.textContent = gesture;
      const dd = document.createElement('dd');
      dd.textContent = effect;
      list.append(dt, dd);
    }
    const note = document.createElement('p');
    note.textContent = 'On touch screens, use the J and S buttons to switch the mode on or off.';
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'close';
    close.ariaLabel = 'Close help';
    close.textContent = '×';
    close.onclick = () => this.hide();
    this.element.append(close, title, list, note);
    parent.appendChild(this.element);
  }

  get shown(): boolean {
    return !this.element.hidden;
  }

  toggle(): void {
    this.element.hidden = !this.element.hidden;
  }

  hide(): void {
    this.element.hidden = true;
  }

  dispose(): void {
    this.element.remove();
  }
}

export interface ToolbarActions {
  toggleMode(mode: 'joint' | 'group'): void;
  undo(): void;
  redo(): void;
  help(): void;
}

/** Buttons: J and S mode toggles (for touch), undo, redo, help. */
export class HandleToolbar {
  readonly element: HTMLElement;
  private readonly modeButtons: Record<'joint' | 'group', HTMLButtonElement>;

  constructor(parent: HTMLElement, actions: ToolbarActions) {
    this.element = document.createElement('div');
    this.element.id = 'handle-toolbar';
    const button = (label: string, title: string, onClick: () => void) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      b.title = title;
      b.ariaLabel = title;
      // Keep keyboard focus where it was, so held keys and shortcuts keep working.
      b.addEventListener('pointerdown', (e) => e.preventDefault());
      b.addEventListener('click', onClick);
      this.element.appendChild(b);
      return b;
    };
    this.modeButtons = {
      joint: button('J', 'Joint mode (hold J)', () => actions.toggleMode('joint')),
      group: button('S', 'Group mode (hold S)', () => actions.toggleMode('group')),
    };
    button('↶', 'Undo (Ctrl+Z)', () => actions.undo());
    button('↷', 'Redo (Ctrl+Shift+Z)', () => actions.redo());
    button('?', 'Help (?)', () => actions.help()).id = 'help-button';
    parent.appendChild(this.element);
  }

  /** Shows which mode is active (held key or latched button). */
  showMode(mode: 'none' | 'joint' | 'group'): void {
    this.modeButtons.joint.setAttribute('aria-pressed', String(mode === 'joint'));
    this.modeButtons.group.setAttribute('aria-pressed', String(mode === 'group'));
  }

  dispose(): void {
    this.element.remove();
  }
}
