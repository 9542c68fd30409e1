// The animation's keyboard shortcuts. Pure: works on plain key descriptions, so it is tested
// without a browser.
//   Space             play / pause
//   K                 add (or update) the key at the playhead
//   Delete, Backspace remove the selected key
import type { KeyInput } from '../interaction/keyboard_modes';

export type TimelineShortcut = 'togglePlay' | 'addKey' | 'removeKey';

export function timelineShortcutOf(e: KeyInput): TimelineShortcut | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  if (e.key === ' ' || e.key === 'Spacebar') return e.repeat ? null : 'togglePlay';
  if (e.key.toLowerCase() === 'k' && !e.shiftKey) return e.repeat ? null : 'addKey';
  if (e.key === 'Delete' || e.key === 'Backspace') return 'removeKey';
  return null;
}
