// docs/automation-hook.md documents every member of the CageAppHook interface (web/app/automation.ts)
// and nothing that is not one: the members are read with the TypeScript compiler, the documented
// names from the table's first column (`a()`, `b()` rows name several), each once.
import { readFileSync } from 'node:fs';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

const root = new URL('../../', import.meta.url);

function hookMembers(): string[] {
  const path = new URL('web/app/automation.ts', root);
  const source = ts.createSourceFile('automation.ts', readFileSync(path, 'utf8'), ts.ScriptTarget.Latest, true);
  const names: string[] = [];
  source.forEachChild((node) => {
    if (ts.isInterfaceDeclaration(node) && node.name.text === 'CageAppHook') {
      for (const member of node.members) if (member.name && ts.isIdentifier(member.name)) names.push(member.name.text);
    }
  });
  return names.sort();
}

function documentedMembers(): string[] {
  const text = readFileSync(new URL('docs/automation-hook.md', root), 'utf8');
  const names: string[] = [];
  for (const line of text.split('\n')) {
    const first = /^\|([^|]*)\|/.exec(line)?.[1];
    if (!first) continue;
    for (const m of first.matchAll(/`([A-Za-z]\w*)\(/g)) names.push(m[1]);
  }
  return names.sort();
}

describe('docs/automation-hook.md', () => {
  it('lists exactly the members of CageAppHook', () => {
    const members = hookMembers();
    expect(members.length).toBeGreaterThan(10);
    expect(documentedMembers()).toEqual(members);
  });
});
