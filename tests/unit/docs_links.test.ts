// The README stays a user's page and the docs stay current: the README is at most 180 lines, every
// relative link in README.md and docs/*.md names a file in the repository, and neither carries
// dates (git keeps history; docs state what is true now).
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

const root = new URL('../../', import.meta.url);
const pages = ['README.md', ...readdirSync(new URL('docs/', root)).filter((f) => f.endsWith('.md')).map((f) => 'docs/' + f)];

function relativeLinks(page: string): string[] {
  const text = readFileSync(new URL(page, root), 'utf8');
  const links: string[] = [];
  for (const m of text.matchAll(/\]\(([^)\s]+)\)/g)) {
    const target = m[1].split('#')[0];
    if (target && !/^[a-z]+:/.test(target)) links.push(target);
  }
  return links;
}

describe('README and docs', () => {
  it('the README is at most 180 lines and shows the generated screenshot', () => {
    const readme = readFileSync(new URL('README.md', root), 'utf8');
    expect(readme.split('\n').length).toBeLessThanOrEqual(180);
    expect(readme).toContain('](docs/screenshot.png)');
  });

  it.each(pages)('every relative link in %s names an existing file', (page) => {
    const base = new URL(page, root);
    const missing = relativeLinks(page).filter((link) => !existsSync(new URL(link, base)));
    expect(missing).toEqual([]);
  });

  it.each(pages)('%s carries no dates', (page) => {
    const text = readFileSync(new URL(page, root), 'utf8');
    expect(text.match(/\b20\d\d-\d\d-\d\d\b/g) ?? []).toEqual([]);
  });
});
