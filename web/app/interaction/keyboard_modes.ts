// Which handle mode the keyboard (or the touch toolbar) has selected, and which shortcuts a key
// press means. Pure: works on plain key descriptions, so it is tested without a browser.
//
//   hold J     joint mode: a click sets / clears the joint
//   hold S     group mode: a press selects the group, a drag rotates and scales it
//   Ctrl+Z     undo; Ctrl+Shift+Z or Ctrl+Y redo (Cmd on macOS)
//   Esc        clear the joint and the selection (and close the help)
//   ?          help

export type Mode = 'none' | 'joint' | 'group';
export type Shortcut = 'undo' | 'redo' | 'escape' | 'help';

/** The parts of a KeyboardEvent used here. */
export interface KeyInput {
  key: string;
  ctrlKey?: boolean;
  metaKey?: boolean;
  altKey?: boolean;
  shiftKey?: boolean;
  repeat?: boolean;
}

const MODE_KEYS: Record<string, Mode> = { j: 'joint', s: 'group' };

/** The shortcut a key press means, or null. */
export function shortcutOf(e: KeyInput): Shortcut | null {
  const key = e.key.toLowerCase();
  const command = !!(e.ctrlKey || e.metaKey) && !e.altKey;
  if (command && key === 'z') return e.shiftKey ? 'redo' : 'undo';
  if (command && key === 'y' && !e.shiftKey) return 'redo';
  if (e.key === 'Escape') return 'escape';
  if (e.key === '?' && !command) return 'help';
  return null;
}

export class ModeKeys {
  /** Mode keys currently held, most recent last. */
  private readonly held: Mode[] = [];
  /** A mode switched on without a keyboard (touch toolbar); held keys take precedence. */
  latched: Mode = 'none';

  /** @returns whether the key is a mode key (the caller then suppresses its default). */
  keyDown(e: KeyInput): boolean {
    const mode = modeKey(e);
    if (!mode) return false;
    if (!this.held.includes(mode)) this.held.push(mode);
    return true;
  }

  keyUp(e: KeyInput): boolean {
    const mode = MODE_KEYS[e.key.toLowerCase()];
    if (!mode) return false;
    const i = this.held.indexOf(mode);
    if (i >= 0) this.held.splice(i, 1);
    return true;
  }

  /** Forget held keys (the window lost focus, so their key-up will never come). */
  releaseAll(): void {
    this.held.length = 0;
  }

  /** Toggles a latched mode (touch toolbar): on if it was off, off if it was on. */
  toggleLatch(mode: Exclude<Mode, 'none'>): void {
    this.latched = this.latched === mode ? 'none' : mode;
  }

  get mode(): Mode {
    return this.held.length > 0 ? this.held[this.held.length - 1] : this.latched;
  }
}

/** The mode a key press selects: plain J or S (Shift allowed), not with Ctrl/Cmd/Alt. */
function modeKey(e: KeyInput): Mode | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  return MODE_KEYS[e.key.toLowerCase()] ?? null;
}

/** Keys typed into form fields (e.g. the panel's number boxes) are not shortcuts. */
export function isTextEntry(target: EventTarget | null): boolean {
  const element = target as HTMLElement | null;
  if (!element || typeof element.tagName !== 'string') return false;
  const tag = element.tagName.toLowerCase();
  return tag === 'input' || tag === 'textarea' || tag === 'select' || element.isContentEditable === true;
}
