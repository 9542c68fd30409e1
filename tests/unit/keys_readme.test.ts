// The README's gesture table is the keymap's (web/app/keys/gesture_table.ts): `npm run gestures`
// writes it, and this fails when the README's copy differs, so the two cannot drift.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { GESTURES_BEGIN, GESTURES_END, gestureGroups, gestureMarkdown, withGestureTable } from '../../web/app/keys/gesture_table';
import { chordLabel, parseChord } from '../../web/app/keys/chord';
import { KEYMAP, KEY_GROUPS } from '../../web/app/keys/keymap';

const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');

describe('the README gesture table', () => {
  it('is the one generated from the keymap (run `npm run gestures` after changing the keymap)', () => {
    expect(readme).toContain(GESTURES_BEGIN);
    expect(readme).toContain(GESTURES_END);
    expect(withGestureTable(readme)).toBe(readme);
  });

  it('lists every row of the keymap once, grouped in KEY_GROUPS order, with the keys as the help shows them', () => {
    const groups = gestureGroups();
    expect(groups.map((g) => g.group)).toEqual(KEY_GROUPS.filter((g) => KEYMAP.some((r) => r.group === g)));
    const labels = groups.flatMap((g) => g.entries.map((e) => e.label));
    const text = groups.flatMap((g) => g.entries.map((e) => e.label + ' ' + e.description)).join('\n');
    for (const row of KEYMAP) {
      expect(text).toContain(row.description);
      if (row.kind === 'pointer') expect(labels).toContain(row.label);
      else if (row.kind === 'hold') expect(labels).toContain(row.label ?? 'Hold ' + chordLabel(parseChord(row.keys[0])));
      else expect(labels.some((l) => l.split(' / ').includes(chordLabel(parseChord(row.keys[0]))))).toBe(true);
    }
    // The four Esc rows are one entry, in the order the keyboard tries them.
    const esc = groups.flatMap((g) => g.entries).filter((e) => e.label === 'Esc');
    expect(esc).toHaveLength(1);
    const escRows = KEYMAP.filter((r) => r.kind === 'press' && r.keys.includes('Esc'));
    expect(esc[0].description).toBe(escRows.map((r) => r.description).join('; else '));
  });

  it('is a markdown table whose rows are the entries, with | escaped, and replaces only the marked block', () => {
    const markdown = gestureMarkdown();
    const lines = markdown.trimEnd().split('\n');
    const entries = gestureGroups().reduce((n, g) => n + 1 + g.entries.length, 0);
    expect(lines).toHaveLength(2 + entries);
    for (const line of lines) expect(line.replace(/\\\|/g, '').split('|')).toHaveLength(4);
    const piped = gestureMarkdown([{ kind: 'pointer', group: 'Camera', label: 'a | b', description: 'c' }]);
    expect(piped).toContain('| a \\| b | c |');
    const doc = `before\n${GESTURES_BEGIN}\nold table\n${GESTURES_END}\nafter\n`;
    const next = withGestureTable(doc)!;
    expect(next).toBe(`before\n${GESTURES_BEGIN}\n${markdown}${GESTURES_END}\nafter\n`);
    expect(withGestureTable(next)).toBe(next);
    expect(withGestureTable('no markers')).toBeNull();
  });
});
