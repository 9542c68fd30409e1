// The CLI's core worker as one plain JavaScript module, bundled by esbuild. A worker started on
// the TypeScript sources has to register tsx's loader in its own thread, which starts a loader
// thread and an esbuild service and compiles every module again: measured 1.0 s of CPU per
// worker (more than half a second of wall time on an idle core), paid again by every worker,
// so two workers started slower than one. The bundle is kept on disk (bundle_cache.mjs) and
// rebuilt only when a source changed: when it is current, the workers start at once, while the
// command reads its mesh (an in-memory build each run took ~0.1 s, and its result was only
// taken once the synchronous mesh parse had let the event loop run, so the workers started
// after the mesh was read). Where the cache cannot be written, the bundle is a data: URL.
import { fileURLToPath, pathToFileURL } from 'node:url';
import { currentBundle, rebuildBundle } from './bundle_cache.mjs';

const ENTRY = fileURLToPath(new URL('./core_worker_node.ts', import.meta.url));
const NAME = 'core_worker';
const OPTIONS = {
  // The modules find files next to themselves (the wasm core: node_core.ts); in the bundle every
  // import.meta.url is the entry's (it sits beside node_core.ts).
  define: { 'import.meta.url': JSON.stringify(pathToFileURL(ENTRY).href) },
};

let bundled: Promise<URL> | undefined;

/** The worker module's URL now, if the kept bundle is current (no build, no waiting), else null. */
export function currentCoreWorkerModule(): URL | null {
  const path = currentBundle(NAME);
  return path ? pathToFileURL(path) : null;
}

/** The worker module's URL, for `new Worker(url)`: the kept bundle, rebuilt if a source changed. */
export function coreWorkerModule(): Promise<URL> {
  bundled ??= keptOrBuilt();
  return bundled;
}

async function keptOrBuilt(): Promise<URL> {
  const current = currentCoreWorkerModule();
  if (current) return current;
  try {
    return pathToFileURL(await rebuildBundle(NAME, ENTRY, OPTIONS));
  } catch {
    return inMemory();
  }
}

async function inMemory(): Promise<URL> {
  const { build } = await import('esbuild'); // only here: loading it costs ~50 ms of every command's start
  const result = await build({ entryPoints: [ENTRY], bundle: true, platform: 'node', format: 'esm', target: 'node20', write: false, logLevel: 'silent', ...OPTIONS });
  return new URL('data:text/javascript;base64,' + Buffer.from(result.outputFiles[0].contents).toString('base64'));
}
