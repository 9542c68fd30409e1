// esbuild bundles kept on disk in node_modules/.cache/cagedeform/, each rebuilt when any file it
// was built from has changed (size or modification time). Plain JavaScript: the launcher
// (bin/cagedeform.mjs) uses it before any TypeScript can run, and so does the CLI for its
// workers' module (worker_bundle.ts). Checking that a bundle is current is synchronous (a stat
// of each input), so a caller can start a worker on it at once.
import { mkdirSync, readFileSync, renameSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The project root (this file is web/cli/bundle_cache.mjs). */
const ROOT = fileURLToPath(new URL('../..', import.meta.url));

/** Where the bundle named `name` and the list of its inputs are kept. */
export function bundlePaths(name) {
  const cache = join(ROOT, 'node_modules/.cache/cagedeform');
  return { bundle: join(cache, name + '.mjs'), manifest: join(cache, name + '.inputs.json') };
}

/** An input as [path, size, mtimeMs], path relative to the root. */
function stamp(path) {
  const s = statSync(join(ROOT, path));
  return [path, s.size, s.mtimeMs];
}

/** The bundle's path if it was built from the files as they are now, else null. */
export function currentBundle(name) {
  const { bundle, manifest } = bundlePaths(name);
  try {
    const inputs = JSON.parse(readFileSync(manifest, 'utf8'));
    const fresh = inputs.every(([path, size, mtime]) => {
      const [, s, m] = stamp(path);
      return s === size && m === mtime;
    });
    return fresh ? bundle : null;
  } catch {
    return null;
  }
}

/**
 * Builds `entry` (absolute path) with esbuild `options` added to an ESM bundle for Node 20 and
 * keeps it as `name`; returns its path. Throws when esbuild or the folder is not there.
 */
export async function rebuildBundle(name, entry, options = {}) {
  const { build } = await import('esbuild');
  const result = await build({
    entryPoints: [entry],
    absWorkingDir: ROOT,
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    write: false,
    metafile: true,
    logLevel: 'silent',
    ...options,
  });
  const inputs = Object.keys(result.metafile.inputs).map((path) => stamp(path));
  const { bundle, manifest } = bundlePaths(name);
  mkdirSync(dirname(bundle), { recursive: true });
  // Written under this process's own names, then renamed: a concurrent run sees old or new, whole.
  const suffix = `.${process.pid}.tmp`;
  writeFileSync(bundle + suffix, result.outputFiles[0].contents);
  writeFileSync(manifest + suffix, JSON.stringify(inputs));
  renameSync(bundle + suffix, bundle);
  renameSync(manifest + suffix, manifest);
  return bundle;
}
