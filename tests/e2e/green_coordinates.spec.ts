// Green coordinates in the page, with real input: switching Coordinates to Green rebinds and
// keeps the pose; an S-drag of a group moves the mesh to Σφ v' + Σψ s n', recomputed here from
// the coordinates and the cage (the stretch factor and normals written independently of the
// app); the influence colours follow the selection; links and reloads keep the choice.
import { expect, test, type Page } from '@playwright/test';
import { openApp, positions, slowWorkerProgress } from './support/page';
import { greenPositions } from './support/green_positions';
import {
  at, clickableVertices, diagonal, maxAbsDiff, projectCage, readObjFaces, referenceGroup, safeOnScreen, view, type Screen,
} from './support/cage_gestures';

const WIDTH = 1100, HEIGHT = 750;
const controller = (page: Page, name: string) => page.locator('.lil-controller', { hasText: name });
const coordinates = (page: Page) => page.evaluate(() => window.cageApp.coordinates());

async function clickWithKey(page: Page, key: string, p: Screen) {
  await page.keyboard.down(key);
  await page.mouse.click(p.x, p.y);
  await page.keyboard.up(key);
}

test('Coordinates → Green rebinds keeping the pose; an S-drag moves the mesh to Σφv\' + Σψ s n\'; influence follows the selection', async ({ page }) => {
  await openApp(page);
  expect(await coordinates(page)).toBe('mvc');
  const file = readObjFaces('spot_cage200.obj');
  const rest = await positions(page, 'cage');
  expect(maxAbsDiff(rest, file.positions)).toBeLessThan(1e-6);
  const diag = diagonal(rest);

  // A stretch first, so that there is a pose to keep.
  const stretch = controller(page, 'Stretch x').locator('input');
  await stretch.fill('1.3');
  await stretch.press('Enter');
  await expect.poll(() => positions(page, 'cage').then((c) => Math.abs(c[0] - rest[0]))).toBeGreaterThan(1e-4);
  const posedCage = await positions(page, 'cage');

  await controller(page, 'Coordinates').locator('select').selectOption({ label: 'Green' });
  await expect.poll(() => coordinates(page), { timeout: 60_000 }).toBe('green');
  await page.evaluate(() => window.cageApp.ready());
  expect(await positions(page, 'cage')).toEqual(posedCage);
  const triangles = Array.from(await page.evaluate(() => window.cageApp.cageTriangles()));
  expect(maxAbsDiff(await positions(page, 'mesh'), await greenPositions(page, rest, triangles))).toBeLessThan(1e-5 * diag);

  // Influence on: nothing selected yet, every vertex has the colour of 0.
  await controller(page, 'Show influence').locator('input').check();
  const plainColors = await page.evaluate(() => Array.from(window.cageApp.meshColors() ?? []));
  expect(plainColors.length).toBe((await positions(page, 'mesh')).length);
  expect(maxAbsDiff(plainColors, plainColors.map((_, i) => plainColors[i % 3]))).toBe(0);

  // Joint and group from what is on screen (as in handles.spec.ts), then an S-drag.
  const cage = await positions(page, 'cage');
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const clickable = clickableVertices(cage, screen, eye, WIDTH, HEIGHT);
  let joint = -1, click = -1, group: number[] = [];
  search: for (const c of clickable) {
    for (const j of clickable) {
      if (j === c || Math.hypot(screen[j].x - screen[c].x, screen[j].y - screen[c].y) < 90) continue;
      const ref = referenceGroup(cage, file.triangles, j, at(cage, c));
      if (ref.group.length >= 3 && ref.group.length <= cage.length / 9 && ref.margin > 1e-4 * diag) {
        [joint, click, group] = [j, c, ref.group];
        break search;
      }
    }
  }
  expect(joint).toBeGreaterThanOrEqual(0);
  // The checkbox has the focus, and keys typed into a form field are not gestures: leave it.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const meshBeforeDrag = await positions(page, 'mesh');
  await clickWithKey(page, 'j', screen[joint]);
  expect(await page.evaluate(() => window.cageApp.joint())).toBe(joint);
  const sc = screen[click], sj = screen[joint];
  let target = { x: sj.x + 1.25 * (sc.x - sj.x), y: sj.y + 1.25 * (sc.y - sj.y) + 25 };
  if (!safeOnScreen(target, WIDTH, HEIGHT)) target = { x: sj.x + 0.8 * (sc.x - sj.x), y: sj.y + 0.8 * (sc.y - sj.y) };
  await page.keyboard.down('s');
  await page.mouse.move(sc.x, sc.y);
  await page.mouse.down();
  await page.mouse.move(target.x, target.y, { steps: 8 });
  const meshDuring = await positions(page, 'mesh');
  await page.mouse.up();
  await page.keyboard.up('s');
  expect(await page.evaluate(() => window.cageApp.selection())).toEqual(group);

  // The influence view now shows the group's φ: the colours changed, and the legend's range
  // is the group's summed φ.
  const groupColors = await page.evaluate(() => Array.from(window.cageApp.meshColors() ?? []));
  expect(maxAbsDiff(groupColors, plainColors)).toBeGreaterThan(0.05);
  await expect(page.locator('.influence-legend')).toBeVisible();
  await expect(page.locator('.influence-legend')).toContainText(`summed φ of ${group.length} selected cage vertices`);

  const moved = await positions(page, 'cage');
  expect(maxAbsDiff(moved, cage)).toBeGreaterThan(1e-3 * diag);
  const mesh = await positions(page, 'mesh');
  const expected = await greenPositions(page, rest, triangles);
  expect(maxAbsDiff(mesh, expected)).toBeLessThan(1e-5 * diag);
  expect(maxAbsDiff(meshDuring, mesh)).toBeLessThan(1e-5 * diag); // the drag frames agree too

  // Undo and redo are exact with Green as with MVC.
  await page.keyboard.press('Control+z');
  expect(await positions(page, 'mesh')).toEqual(meshBeforeDrag);
  await page.keyboard.press('Control+Shift+z');
  expect(await positions(page, 'mesh')).toEqual(mesh);

  // Esc clears the selection: the colours go back to those of an empty selection.
  await page.keyboard.press('Escape');
  await expect.poll(() => page.evaluate(() => Array.from(window.cageApp.meshColors() ?? [])).then((c) => maxAbsDiff(c, plainColors))).toBe(0);

  // The choice travels in the link and in the saved session.
  const link = await page.evaluate(() => window.cageApp.shareLink());
  await page.goto('about:blank');
  await openApp(page, link.slice(link.indexOf('#')));
  expect(await coordinates(page)).toBe('green');
  expect(maxAbsDiff(await positions(page, 'cage'), moved)).toBeLessThan(1e-5 * diag);
  expect(maxAbsDiff(await positions(page, 'mesh'), mesh)).toBeLessThan(1e-4 * diag);
  await page.waitForTimeout(1000); // saved 400 ms after the last change
  await openApp(page);
  expect(await coordinates(page)).toBe('green');
  await expect(controller(page, 'Coordinates').locator('select')).toHaveValue('Green');
});

test('cancelling the switch to Green keeps mean value coordinates, the mesh and the pose', async ({ page }) => {
  await openApp(page, '?sample=man');
  const mesh = await positions(page, 'mesh');
  await slowWorkerProgress(page);
  await controller(page, 'Coordinates').locator('select').selectOption({ label: 'Green' });
  await expect(page.locator('#status')).toContainText('Binding');
  await page.locator('#cancel').click();
  await expect(page.locator('#status')).toContainText('cancelled');
  await expect(page.locator('#cancel')).toBeHidden();
  expect(await coordinates(page)).toBe('mvc');
  await expect(controller(page, 'Coordinates').locator('select')).toHaveValue('mean value');
  expect(await positions(page, 'mesh')).toEqual(mesh);
  expect((await page.evaluate(() => window.cageApp.state())).error).toBeNull();
});
