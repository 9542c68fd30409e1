// Page entry: loads the wasm core on the main thread (for per-frame interpolation; the threaded
// build where the page is cross-origin isolated), starts the
// worker pool, installs the automation hook and opens the default sample.
import { loadCoreModule } from '../core/wasm_module';
import { CoreWorkerPool, defaultPoolSize } from '../core/worker_pool';
import { App } from './app';
import { createAutomationHook, type CageAppHook } from './automation';
import { DEFAULT_SAMPLE } from './samples';
import { openFirst } from './startup';
import { cageOfSession } from './session_format';
import { consumeAddress, pendingAddress } from './address';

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
  // Per-frame passes on every core where the page is cross-origin isolated (wasm_module.ts).
  const core = await loadCoreModule({ threads: defaultPoolSize() });
  const pool = new CoreWorkerPool(
    () => new Worker(new URL('../core/core.worker.ts', import.meta.url), { type: 'module', name: 'cagedeform-core' }),
    defaultPoolSize(),
  );
  const app = new App(core, pool, {
    viewport: element('viewport'),
    status: element('status'),
    message: element('message'),
    storage: element('storage-message'),
    dropHint: element('drop-hint'),
    cancel: element('cancel') as HTMLButtonElement,
  });
  // The address is carried out once per tab (address.ts): a reload after it restores the tab's session.
  const address = pendingAddress(await app.sessions.hasOwnSession());
  const requested = address.sample;
  // Read even when a link is given: if the link fails, the saved work is reopened, not overwritten.
  // The tab's own session after a reload, else the most recent one (SessionKeeper).
  const stored = requested ? null : await app.sessions.startingSession();
  const saved = stored?.session;
  // A link made from a dropped file, reloaded: the saved session has that file.
  if (saved?.mesh.kind === 'file') app.loader.rememberFile(new Uint8Array(saved.mesh.bytes));
  if (saved) app.loader.rememberCage(cageOfSession(saved));
  void openFirst(app.opening, address.fragment, stored, requested ?? DEFAULT_SAMPLE.id).then(consumeAddress);
  // A link pasted into the address bar of an open page (our own links use replaceState,
  // which fires no hashchange).
  window.addEventListener('hashchange', () => {
    const next = location.hash.slice(1);
    if (next) void app.opening.openShareLink(next).then(consumeAddress);
  });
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
