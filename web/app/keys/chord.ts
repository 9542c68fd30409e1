// Key chords as the keymap writes them ('Ctrl+Shift+Z', 'Esc', 'Space', '?') and as a key event
// presses them, both reduced to one canonical string so that a row matches an event by string
// equality. Pure: works on plain key descriptions, so it is tested without a browser.
//
//   canonical := ['ctrl+'] ['alt+'] ['shift+'] key
//   key       := a letter or other printed character, lower case ('z', '?', '1')
//              | a named key, lower case ('escape', 'space', 'delete', 'tab', 'enter', 'arrowleft')
//
// 'Ctrl' in a chord means Ctrl or Cmd (macOS), as browsers' own shortcuts do. Shift is part of a
// letter's chord (Shift+X is not X); a printed symbol already says whether Shift was down ('?' is
// Shift+/ on most layouts), so for a symbol the event's Shift is dropped.

/** The parts of a KeyboardEvent the keymap reads. */
export interface KeyInput {
  key: string;
  ctrlKey?: boolean;
  metaKey?: boolean;
  altKey?: boolean;
  shiftKey?: boolean;
  repeat?: boolean;
}

/** Names a chord may use for a key, mapped to the canonical key. */
const KEY_NAMES: Readonly<Record<string, string>> = {
  esc: 'escape',
  escape: 'escape',
  space: 'space',
  del: 'delete',
  delete: 'delete',
  backspace: 'backspace',
  enter: 'enter',
  return: 'enter',
  tab: 'tab',
  plus: '+',
  left: 'arrowleft',
  right: 'arrowright',
  up: 'arrowup',
  down: 'arrowdown',
};

/** How each canonical named key is written for people (help overlay, README). */
const KEY_LABELS: Readonly<Record<string, string>> = {
  escape: 'Esc',
  space: 'Space',
  delete: 'Delete',
  backspace: 'Backspace',
  enter: 'Enter',
  tab: 'Tab',
  arrowleft: '←',
  arrowright: '→',
  arrowup: '↑',
  arrowdown: '↓',
};

const MODIFIERS = ['ctrl', 'alt', 'shift'] as const;

function isLetter(key: string): boolean {
  return key.length === 1 && key.toLowerCase() !== key.toUpperCase();
}

/** A single printed character that is not a letter: Shift is already in the character. */
function isSymbol(key: string): boolean {
  return key.length === 1 && !isLetter(key);
}

function canonical(ctrl: boolean, alt: boolean, shift: boolean, key: string): string {
  return (ctrl ? 'ctrl+' : '') + (alt ? 'alt+' : '') + (shift && !isSymbol(key) ? 'shift+' : '') + key;
}

/** The canonical form of a chord as the keymap writes it; throws on a chord it cannot read. */
export function parseChord(chord: string): string {
  // 'Ctrl++' is not used: the plus key is written 'Plus'.
  const parts = chord.split('+').map((p) => p.trim());
  const keyPart = parts.pop();
  if (!keyPart) throw new Error(`Key chord "${chord}" names no key.`);
  const mods = new Set<string>();
  for (const p of parts) {
    const m = p.toLowerCase() === 'cmd' ? 'ctrl' : p.toLowerCase();
    if (!(MODIFIERS as readonly string[]).includes(m)) throw new Error(`Key chord "${chord}": unknown modifier "${p}".`);
    mods.add(m);
  }
  const lower = keyPart.toLowerCase();
  const key = keyPart.length === 1 ? lower : KEY_NAMES[lower];
  if (!key) throw new Error(`Key chord "${chord}": unknown key "${keyPart}".`);
  return canonical(mods.has('ctrl'), mods.has('alt'), mods.has('shift'), key);
}

/** The canonical key of an event's `key` ('Escape' → 'escape', ' ' → 'space', 'Z' → 'z'). */
export function eventKey(key: string): string {
  if (key === ' ' || key === 'Spacebar') return 'space';
  if (key === 'Esc') return 'escape';
  if (key === 'Del') return 'delete';
  return key.toLowerCase();
}

/** The canonical chord an event presses (Cmd counts as Ctrl). */
export function chordOf(e: KeyInput): string {
  return canonical(!!(e.ctrlKey || e.metaKey), !!e.altKey, !!e.shiftKey, eventKey(e.key));
}

/** The same chord without Shift: what a hold row matches (J and Shift+J both hold J). */
export function withoutShift(chord: string): string {
  return chord.replace('shift+', '');
}

/** A canonical chord written for people: 'ctrl+shift+z' → 'Ctrl+Shift+Z'. */
export function chordLabel(chord: string): string {
  const parts = chord.split('+');
  // A trailing '+' key splits into two empty parts.
  const key = chord.endsWith('+') ? '+' : (parts.pop() as string);
  const mods = parts.filter((p) => p !== '').map((m) => m[0].toUpperCase() + m.slice(1));
  const label = KEY_LABELS[key] ?? (key.length === 1 ? key.toUpperCase() : key[0].toUpperCase() + key.slice(1));
  return [...mods, label].join('+');
}
