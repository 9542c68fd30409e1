import { describe, expect, it } from 'vitest';
import { ModeKeys, isTextEntry, shortcutOf } from '../../web/app/interaction/keyboard_modes';
import { cursorFor } from '../../web/app/interaction/cursor';

describe('ModeKeys', () => {
  it('is in joint mode while J is held and in group mode while S is held, the latest key winning', () => {
    const keys = new ModeKeys();
    expect(keys.mode).toBe('none');
    expect(keys.keyDown({ key: 'j' })).toBe(true);
    expect(keys.mode).toBe('joint');
    keys.keyDown({ key: 'S', shiftKey: true });
    expect(keys.mode).toBe('group');
    keys.keyUp({ key: 's' });
    expect(keys.mode).toBe('joint');
    keys.keyDown({ key: 'j', repeat: true });
    keys.keyUp({ key: 'j' });
    expect(keys.mode).toBe('none');
  });

  it('ignores J and S with Ctrl, Cmd or Alt, and other keys', () => {
    const keys = new ModeKeys();
    expect(keys.keyDown({ key: 'j', ctrlKey: true })).toBe(false);
    expect(keys.keyDown({ key: 's', metaKey: true })).toBe(false);
    expect(keys.keyDown({ key: 'k' })).toBe(false);
    expect(keys.mode).toBe('none');
  });

  it('forgets held keys on blur; a latched mode applies when no key is held', () => {
    const keys = new ModeKeys();
    keys.keyDown({ key: 'j' });
    keys.releaseAll();
    expect(keys.mode).toBe('none');
    keys.toggleLatch('group');
    expect(keys.mode).toBe('group');
    keys.keyDown({ key: 'j' });
    expect(keys.mode).toBe('joint');
    keys.keyUp({ key: 'j' });
    keys.toggleLatch('group');
    expect(keys.mode).toBe('none');
  });
});

describe('shortcutOf', () => {
  it('maps undo, redo, escape and help', () => {
    expect(shortcutOf({ key: 'z', ctrlKey: true })).toBe('undo');
    expect(shortcutOf({ key: 'z', metaKey: true })).toBe('undo');
    expect(shortcutOf({ key: 'Z', ctrlKey: true, shiftKey: true })).toBe('redo');
    expect(shortcutOf({ key: 'y', ctrlKey: true })).toBe('redo');
    expect(shortcutOf({ key: 'Escape' })).toBe('escape');
    expect(shortcutOf({ key: '?', shiftKey: true })).toBe('help');
    expect(shortcutOf({ key: 'z' })).toBeNull();
    expect(shortcutOf({ key: 'z', ctrlKey: true, altKey: true })).toBeNull();
  });
});

describe('isTextEntry and cursorFor', () => {
  it('treats form fields as text entry', () => {
    expect(isTextEntry({ tagName: 'INPUT' } as unknown as EventTarget)).toBe(true);
    expect(isTextEntry({ tagName: 'CANVAS', isContentEditable: false } as unknown as EventTarget)).toBe(false);
    expect(isTextEntry(null)).toBe(false);
  });

  it('shows the mode: crosshair for joints, grab for groups and vertices, grabbing while dragging', () => {
    const base = { mode: 'none' as const, dragging: false, boxSelecting: false, overVertex: false };
    expect(cursorFor(base)).toBe('');
    expect(cursorFor({ ...base, mode: 'joint' })).toBe('crosshair');
    expect(cursorFor({ ...base, mode: 'group' })).toBe('grab');
    expect(cursorFor({ ...base, overVertex: true })).toBe('grab');
    expect(cursorFor({ ...base, mode: 'group', dragging: true })).toBe('grabbing');
  });
});
