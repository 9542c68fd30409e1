import { expect, test } from '@playwright/test';
import { appState, nonBackgroundFraction, openApp, positions } from './support/page';

test('opens on the built-in sample: mesh and cage loaded, bound and drawn', async ({ page }) => {
  await openApp(page);
  const state = await appState(page);
  expect(state.mesh).toEqual({ name: 'spot.obj', vertexCount: 2930, triangleCount: 5856 });
  expect(state.cage).toEqual({ name: 'spot_cage200.obj', vertexCount: 102, triangleCount: 200, source: 'sample' });
  expect(state.busy).toBe(false);
  expect(state.error).toBeNull();

  // The mesh shown at rest is W·cage: it reproduces the file's vertices (linear precision).
  const mesh = await positions(page, 'mesh');
  expect(mesh).toHaveLength(3 * 2930);
  expect(mesh.every(Number.isFinite)).toBe(true);

  // Something is drawn: the mesh covers a good part of the view, the status line reports timings.
  await expect.poll(() => nonBackgroundFraction(page)).toBeGreaterThan(0.05);
  await expect(page.locator('#status')).toContainText(/bound 2930×102\b.* in \d+/);
  // …and the action's peak memory, part by part (web/app/memory_meter.ts).
  await expect(page.locator('#status')).toContainText(/ready in [\d.]+ m?s · peak memory \d+ MiB \(page wasm \d+ MiB, worker wasm \d+( \+ \d+)* MiB, page JS \d+ MiB\)/);
  // Vertex 0 of the cage projects inside the canvas.
  const p = await page.evaluate(() => window.cageApp.project('cage', 0));
  expect(p.x).toBeGreaterThan(0);
  expect(p.y).toBeGreaterThan(0);
});
