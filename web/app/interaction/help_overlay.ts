// The help overlay (key ?, or the ? button) listing the gestures from the keymap, and the small
// toolbar that also makes the modes reachable without a keyboard (touch, pen).
import { gestureGroups } from '../keys/gesture_table';
import type { HeldMode } from '../keys/keymap';
import type { Mode } from './keyboard_modes';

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
    const lists: HTMLElement[] = [];
    for (const { group, entries } of gestureGroups()) {
      const heading = document.createElement('h3');
      heading.textContent = group;
      const list = document.createElement('dl');
      for (const { label, description } of entries) {
        const dt = document.createElement('dt');
        dt.textContent = label;
        const dd = document.createElement('dd');
        dd.textContent = description;
        list.append(dt, dd);
      }
      lists.push(heading, list);
    }
    const note = document.createElement('p');
    note.textContent = 'On touch screens, use the J and S buttons to switch the mode on or off.';
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'close';
    close.ariaLabel = 'Close help';
    close.textContent = '×';
    close.onclick = () => this.hide();
    this.element.append(close, title, ...lists, note);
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
  toggleMode(mode: HeldMode): void;
  undo(): void;
  redo(): void;
  help(): void;
}

/** Buttons: J and S mode toggles (for touch), undo, redo, help. */
export class HandleToolbar {
  readonly element: HTMLElement;
  private readonly modeButtons: Record<HeldMode, HTMLButtonElement>;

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
  showMode(mode: Mode): void {
    this.modeButtons.joint.setAttribute('aria-pressed', String(mode === 'joint'));
    this.modeButtons.group.setAttribute('aria-pressed', String(mode === 'group'));
  }

  dispose(): void {
    this.element.remove();
  }
}
