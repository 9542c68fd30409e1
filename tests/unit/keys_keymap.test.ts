// The keymap (web/app/keys): chords, which row a key event means, the table's own consistency,
// and the one keyboard listener dispatching real Event objects to its handlers.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { chordLabel, chordOf, parseChord, type KeyInput } from '../../web/app/keys/chord';
import { KeyTable } from '../../web/app/keys/key_table';
import { KEYMAP, KEY_GROUPS, type KeyAction, type KeyCondition, type KeyRow } from '../../web/app/keys/keymap';
import { Keyboard, belongsElsewhere, type KeyBindings } from '../../web/app/keys/keyboard';

const NO_CONDITION = () => false;

describe('chords', () => {
  it('a chord as written and the key event that presses it reduce to the same string (Cmd = Ctrl)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...'abcdefghijklmnopqrstuvwxyz'.split('')),
        fc.boolean(), fc.boolean(), fc.boolean(), fc.boolean(),
        (letter, ctrl, meta, alt, shift) => {
          const written = [ctrl || meta ? (meta ? 'Cmd' : 'Ctrl') : '', alt ? 'Alt' : '', shift ? 'Shift' : '', letter.toUpperCase()].filter(Boolean).join('+');
          const event: KeyInput = { key: shift ? letter.toUpperCase() : letter, ctrlKey: ctrl, metaKey: meta, altKey: alt, shiftKey: shift };
          expect(chordOf(event)).toBe(parseChord(written));
          expect(chordLabel(parseChord(written)).toLowerCase()).toBe(written.replace('Cmd', 'Ctrl').toLowerCase());
        },
      ),
    );
  });

  it('reads named keys and symbols, drops Shift from a symbol, keeps it for a letter', () => {
    expect(chordOf({ key: 'Escape' })).toBe(parseChord('Esc'));
    expect(chordOf({ key: ' ' })).toBe(parseChord('Space'));
    expect(chordOf({ key: '?', shiftKey: true })).toBe(parseChord('?'));
    expect(chordOf({ key: 'Z', shiftKey: true, ctrlKey: true })).toBe(parseChord('Ctrl+Shift+Z'));
    expect(chordOf({ key: 'z', ctrlKey: true })).not.toBe(parseChord('Ctrl+Shift+Z'));
    expect(chordLabel(parseChord('Esc'))).toBe('Esc');
    expect(() => parseChord('Hyper+Z')).toThrow(/unknown modifier "Hyper"/);
    expect(() => parseChord('Ctrl+Nope')).toThrow(/unknown key "Nope"/);
  });
});

describe('the key table', () => {
  const table = new KeyTable(KEYMAP);
  const action = (e: KeyInput, holds: (c: KeyCondition) => boolean = NO_CONDITION) => {
    const row = table.match(e, holds);
    return row?.kind === 'press' ? row.action : row?.kind === 'hold' ? 'hold:' + row.mode : null;
  };

  it('maps the seed keys: undo, redo, help, J / S held (with or without Shift), K, Space, Delete', () => {
    const scene = (c: KeyCondition) => c === 'scene';
    expect(action({ key: 'z', ctrlKey: true })).toBe('undo');
    expect(action({ key: 'z', metaKey: true })).toBe('undo');
    expect(action({ key: 'Z', ctrlKey: true, shiftKey: true })).toBe('redo');
    expect(action({ key: 'y', ctrlKey: true })).toBe('redo');
    expect(action({ key: 'z', ctrlKey: true, altKey: true })).toBeNull();
    expect(action({ key: 'z' })).toBeNull();
    expect(action({ key: '?', shiftKey: true })).toBe('toggleHelp');
    expect(action({ key: 'j' })).toBe('hold:joint');
    expect(action({ key: 'S', shiftKey: true })).toBe('hold:group');
    expect(action({ key: 'j', ctrlKey: true })).toBeNull();
    expect(action({ key: 'k' }, scene)).toBe('addKey');
    expect(action({ key: 'K', shiftKey: true }, scene)).toBeNull();
    expect(action({ key: 'k' })).toBeNull(); // no scene: no key to store
    expect(action({ key: ' ' }, scene)).toBe('togglePlay');
    expect(action({ key: 'Delete' }, (c) => c === 'keySelected')).toBe('removeKey');
    expect(action({ key: 'Backspace' }, (c) => c === 'keySelected')).toBe('removeKey');
    expect(action({ key: 'Delete' }, scene)).toBeNull();
  });

  it('Esc does one thing, the first that applies: cancel the task, else the gesture, else close help, else clear handles', () => {
    const order: [KeyCondition, KeyAction][] = [['taskRunning', 'cancelTask'], ['gesture', 'cancelGesture'], ['helpShown', 'closeHelp'], ['handles', 'clearHandles']];
    for (let bits = 0; bits < 16; bits++) {
      const on = new Set(order.filter((_, i) => bits & (1 << i)).map(([c]) => c));
      const expected = order.find(([c]) => on.has(c))?.[1] ?? null;
      expect(action({ key: 'Escape' }, (c) => on.has(c))).toBe(expected);
    }
  });

  it('every row can be reached: no earlier row takes all of its keys in every state where it applies', () => {
    const chords = (row: KeyRow) => (row.kind === 'pointer' ? [] : row.keys.map(parseChord).map((c) => (row.kind === 'hold' ? c.replace('shift+', '') : c)));
    KEYMAP.forEach((row, i) => {
      if (row.kind === 'pointer') return;
      const mine = chords(row);
      const shadowed = mine.filter((c) => KEYMAP.slice(0, i).some((earlier) => earlier.kind !== 'pointer' && chords(earlier).includes(c) && (earlier.when === undefined || earlier.when === row.when)));
      expect(shadowed, `row ${i} (${row.description})`).toEqual([]);
    });
  });

  it('every row names a known group and says what it does', () => {
    for (const row of KEYMAP) {
      expect(KEY_GROUPS).toContain(row.group);
      expect(row.description.length).toBeGreaterThan(3);
    }
  });
});

/** A keyboard on a plain EventTarget, recording what it dispatched. */
function harness(on: Partial<Record<KeyCondition, boolean>> = {}) {
  const calls: string[] = [];
  const actions = new Proxy({} as KeyBindings['actions'], { get: (_, name) => () => calls.push(String(name)) });
  const conditions = new Proxy({} as KeyBindings['conditions'], { get: (_, name) => () => !!on[name as KeyCondition] });
  const target = new EventTarget();
  const keyboard = new Keyboard(KEYMAP, {
    actions, conditions,
    holds: { press: (m) => calls.push('press:' + m), release: (m) => calls.push('release:' + m), releaseAll: () => calls.push('releaseAll') },
  }, target as unknown as Window);
  const send = (type: string, init: KeyInput) => {
    const event = Object.assign(new Event(type, { cancelable: true }), init);
    target.dispatchEvent(event);
    return event.defaultPrevented;
  };
  return { calls, send, keyboard, target };
}

describe('the keyboard listener', () => {
  it('dispatches a press to its action once, repeats only where the row allows, and keeps unknown keys default', () => {
    const h = harness({ scene: true });
    expect(h.send('keydown', { key: 'z', ctrlKey: true })).toBe(true);
    expect(h.send('keydown', { key: 'z', ctrlKey: true, repeat: true })).toBe(true);
    expect(h.send('keydown', { key: 'k' })).toBe(true);
    expect(h.send('keydown', { key: 'k', repeat: true })).toBe(true);
    expect(h.send('keydown', { key: 'x' })).toBe(false);
    expect(h.calls).toEqual(['undo', 'undo', 'addKey']);
  });

  it('holds J and S from key-down to key-up (Shift or not, auto-repeat ignored) and releases all on blur', () => {
    const h = harness();
    h.send('keydown', { key: 'j' });
    h.send('keydown', { key: 'j', repeat: true });
    h.send('keydown', { key: 'S', shiftKey: true });
    h.send('keyup', { key: 's' });
    h.send('keyup', { key: 'J', shiftKey: true });
    h.send('keyup', { key: 'j' }); // already released
    h.send('keydown', { key: 'j' });
    h.target.dispatchEvent(new Event('blur'));
    h.send('keyup', { key: 'j' }); // its hold ended with the blur
    expect(h.calls).toEqual(['press:joint', 'press:group', 'release:group', 'release:joint', 'press:joint', 'releaseAll']);
  });

  it('one Esc cancels the running task and nothing else; after dispose nothing is dispatched', () => {
    const h = harness({ taskRunning: true, handles: true, gesture: true });
    h.send('keydown', { key: 'Escape' });
    expect(h.calls).toEqual(['cancelTask']);
    h.keyboard.dispose();
    h.send('keydown', { key: 'Escape' });
    expect(h.calls).toEqual(['cancelTask']);
  });

  it('leaves keys typed into form fields alone, and Space / Enter on a focused button', () => {
    const on = (tagName: string, key: string, isContentEditable = false) => belongsElsewhere({ target: { tagName, isContentEditable } as unknown as EventTarget, key });
    expect(on('INPUT', 'k')).toBe(true);
    expect(on('SELECT', ' ')).toBe(true);
    expect(on('DIV', 'j', true)).toBe(true);
    expect(on('CANVAS', 'k')).toBe(false);
    expect(on('BUTTON', ' ')).toBe(true);
    expect(on('BUTTON', 'Enter')).toBe(true);
    expect(on('BUTTON', 'k')).toBe(false);
    expect(on('BUTTON', 'z')).toBe(false);
    expect(belongsElsewhere({ target: null, key: ' ' })).toBe(false);
  });

  it('a key pressed on a focused button reaches the keymap unless it is Space or Enter', () => {
    const h = harness({ scene: true });
    Object.assign(h.target, { tagName: 'BUTTON' }); // the events' target is now a button
    expect(h.send('keydown', { key: ' ' })).toBe(false);
    expect(h.send('keydown', { key: 'k' })).toBe(true);
    expect(h.calls).toEqual(['addKey']);
  });
});

describe('Tab over panel controls (edit cage mode, as in Blender)', () => {
  /** A harness whose events' target is a form control: tag, and `type` for an input. */
  const on = (tagName: string, type?: string) => {
    const h = harness({ scene: true });
    Object.assign(h.target, { tagName, ...(type === undefined ? {} : { type }) });
    return h;
  };

  it('toggles edit cage mode from a focused button, checkbox, colour well, slider or list', () => {
    for (const [tag, type] of [['BUTTON'], ['INPUT', 'checkbox'], ['INPUT', 'color'], ['INPUT', 'range'], ['SELECT'], ['A']] as [string, string?][]) {
      const h = on(tag, type);
      expect(h.send('keydown', { key: 'Tab' }), `${tag} ${type ?? ''}`).toBe(true); // the focus does not move
      expect(h.calls).toEqual(['toggleEditCage']);
    }
  });

  it('leaves Tab to a text or number field (the focus moves to the next field), and Shift+Tab everywhere', () => {
    for (const [tag, type] of [['INPUT', 'text'], ['INPUT', 'number'], ['INPUT', ''], ['INPUT', 'search'], ['TEXTAREA']] as [string, string?][]) {
      const h = on(tag, type);
      expect(h.send('keydown', { key: 'Tab' }), `${tag} ${type ?? ''}`).toBe(false);
      expect(h.calls).toEqual([]);
    }
    const h = on('INPUT', 'checkbox');
    expect(h.send('keydown', { key: 'Tab', shiftKey: true })).toBe(false);
    expect(h.calls).toEqual([]);
  });

  it('only Tab is taken over controls: other keys on a checkbox or list stay theirs, Space on a button presses it', () => {
    expect(on('INPUT', 'checkbox').send('keydown', { key: 'k' })).toBe(false);
    expect(on('SELECT').send('keydown', { key: ' ' })).toBe(false);
    expect(on('BUTTON').send('keydown', { key: ' ' })).toBe(false);
    expect(KEYMAP.filter((row) => row.kind === 'press' && row.overControls).map((row) => row.kind === 'press' && row.action)).toEqual(['toggleEditCage']);
  });

  it('a Tab row without overControls (during G / R / S) still leaves the focus to move from a control', () => {
    const h = harness({ scene: true, modalTransform: true });
    Object.assign(h.target, { tagName: 'INPUT', type: 'checkbox' });
    expect(h.send('keydown', { key: 'Tab' })).toBe(false);
    expect(h.calls).toEqual([]);
  });

  it('a contenteditable element and an open dialog keep Tab', () => {
    expect(belongsElsewhere({ target: { tagName: 'DIV', isContentEditable: true } as unknown as EventTarget, key: 'Tab' }, true)).toBe(true);
    expect(belongsElsewhere({ target: { tagName: 'CANVAS' } as unknown as EventTarget, key: 'Tab' }, true)).toBe(false);
  });
});
