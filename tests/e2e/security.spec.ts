import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { encodeShareLink, openPayload, sealPayload } from '../../web/core/share_link';
import { dropAs, fixture } from './support/files';

// The built page runs under a strict Content-Security-Policy (vite.config.ts) and runs no code
// that comes from a file or a link: names and messages from them are shown as text.

const DIRECTIVES = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
];
const MARKUP = '<img src=x onerror=alert(1)>';

interface Watch {
  violations: () => Promise<string[]>;
  consoleErrors: string[];
  pageErrors: string[];
  dialogs: string[];
}

/** Records CSP violations (in the page, from its first script), console errors, page errors and dialogs. */
async function watch(page: Page): Promise<Watch> {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __cspViolations: string[] }).__cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.effectiveDirective} blocked ${e.blockedURI || 'inline'}`));
  });
  const w: Watch = {
    violations: () => page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations.slice()),
    consoleErrors: [],
    pageErrors: [],
    dialogs: [],
  };
  page.on('console', (m) => m.type() === 'error' && w.consoleErrors.push(m.text()));
  page.on('pageerror', (e) => w.pageErrors.push(e.message));
  page.on('dialog', (d) => {
    w.dialogs.push(d.message());
    void d.dismiss();
  });
  return w;
}

/** Elements that markup from a file or link would have created. */
function injected(page: Page): Promise<number> {
  return page.evaluate(() => document.querySelectorAll('img[src="x"], [onerror], [onload], iframe, object, embed, script:not([src])').length);
}

async function ready(page: Page) {
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
}

test('the built page loads under its Content-Security-Policy: workers and wasm run, nothing is blocked', async ({ page }) => {
  const w = await watch(page);
  await page.goto('/');
  await ready(page);
  const state = await page.evaluate(() => window.cageApp.state());
  expect(state.mesh?.vertexCount).toBe(2930);
  expect(state.error).toBeNull();
  expect(page.workers().length).toBeGreaterThan(0);

  const policy = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? '');
  for (const directive of DIRECTIVES) expect(policy).toContain(directive);
  // It comes first in <head>, so it governs every script the page loads.
  expect(await page.evaluate(() => document.head.firstElementChild?.getAttribute('http-equiv'))).toBe('Content-Security-Policy');

  // Interact a little (panel styles, a stretch that re-runs the wasm interpolation).
  const stretch = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await stretch.fill('1.4');
  await stretch.press('Enter');
  await page.evaluate(() => window.cageApp.ready());
  expect(await w.violations()).toEqual([]);
  expect(w.consoleErrors).toEqual([]);
  expect(w.pageErrors).toEqual([]);

  // The policy is enforced, not just present: an inline script is refused and reported.
  const ran = await page.evaluate(() => {
    const script = document.createElement('script');
    script.textContent = 'window.__inlineRan = true';
    document.head.append(script);
    return (window as unknown as { __inlineRan?: boolean }).__inlineRan === true;
  });
  expect(ran).toBe(false);
  await expect.poll(() => w.violations()).toEqual([expect.stringMatching(/^script-src(-elem)? blocked inline/)]);
});

test('markup in a file name, OBJ group names and a malformed OBJ is shown as text, never run', async ({ page }) => {
  const w = await watch(page);
  await page.goto('/');
  await ready(page);
  const before = await injected(page);

  // A valid mesh (a cage is generated for it) whose name, object and groups carry markup.
  const cube = readFileSync(fixture('spot_cage200.obj'), 'utf8');
  const text = `o ${MARKUP}\ng <script>alert(2)</script>\nusemtl "><svg onload=alert(3)>\n` + cube;
  const name = `${MARKUP}.obj`;
  await dropAs(page, name, Buffer.from(text), 'mesh');
  await page.waitForFunction((n) => window.cageApp.state().mesh?.name === n, name);
  await page.evaluate(() => window.cageApp.ready());
  await expect(page.locator('#status')).toContainText(name);

  // A malformed one: the message quotes the file name (and maybe the bad token) as text.
  const bad = `v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 <script>alert(4)</script>\n`;
  const badName = `<svg onload=alert(5)>.obj`;
  await dropAs(page, badName, Buffer.from(bad), 'mesh');
  await expect(page.locator('#message')).toContainText(badName);
  expect((await page.evaluate(() => window.cageApp.state())).mesh?.name).toBe(name);

  expect(await injected(page)).toBe(before);
  expect(w.dialogs).toEqual([]);
  expect(await w.violations()).toEqual([]);
  expect(w.pageErrors).toEqual([]);
});

test('a share link naming a javascript: URL or a file name with markup runs nothing', async ({ page }) => {
  const w = await watch(page);
  const camera = { position: [0, 0, 3] as [number, number, number], target: [0, 0, 0] as [number, number, number] };
  const rest = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
  // The encoder refuses a javascript: URL, so the link is made with an https URL of the same
  // length and the URL bytes are swapped in the payload before sealing it again.
  const placeholder = 'https://example.org';
  const evil = 'javascript:alert(1)';
  expect(evil.length).toBe(placeholder.length);
  const good = await encodeShareLink({ version: 1, mesh: { kind: 'url', url: placeholder }, cage: { kind: 'generated', settings: { kind: 'sparseness', value: 0.5 } }, restCage: rest, cagePositions: rest, camera });
  const payload = await openPayload(good);
  const at = Buffer.from(payload).indexOf(placeholder);
  expect(at).toBeGreaterThan(0);
  payload.set(new TextEncoder().encode(evil), at);
  const fragment = await sealPayload(payload);

  await page.goto('/#' + fragment);
  await page.waitForFunction(() => 'cageApp' in window);
  await expect(page.locator('#message')).toContainText("must be http or https (got 'javascript:')");
  await page.evaluate(() => window.cageApp.ready()); // falls back to the sample
  expect(page.url()).toMatch(/^http:\/\/127\.0\.0\.1:\d+\//); // still the app, not navigated anywhere

  // A link to the user's own file, whose name is markup: the request to drop it is plain text.
  const name = `${MARKUP}.obj`;
  const fileLink = await encodeShareLink({
    version: 1,
    mesh: { kind: 'file', name, sha256: 'a'.repeat(64) },
    cage: { kind: 'generated', settings: { kind: 'sparseness', value: 0.5 } },
    restCage: rest,
    cagePositions: rest,
    camera,
  });
  await page.evaluate((f) => (location.hash = f), fileLink);
  await expect(page.locator('#message')).toContainText(`your own mesh file ${name}`);

  expect(await injected(page)).toBe(0); // the built page has no inline script and no handlers
  expect(w.dialogs).toEqual([]);
  expect(await w.violations()).toEqual([]);
  expect(w.pageErrors).toEqual([]);
});
