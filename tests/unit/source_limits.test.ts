// The house limits on the code under web/ (STYLE.md, issue #24): no file over 400 lines, no
// function over 100. Table-driven: each limit is a row, checked against every file or function
// (tests/support/source_sizes.ts, a walk of the TypeScript syntax tree). KNOWN_OFFENDERS lists
// what is over a limit today and is being split; an entry fails once it is within the limit
// (or gone), so the list only shrinks. `npx tsx tests/support/source_sizes.ts web` prints the
// largest files and functions.
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { functionSizes, lineCount, sourceSizes, type Sized } from '../support/source_sizes';

const WEB = fileURLToPath(new URL('../../web', import.meta.url));

/** Over a limit today, by path (files) or `path name` (functions, without the line). */
const KNOWN_OFFENDERS: Readonly<Record<'files' | 'functions', readonly string[]>> = {
  files: [],
  functions: [],
};

const LIMITS: { what: 'files' | 'functions'; most: number }[] = [
  { what: 'files', most: 400 },
  { what: 'functions', most: 100 },
];

/** `path:line name` → `path name`: an allow-list entry outlives edits above the function. */
const withoutLine = (where: string) => where.replace(/:\d+ /, ' ');

describe('source limits under web/', () => {
  const sizes = sourceSizes(WEB);

  it('finds the files and the functions it is to measure', () => {
    expect(sizes.files.length).toBeGreaterThan(100);
    expect(sizes.files.some((f) => f.where.endsWith('web/core/bind.ts'))).toBe(true);
    expect(sizes.functions.some((f) => f.where.includes('web/core/bind.ts') && f.where.endsWith(' bindChunkPoints'))).toBe(true);
    expect(sizes.files.some((f) => f.where.includes('/generated/'))).toBe(false);
  });

  it.each(LIMITS)('no $what over $most lines but the known offenders, each of which is still over', ({ what, most }) => {
    const key = (s: Sized) => (what === 'files' ? s.where : withoutLine(s.where));
    const over = sizes[what].filter((s) => s.lines > most);
    const allowed = new Set(KNOWN_OFFENDERS[what]);
    expect(over.filter((s) => !allowed.has(key(s))).map((s) => `${s.where}: ${s.lines} lines`)).toEqual([]);
    // An entry that is within the limit now comes off the list.
    const stillOver = new Set(over.map(key));
    expect(KNOWN_OFFENDERS[what].filter((entry) => !stillOver.has(entry))).toEqual([]);
  });
});

describe('the measures themselves', () => {
  it('counts lines with or without a final newline', () => {
    expect([lineCount(''), lineCount('a'), lineCount('a\n'), lineCount('a\nb'), lineCount('a\n\nb\n')]).toEqual([0, 1, 1, 2, 3]);
  });

  it('measures every kind of function from its first line to its last, named as a reader would look for it', () => {
    const text = [
      'export function one() {', // 1
      '  const inner = (x: number) => {', // 2
      '    return x;', // 3
      '  };', // 4
      '}', // 5
      'class K {', // 6
      '  constructor() {}', // 7
      '  method(): void {', // 8
      '    void 0;', // 9
      '  }', // 10
      '  get size() { return 1; }', // 11
      '}', // 12
      'const table = { run: function () {', // 13
      '} };', // 14
      'declare function bodiless(): void;', // 15
      '[1].map((v) => v);', // 16
    ].join('\n');
    expect(functionSizes('x.ts', text).map((s) => `${s.where} ${s.lines}`)).toEqual([
      'x.ts:1 one 5',
      'x.ts:2 inner 3',
      'x.ts:7 constructor 1',
      'x.ts:8 method 3',
      'x.ts:11 size 1',
      'x.ts:13 run 2',
      'x.ts:16 (anonymous) 1',
    ]);
  });
});
