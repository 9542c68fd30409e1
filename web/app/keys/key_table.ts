// Which row of the keymap a key event means: the first row, in table order, whose chord matches
// and whose condition holds (keymap.ts states the rule). Pure: the conditions are passed in, so
// it is tested without a browser.
import { chordOf, eventKey, parseChord, withoutShift, type KeyInput } from './chord';
import type { HoldRow, KeyCondition, KeyRow, PressRow } from './keymap';

/** A press or hold row with its chords in canonical form. */
interface Entry {
  readonly row: PressRow | HoldRow;
  readonly chords: readonly string[];
}

export class KeyTable {
  private readonly entries: readonly Entry[];

  /** Throws, naming the chord, if a row's chord cannot be read: a typo fails at start-up and in the tests. */
  constructor(rows: readonly KeyRow[]) {
    const entries: Entry[] = [];
    for (const row of rows) {
      if (row.kind === 'pointer') continue;
      const chords = row.keys.map(parseChord);
      entries.push({ row, chords: row.kind === 'hold' ? chords.map(withoutShift) : chords });
    }
    this.entries = entries;
  }

  /** The row a keydown means, or null (the key then keeps its browser default). */
  match(e: KeyInput, holds: (condition: KeyCondition) => boolean): PressRow | HoldRow | null {
    const chord = chordOf(e);
    const loose = withoutShift(chord);
    for (const { row, chords } of this.entries) {
      if (!chords.includes(row.kind === 'hold' ? loose : chord)) continue;
      if (row.when === undefined || holds(row.when)) return row;
    }
    return null;
  }
}

/** The key whose release ends a hold: the event's key alone (modifiers may change while it is held). */
export function heldKeyOf(e: KeyInput): string {
  return eventKey(e.key);
}
