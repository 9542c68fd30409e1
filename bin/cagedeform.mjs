#!/usr/bin/env node
// Launcher for the command-line tool: the CLI is TypeScript (web/cli/main.ts) on the same core
// modules as the page. It runs from one esbuild bundle of those modules, kept in
// node_modules/.cache/cagedeform/ and rebuilt when any file it was built from has changed (size
// or modification time): loading the ~45 modules one by one through tsx's loader cost ~0.4 s of
// CPU before every command. Packages stay imports (resolved from node_modules as before). If the
// bundle cannot be built or kept (no esbuild, read-only tree), the sources run through tsx.
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { currentBundle, rebuildBundle } from '../web/cli/bundle_cache.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const entry = join(root, 'web/cli/main.ts');

function rebuild() {
  return rebuildBundle('cli', entry, {
    packages: 'external',
    // Modules find files next to themselves (web/cli/node_core.ts: the wasm core); in the
    // bundle every import.meta.url is the entry's, which sits in the same folder.
    define: { 'import.meta.url': JSON.stringify(pathToFileURL(entry).href) },
  });
}

async function loadMain() {
  try {
    const bundle = currentBundle('cli') ?? (await rebuild());
    return (await import(pathToFileURL(bundle).href)).main;
  } catch {
    const { register } = await import('tsx/esm/api');
    register();
    return (await import(pathToFileURL(resolve(entry)).href)).main;
  }
}

const main = await loadMain();
process.exitCode = await main(process.argv.slice(2));
