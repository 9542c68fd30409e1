// A plain static file server for browser tests, as a static host serves a folder: the built
// `dist/` under a path prefix, with content types and nothing else (no cross-origin-isolation
// headers, no fallback to index.html). Unknown paths are 404s, so an absolute asset URL fails.
import { createServer, type Server } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';

const DIST = fileURLToPath(new URL('../../../dist/', import.meta.url));

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.mjs': 'text/javascript',
  '.css': 'text/css',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.obj': 'text/plain',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
};

export interface StaticServer {
  /** e.g. http://127.0.0.1:41234/cagedeform/ */
  url: string;
  /** Every path asked for that was not there. */
  missing: string[];
  close(): Promise<void>;
}

/** Serves dist/ at `prefix` (which starts and ends with '/') on a free port. */
export async function serveDist(prefix: string): Promise<StaticServer> {
  const missing: string[] = [];
  const server: Server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
    const inside = path.startsWith(prefix) ? normalize(path.slice(prefix.length)) : null;
    const file = inside === null || inside.startsWith('..') ? null : join(DIST, inside === '.' || inside === '' ? 'index.html' : inside);
    try {
      if (!file) throw new Error('outside');
      const body = await readFile(file);
      response.writeHead(200, { 'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream' });
      response.end(body);
    } catch {
      missing.push(path);
      response.writeHead(404, { 'Content-Type': 'text/plain' });
      response.end('not found');
    }
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const address = server.address();
  if (typeof address !== 'object' || !address) throw new Error('no address');
  return {
    url: `http://127.0.0.1:${address.port}${prefix}`,
    missing,
    close: () => new Promise((resolve) => server.close(() => resolve())),
  };
}
