// A user's cage is checked before it replaces anything: a flat one (no volume, faces without
// area) is refused with the reason; vertices in no face are reported. Files arrive by real drops.
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { appState, openApp, positions } from './support/page';
import { dropBytes, fixture } from './support/files';

/** A tetrahedron around spot whose fourth vertex lies on an edge: closed, manifold, flat. */
const FLAT_CAGE = ['v -2 -2 -2', 'v 2 -2 -2', 'v -2 2 -2', 'v 0 -2 -2', 'f 1 3 2', 'f 1 2 4', 'f 2 3 4', 'f 3 1 4', ''].join('\n');

async function dropCage(page: import('@playwright/test').Page, name: string, text: string) {
  await dropBytes(page, name, Buffer.from(text));
  await page.locator('dialog button[data-role="cage"]').click();
}

test('a flat cage is refused with the reason; the mesh and cage shown stay', async ({ page }) => {
  await openApp(page);
  const mesh = await positions(page, 'mesh');
  await dropCage(page, 'flat.obj', FLAT_CAGE);
  await expect(page.locator('#message')).toContainText(
    'flat.obj encloses no volume (it is flat), and 1 of its faces have no area (their corners lie on one line), so it cannot be a cage.',
  );
  await expect.poll(async () => (await appState(page)).busy).toBe(false);
  const state = await appState(page);
  expect(state.cage).toMatchObject({ name: 'spot_cage200.obj', source: 'sample' });
  expect(await positions(page, 'mesh')).toEqual(mesh);
  await expect(page.locator('.cage-report')).not.toContainText('flat.obj');
});

test('a cage with a vertex in no face is used, and the vertex is reported', async ({ page }) => {
  await openApp(page);
  const text = readFileSync(fixture('spot_cage200.obj'), 'utf8').trimEnd() + '\nv 3 3 3\n';
  await dropCage(page, 'extra_vertex.obj', text);
  await page.waitForFunction(() => window.cageApp.state().cage?.name === 'extra_vertex.obj');
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).cage).toMatchObject({ vertexCount: 103, triangleCount: 200, source: 'file' });
  await expect(page.locator('#message')).toContainText('1 vertex of the cage extra_vertex.obj belongs to no face: it can be dragged but moves nothing.');
  await expect(page.locator('.cage-report')).toContainText('103 vertices, 200 triangles (1 in no face)');
});
