import { defineConfig, type Plugin } from 'vite';

// Cross-origin isolation lets workers share memory and gives precise timers; set on both the
// dev server and `vite preview` so tests see the same page as users.
const isolation = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
};

/**
 * The built page's Content-Security-Policy: only its own scripts and workers run (no inline
 * script, no eval; 'wasm-unsafe-eval' only lets the core's WebAssembly compile), nothing is
 * framed, posted or rebased. lil-gui injects a <style> element with a data: font; share links
 * may name a mesh URL fetched over http(s); exports are blob: downloads; three.js's GLTFLoader
 * fetches a file's embedded images through blob: URLs it makes.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "font-src 'self' data:",
  "img-src 'self' data: blob:",
  "connect-src 'self' blob: https: http:",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

/** Adds the policy as the first element of <head> in `vite build` only (the dev server injects inline scripts). */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'cagedeform-content-security-policy',
    apply: 'build',
    transformIndexHtml: () => [
      { tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' },
    ],
  };
}

export default defineConfig({
  root: 'web',
  // Relative asset, worker and wasm URLs: the built folder works from any path of any static host.
  base: './',
  publicDir: '../public',
  plugins: [contentSecurityPolicy()],
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 1024,
    // The threaded core's files stay files (web/core/wasm_module.ts): its pthread worker script,
    // 2 KB, would otherwise become a data: URL, which a Worker cannot import the glue from.
    assetsInlineLimit: (file) => (file.includes('/generated/') ? false : undefined),
  },
  worker: { format: 'es' },
  server: { headers: isolation },
  preview: { headers: isolation },
});
