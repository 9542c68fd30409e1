// Page entry: loads the wasm core on the main thread (for per-frame interpolation), starts the
// worker pool, installs the automation hook and opens the default sample.
import { loadCoreModule } from '../core/wasm_module';
import { CoreWorkerPool, defaultPoolSize } from '../core/worker_pool';
import { App } from './app';
import { createAutomationHook, type CageAppHook } from './automation';
import { DEFAULT_SAMPLE } from './samples';
import { loadSession } from './persistence';

declare global {
  interface Window {
    cageApp: CageAppHook;
  }
}

function element(id: string): HTMLElement {
  const found = document.getElementById(id);
  if (!found) throw new Error('missing #' + id);
  return found;
}

async function start(): Promise<App> {
  const core = await loadCoreModule();
  const pool = new CoreWorkerPool(
    () => new Worker(new URL('../core/core.worker.ts', import.meta.url), { type: 'module', name: 'cagedeform-core' }),
    defaultPoolSize(),
  );
  const app = new App(core, pool, element('viewport'), element('status'), element('message'), element('drop-hint'));
  const requested = new URLSearchParams(location.search).get('sample');
  const saved = requested ? null : await loadSession();
  void (async () => {
    // A saved session that cannot be reopened falls back to the default sample.
    if (saved && (await app.restoreSession(saved))) return;
    await app.loadSample(requested ?? DEFAULT_SAMPLE.id);
  })();
  return app;
}

const started = start();
window.cageApp = createAutomationHook(started);
started.catch((error) => {
  const message = element('message');
  message.hidden = false;
  message.textContent = 'The app could not start: ' + (error instanceof Error ? error.message : String(error));
  console.error(error);
});
