import { describe, expect, it } from 'vitest';
import { timelineShortcutOf } from '../../web/app/animation/timeline_keys';

describe('timeline shortcuts', () => {
  it('Space plays / pauses, K adds a key, Delete and Backspace remove the selected key', () => {
    expect(timelineShortcutOf({ key: ' ' })).toBe('togglePlay');
    expect(timelineShortcutOf({ key: 'k' })).toBe('addKey');
    expect(timelineShortcutOf({ key: 'K' })).toBe('addKey');
    expect(timelineShortcutOf({ key: 'Delete' })).toBe('removeKey');
    expect(timelineShortcutOf({ key: 'Backspace' })).toBe('removeKey');
  });

  it('ignores held-down repeats of Space and K, chords with Ctrl/Cmd/Alt, and other keys', () => {
    expect(timelineShortcutOf({ key: ' ', repeat: true })).toBeNull();
    expect(timelineShortcutOf({ key: 'k', repeat: true })).toBeNull();
    expect(timelineShortcutOf({ key: 'k', ctrlKey: true })).toBeNull();
    expect(timelineShortcutOf({ key: 'Delete', metaKey: true })).toBeNull();
    expect(timelineShortcutOf({ key: 's' })).toBeNull();
    expect(timelineShortcutOf({ key: 'j' })).toBeNull();
  });
});
