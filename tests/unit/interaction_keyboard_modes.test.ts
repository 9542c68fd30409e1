import { describe, expect, it } from 'vitest';
import { ModeKeys } from '../../web/app/interaction/keyboard_modes';
import { cursorFor } from '../../web/app/interaction/cursor';

describe('ModeKeys', () => {
  it('is in joint mode while J is held and in group mode while S is held, the latest key winning', () => {
    const keys = new ModeKeys();
    expect(keys.mode).toBe('none');
    keys.press('joint');
    expect(keys.mode).toBe('joint');
    keys.press('group');
    expect(keys.mode).toBe('group');
    keys.release('group');
    expect(keys.mode).toBe('joint');
    keys.press('joint'); // pressed again while held: still one hold
    keys.release('joint');
    expect(keys.mode).toBe('none');
  });

  it('forgets held keys on blur; a latched mode applies when no key is held', () => {
    const keys = new ModeKeys();
    keys.press('joint');
    keys.releaseAll();
    expect(keys.mode).toBe('none');
    keys.toggleLatch('group');
    expect(keys.mode).toBe('group');
    keys.press('joint');
    expect(keys.mode).toBe('joint');
    keys.release('joint');
    expect(keys.mode).toBe('group');
    keys.toggleLatch('group');
    expect(keys.mode).toBe('none');
  });
});

describe('cursorFor', () => {
  it('shows the mode: crosshair for joints, grab for groups and vertices, grabbing while dragging', () => {
    const base = { mode: 'none' as const, dragging: false, boxSelecting: false, overVertex: false };
    expect(cursorFor(base)).toBe('');
    expect(cursorFor({ ...base, mode: 'joint' })).toBe('crosshair');
    expect(cursorFor({ ...base, mode: 'group' })).toBe('grab');
    expect(cursorFor({ ...base, overVertex: true })).toBe('grab');
    expect(cursorFor({ ...base, mode: 'group', dragging: true })).toBe('grabbing');
  });
});
