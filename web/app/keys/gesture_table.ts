// The keymap written for people: the help overlay's entries and the README's gesture table
// (`npm run gestures` writes it between the README's gestures markers; a unit test fails when
// the README's copy differs). Pure, so the README can be generated and checked in Node.
//
// Rows become entries in table order, grouped by `group` (groups in KEY_GROUPS order). Press
// rows of the same keys that follow each other are one entry whose descriptions are joined
// with "; else": the order in which the keyboard tries them (Esc: cancel the running action;
// else cancel the drag; ...).
import { chordLabel, parseChord } from './chord';
import { KEY_GROUPS, KEYMAP, type KeyGroup, type KeyRow } from './keymap';

export interface GestureEntry {
  /** The keys or the gesture, e.g. 'Ctrl+Shift+Z / Ctrl+Y', 'Hold J + click'. */
  readonly label: string;
  readonly description: string;
}

export interface GestureGroup {
  readonly group: KeyGroup;
  readonly entries: readonly GestureEntry[];
}

function labelOf(row: KeyRow): string {
  if (row.kind === 'pointer') return row.label;
  const keys = row.keys.map((k) => chordLabel(parseChord(k))).join(' / ');
  return row.kind === 'hold' ? (row.label ?? 'Hold ' + keys) : keys;
}

/** The keymap's entries by group, in the order shown. */
export function gestureGroups(rows: readonly KeyRow[] = KEYMAP): GestureGroup[] {
  const groups = new Map<KeyGroup, { label: string; descriptions: string[]; merge: boolean }[]>();
  for (const row of rows) {
    const entries = groups.get(row.group) ?? [];
    groups.set(row.group, entries);
    const label = labelOf(row);
    const last = entries.at(-1);
    if (row.kind === 'press' && last?.merge && last.label === label) last.descriptions.push(row.description);
    else entries.push({ label, descriptions: [row.description], merge: row.kind === 'press' });
  }
  return KEY_GROUPS.filter((g) => groups.has(g)).map((group) => ({
    group,
    entries: (groups.get(group) ?? []).map((e) => ({ label: e.label, description: e.descriptions.join('; else ') })),
  }));
}

function cell(text: string): string {
  return text.replace(/\|/g, '\\|');
}

/** The README's gesture table (markdown): one table, a bold row per group. */
export function gestureMarkdown(rows: readonly KeyRow[] = KEYMAP): string {
  const lines = ['| gesture | what it does |', '|---|---|'];
  for (const { group, entries } of gestureGroups(rows)) {
    lines.push(`| **${cell(group)}** | |`);
    for (const e of entries) lines.push(`| ${cell(e.label)} | ${cell(e.description)} |`);
  }
  return lines.join('\n') + '\n';
}

export const GESTURES_BEGIN = '<!-- gestures:begin -->';
export const GESTURES_END = '<!-- gestures:end -->';

/**
 * `readme` with the text between the gestures markers replaced by the generated table, or null
 * when the markers are missing (or out of order).
 */
export function withGestureTable(readme: string, rows: readonly KeyRow[] = KEYMAP): string | null {
  const begin = readme.indexOf(GESTURES_BEGIN);
  const end = readme.indexOf(GESTURES_END);
  if (begin < 0 || end < begin) return null;
  return readme.slice(0, begin + GESTURES_BEGIN.length) + '\n' + gestureMarkdown(rows) + readme.slice(end);
}
