#!/usr/bin/env node
// Launcher for the command-line tool: the CLI is TypeScript (web/cli/main.ts) on the same core
// modules as the page. It runs from one esbuild bundle of those modules, kept in
// node_modules/.cache/cagedeform/ and rebuilt when any file it was built from has changed (size
// or modification time): loading the ~45 modules one by one through tsx's loader cost ~0.4 s of
// CPU before every command. Packages stay imports (resolved from node_modules as before). If the
// bundle cannot be built or kept (no esbuild, read-only tree), the sources run through tsx.
import { mkdirSync, readFileSync, renameSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const entry = join(root, 'web/cli/main.ts');
const cache = join(root, 'node_modules/.cache/cagedeform');
const bundle = join(cache, 'cli.mjs');
const manifest = join(cache, 'cli.inputs.json');

/** The inputs recorded with the bundle, as [path, size, mtimeMs] relative to root. */
function stamp(path) {
  const s = statSync(join(root, path));
  return [path, s.size, s.mtimeMs];
}

function upToDate() {
  try {
    const inputs = JSON.parse(readFileSync(manifest, 'utf8'));
    return inputs.every(([path, size, mtime]) => {
      const [, s, m] = stamp(path);
      return s === size && m === mtime;
    });
  } catch {
    return false;
  }
}

async function rebuild() {
  const { build } = await import('esbuild');
  const result = await build({
    entryPoints: [entry],
    absWorkingDir: root,
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    packages: 'external',
    write: false,
    metafile: true,
    logLevel: 'silent',
    // Modules find files next to themselves (web/cli/node_core.ts: the wasm core); in the
    // bundle every import.meta.url is the entry's, which sits in the same folder.
    define: { 'import.meta.url': JSON.stringify(pathToFileURL(entry).href) },
  });
  const inputs = Object.keys(result.metafile.inputs).map((path) => stamp(path));
  mkdirSync(dirname(bundle), { recursive: true });
  // Written under this process's own names, then renamed: a concurrent run sees old or new, whole.
  const suffix = `.${process.pid}.tmp`;
  writeFileSync(bundle + suffix, result.outputFiles[0].contents);
  writeFileSync(manifest + suffix, JSON.stringify(inputs));
  renameSync(bundle + suffix, bundle);
  renameSync(manifest + suffix, manifest);
}

async function loadMain() {
  try {
    if (!upToDate()) await rebuild();
    return (await import(pathToFileURL(bundle).href)).main;
  } catch {
    const { register } = await import('tsx/esm/api');
    register();
    return (await import(pathToFileURL(resolve(entry)).href)).main;
  }
}

const main = await loadMain();
process.exitCode = await main(process.argv.slice(2));
