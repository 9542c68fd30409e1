// Sizes of the source under a folder, for the house limits (files under 400 lines, functions
// under 100): every text file's line count, and every function-like node with a body (function
// declarations and expressions, arrows, methods, accessors, constructors) found by walking the
// TypeScript compiler's syntax tree, with the lines it spans from its first token to its last
// (a nested function counts inside its outer one too). Used by tests/unit/source_limits.test.ts;
// `npx tsx tests/support/source_sizes.ts [DIR]` prints the largest of each.
import { readFileSync, readdirSync } from 'node:fs';
import { join, relative } from 'node:path';
import ts from 'typescript';

export interface Sized {
  /** path relative to the root given; for a function, `path:line name` */
  readonly where: string;
  readonly lines: number;
}

/** Every file below `dir`, depth first, leaving out `skip` folders (generated output). */
export function sourceFiles(dir: string, skip: readonly string[] = ['generated']): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return skip.includes(entry.name) ? [] : sourceFiles(path, skip);
    return [path];
  });
}

export function lineCount(text: string): number {
  return text.length === 0 ? 0 : text.split('\n').length - (text.endsWith('\n') ? 1 : 0);
}

const SCRIPT = /\.(ts|mts|cts|js|mjs|cjs)$/;

/** The function-like nodes with a body in one script, with their spans in lines. */
export function functionSizes(path: string, text: string): Sized[] {
  const source = ts.createSourceFile(path, text, ts.ScriptTarget.Latest, true);
  const found: Sized[] = [];
  const visit = (node: ts.Node) => {
    if (ts.isFunctionLike(node) && 'body' in node && node.body) {
      const first = source.getLineAndCharacterOfPosition(node.getStart(source)).line;
      const last = source.getLineAndCharacterOfPosition(node.getEnd()).line;
      found.push({ where: `${path}:${first + 1} ${functionName(node)}`, lines: last - first + 1 });
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return found;
}

/** The name a reader would look for: its own, or the variable, property or argument slot it is assigned to. */
function functionName(node: ts.Node): string {
  const own = (node as { name?: ts.Node }).name;
  if (own && (ts.isIdentifier(own) || ts.isPrivateIdentifier(own) || ts.isStringLiteral(own))) return own.text;
  if (ts.isConstructorDeclaration(node)) return 'constructor';
  const parent = node.parent;
  if ((ts.isVariableDeclaration(parent) || ts.isPropertyAssignment(parent) || ts.isPropertyDeclaration(parent)) && ts.isIdentifier(parent.name)) return parent.name.text;
  return '(anonymous)';
}

/** Line counts of every file and every function below `root`, largest first. */
export function sourceSizes(root: string): { files: Sized[]; functions: Sized[] } {
  const files: Sized[] = [];
  const functions: Sized[] = [];
  for (const path of sourceFiles(root)) {
    const text = readFileSync(path, 'utf8');
    const where = relative(process.cwd(), path);
    files.push({ where, lines: lineCount(text) });
    if (SCRIPT.test(path)) functions.push(...functionSizes(where, text));
  }
  const largestFirst = (a: Sized, b: Sized) => b.lines - a.lines || a.where.localeCompare(b.where);
  return { files: files.sort(largestFirst), functions: functions.sort(largestFirst) };
}

if (process.argv[1] && import.meta.url.endsWith(process.argv[1].replace(/^.*\//, '/'))) {
  const { files, functions } = sourceSizes(process.argv[2] ?? 'web');
  console.log('largest files:\n' + files.slice(0, 8).map((s) => `  ${s.lines}  ${s.where}`).join('\n'));
  console.log('largest functions:\n' + functions.slice(0, 8).map((s) => `  ${s.lines}  ${s.where}`).join('\n'));
}
