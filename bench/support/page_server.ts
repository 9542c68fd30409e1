// The built page for browser benches: `vite build`, a `vite preview` server, and headless
// chromium with the software-WebGL flags this machine needs (never a downloaded browser).
import { spawn, spawnSync, type ChildProcess } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser } from 'playwright';

const root = fileURLToPath(new URL('../..', import.meta.url));
// Vite's own entry under this Node (not npx), so kill() stops the server itself.
const vite = fileURLToPath(new URL('../../node_modules/vite/bin/vite.js', import.meta.url));

/** Builds the site into dist/ (what `vite preview` serves). */
export function buildPage(): void {
  const built = spawnSync(process.execPath, [vite, 'build', '--logLevel', 'warn'], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] });
  if (built.status !== 0) throw new Error('vite build failed');
}

/**
 * Serves dist/ on 127.0.0.1:port and resolves once it answers (the server is killed when the
 * process exits), or uses `url` as given with no server.
 */
export async function startPreview(port: number, url?: string): Promise<{ url: string; server: ChildProcess | null }> {
  if (url) return { url, server: null };
  const address = `http://127.0.0.1:${port}`;
  const server = spawn(process.execPath, [vite, 'preview', '--bypass-lock', '--host', '127.0.0.1', '--port', String(port), '--strictPort'], { cwd: root, stdio: 'ignore' });
  process.on('exit', () => server.kill());
  for (let i = 0; i < 120; i++) {
    try {
      if ((await fetch(address)).ok) return { url: address, server };
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 500));
  }
  server.kill();
  throw new Error('vite preview did not start (run `npx vite build` first)');
}

/** Debian's chromium, headless, WebGL2 through SwiftShader. */
export function launchChromium(): Promise<Browser> {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--disable-background-networking'],
  });
}
