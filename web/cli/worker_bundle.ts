// The CLI's core worker as one plain JavaScript module, bundled by esbuild in memory once per
// process. A worker started on the TypeScript sources has to register tsx's loader in its own
// thread, which starts a loader thread and an esbuild service and compiles every module again:
// measured 1.0 s of CPU per worker (more than half a second of wall time on an idle core),
// paid again by every worker, so two workers started slower than one. The bundle is built in
// ~0.1 s and each worker then only parses it.
import { build } from 'esbuild';
import { fileURLToPath, pathToFileURL } from 'node:url';

const ENTRY = fileURLToPath(new URL('./core_worker_node.ts', import.meta.url));

let bundled: Promise<URL> | undefined;

/** A data: URL of the bundled worker module, for `new Worker(url)`. */
export function coreWorkerModule(): Promise<URL> {
  bundled ??= bundle();
  return bundled;
}

async function bundle(): Promise<URL> {
  const result = await build({
    entryPoints: [ENTRY],
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    write: false,
    logLevel: 'silent',
    // The modules find files next to themselves (the wasm core: node_core.ts); a data: URL has
    // no directory, so every import.meta.url is the entry's (it sits beside node_core.ts).
    define: { 'import.meta.url': JSON.stringify(pathToFileURL(ENTRY).href) },
  });
  return new URL('data:text/javascript;base64,' + Buffer.from(result.outputFiles[0].contents).toString('base64'));
}
