import { expect, test } from '@playwright/test';
import { statusSteps } from '../support/status_steps';
import { torusObj } from '../support/torus';

// A 250k-vertex mesh through the real page: read, cage generated (target 600 faces, set in the
// panel as a user would), bound, shown. Prints the status line's step times as JSON for the
// docs/benchmarks.md. Software-rendered headless chromium on 2 cores: slow, hence the long timeout; the
// times are printed, never asserted.

test('a 250k-vertex mesh is read, caged, bound and shown; step times are printed', async ({ page }) => {
  test.setTimeout(600_000);
  const around = 500, tube = 500;
  const obj = Buffer.from(torusObj(around, tube));
  // Served from the page's own origin, so the page fetches it like any file it is given.
  await page.route('**/scale-test/torus250k.obj', (route) => route.fulfill({ body: obj, contentType: 'text/plain' }));

  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());

  const target = page.locator('.lil-controller', { hasText: 'Target faces' }).locator('input');
  await target.fill('600');
  await target.press('Enter');

  const start = Date.now();
  const ok = await page.evaluate(async () => {
    const bytes = new Uint8Array(await (await fetch('/scale-test/torus250k.obj')).arrayBuffer());
    return window.cageApp.loadFile('torus250k.obj', bytes, 'mesh');
  });
  await page.evaluate(() => window.cageApp.ready());
  const wallSeconds = (Date.now() - start) / 1000;
  const state = await page.evaluate(() => window.cageApp.state());
  const status = (await page.locator('#status').textContent()) ?? '';
  const report = (await page.locator('.cage-report').textContent()) ?? '';

  expect(ok, state.error ?? '').toBe(true);
  expect(state.mesh).toEqual({ name: 'torus250k.obj', vertexCount: around * tube, triangleCount: 2 * around * tube });
  expect(state.cage?.source).toBe('generated');
  expect(state.cage!.triangleCount).toBeLessThanOrEqual(600);
  expect(state.error).toBeNull();
  expect(errors).toEqual([]);
  expect(report).toContain('closed yes · manifold yes · outward yes');
  expect(report).toContain(`inside: 100.00% of ${around * tube} mesh vertices`);
  expect(report).toContain('cage–mesh intersecting pairs: 0');
  // The mesh shown is W·cage at rest: finite everywhere.
  expect(await page.evaluate(() => window.cageApp.meshPositions().every(Number.isFinite))).toBe(true);

  // "name: … in 1.23 s · cage generated: … in … · bound … in … · ready in …"
  const steps = Object.fromEntries(statusSteps(status));
  console.log(
    JSON.stringify({
      scale: { vertices: state.mesh!.vertexCount, triangles: state.mesh!.triangleCount, cageVertices: state.cage!.vertexCount, cageTriangles: state.cage!.triangleCount },
      wallSeconds,
      stepSeconds: steps,
      status,
      cageTimings: report.split('\n').pop(),
      fileMiB: Math.round((obj.length / 2 ** 20) * 10) / 10,
    }),
  );
});
