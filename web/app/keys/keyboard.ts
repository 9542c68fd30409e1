// The page's one keyboard listener: every keydown and keyup of the window goes through here and
// is dispatched from the keymap (keymap.ts, key_table.ts) to the handlers in key_bindings.ts.
// One rule for keys that belong elsewhere: a key typed into a form field or pressed in a modal
// dialog is left alone, and so are Space, Enter and Tab on a focused button (they press it, or
// move the focus on). A row marked `overControls` (Tab: edit cage mode, as in Blender) is taken
// over every control but a text field: on a focused button, checkbox or list it is the row's,
// while typing in a text or number field it stays the field's (Tab moves to the next field).
// Key-ups are always seen, so a held key is released even if its key-down was typed in a field.
import type { KeyAction, KeyCondition, HeldMode, KeyRow } from './keymap';
import { KeyTable, heldKeyOf } from './key_table';
import type { KeyInput } from './chord';

/** Where held modes go: the handle interaction's mode (interaction/keyboard_modes.ts). */
export interface HeldModes {
  press(mode: HeldMode): void;
  release(mode: HeldMode): void;
  /** Every held key is released (the window lost focus: their key-ups will never come). */
  releaseAll(): void;
}

/** One handler per action and one test per condition: the compiler checks none is missing. */
export interface KeyBindings {
  readonly actions: Readonly<Record<KeyAction, (e: KeyInput) => void>>;
  readonly conditions: Readonly<Record<KeyCondition, () => boolean>>;
  readonly holds: HeldModes;
}

export class Keyboard {
  private readonly table: KeyTable;
  /** The keys holding a mode now (canonical key → mode). */
  private readonly held = new Map<string, HeldMode>();
  private readonly holds: (condition: KeyCondition) => boolean;

  constructor(
    rows: readonly KeyRow[],
    private readonly bindings: KeyBindings,
    private readonly target: Window = window,
  ) {
    this.table = new KeyTable(rows);
    this.holds = (condition) => bindings.conditions[condition]();
    // Capture phase: lil-gui stops key events inside its controllers (after a click on a panel
    // button, Ctrl+Z would otherwise never arrive); text fields are still left alone.
    target.addEventListener('keydown', this.onKeyDown, { capture: true });
    target.addEventListener('keyup', this.onKeyUp, { capture: true });
    target.addEventListener('blur', this.onBlur);
  }

  private readonly onKeyDown = (e: KeyboardEvent) => {
    const row = this.table.match(e, this.holds);
    if (!row || belongsElsewhere(e, row.kind === 'press' && row.overControls === true)) return;
    e.preventDefault();
    if (row.kind === 'hold') {
      const key = heldKeyOf(e);
      if (this.held.has(key)) return; // auto-repeat of a held key
      this.held.set(key, row.mode);
      this.bindings.holds.press(row.mode);
    } else if (!e.repeat || row.repeat) {
      this.bindings.actions[row.action](e);
    }
  };

  private readonly onKeyUp = (e: KeyboardEvent) => {
    const key = heldKeyOf(e);
    const mode = this.held.get(key);
    if (mode === undefined) return;
    this.held.delete(key);
    this.bindings.holds.release(mode);
  };

  private readonly onBlur = () => {
    this.held.clear();
    this.bindings.holds.releaseAll();
  };

  dispose(): void {
    this.target.removeEventListener('keydown', this.onKeyDown, { capture: true });
    this.target.removeEventListener('keyup', this.onKeyUp, { capture: true });
    this.target.removeEventListener('blur', this.onBlur);
  }
}

/**
 * Keys typed into form fields (the panel's number boxes, selects, checkboxes) or pressed in a
 * modal dialog (the file-role question) are theirs; Space and Enter are a focused button's, and
 * so is Tab (it moves the focus on from a button, as keyboard users expect). For a row taken
 * `overControls`, only a field that takes typing (and a dialog) keeps the key.
 */
export function belongsElsewhere(e: { readonly target: EventTarget | null; readonly key: string }, overControls = false): boolean {
  if (inDialog(e.target)) return true;
  if (overControls) return isTyping(e.target);
  return isTextEntry(e.target) || ((e.key === ' ' || e.key === 'Enter' || e.key === 'Tab') && isButton(e.target));
}

/** Input types that do not take typed text (the panel's checkboxes, colour wells, sliders, buttons). */
const UNTYPED_INPUTS = new Set(['checkbox', 'radio', 'range', 'color', 'button', 'submit', 'reset', 'file', 'image']);

/** A field that text is typed into: a text-like input (text, number, search…), a textarea, contenteditable. */
export function isTyping(target: EventTarget | null): boolean {
  const element = target as HTMLElement | null;
  if (!element || typeof element.tagName !== 'string') return false;
  const tag = element.tagName.toLowerCase();
  if (tag === 'input') return !UNTYPED_INPUTS.has(String((element as HTMLInputElement).type ?? 'text').toLowerCase());
  return tag === 'textarea' || element.isContentEditable === true;
}

function isButton(target: EventTarget | null): boolean {
  const element = target as HTMLElement | null;
  return typeof element?.tagName === 'string' && (element.tagName.toLowerCase() === 'button' || element.tagName.toLowerCase() === 'a');
}

export function isTextEntry(target: EventTarget | null): boolean {
  const element = target as HTMLElement | null;
  if (!element || typeof element.tagName !== 'string') return false;
  const tag = element.tagName.toLowerCase();
  return tag === 'input' || tag === 'textarea' || tag === 'select' || element.isContentEditable === true;
}

function inDialog(target: EventTarget | null): boolean {
  const element = target as Element | null;
  if (typeof element?.closest === 'function' && element.closest('dialog') !== null) return true;
  // A modal dialog whose focus went elsewhere (the body) still owns the keyboard.
  return typeof document !== 'undefined' && document.querySelector('dialog[open]') !== null;
}
