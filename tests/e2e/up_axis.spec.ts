// Z-up meshes stand up: the man sample (Z-up) is shown with its head above its feet; the
// Up axis menu turns the view, and the choice is remembered for that mesh. Real select input.
import { expect, test, type Page } from '@playwright/test';
import { openApp, positions } from './support/page';

/** Screen positions of the man's highest and lowest vertex along z (head and feet). */
async function headAndFeet(page: Page) {
  const mesh = await positions(page, 'mesh');
  let top = 0, bottom = 0;
  for (let v = 0; v < mesh.length / 3; v++) {
    if (mesh[3 * v + 2] > mesh[3 * top + 2]) top = v;
    if (mesh[3 * v + 2] < mesh[3 * bottom + 2]) bottom = v;
  }
  const head = await page.evaluate((i) => window.cageApp.project('mesh', i), top);
  const feet = await page.evaluate((i) => window.cageApp.project('mesh', i), bottom);
  return { head, feet };
}

function upAxisMenu(page: Page) {
  return page.locator('.lil-controller', { hasText: 'Up axis' }).locator('select');
}

test('the Z-up man opens upright; Up axis turns the view and is remembered for the mesh', async ({ page }) => {
  await openApp(page, '?sample=man');
  await expect(upAxisMenu(page).locator('option:checked')).toHaveText('Z up');
  let { head, feet } = await headAndFeet(page);
  expect(feet.y - head.y).toBeGreaterThan(200); // upright: the head is far above the feet
  expect(feet.y - head.y).toBeGreaterThan(2 * Math.abs(feet.x - head.x));

  await upAxisMenu(page).selectOption({ label: 'Y up' });
  ({ head, feet } = await headAndFeet(page));
  expect(Math.abs(feet.y - head.y)).toBeLessThan(Math.abs(feet.x - head.x) + 60); // lying down now

  // Remembered for this mesh: a fresh page of the same sample opens Y-up; another mesh does not inherit it.
  await page.goto('about:blank');
  await openApp(page, '?sample=man');
  await expect(upAxisMenu(page).locator('option:checked')).toHaveText('Y up');
  await page.locator('.lil-controller', { hasText: 'Sample' }).locator('select').selectOption({ label: 'Spot the cow (2,930 vertices)' });
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'spot.obj');
  await expect(upAxisMenu(page).locator('option:checked')).toHaveText('Y up');
  await upAxisMenu(page).selectOption({ label: 'Z up' });
  await page.locator('.lil-controller', { hasText: 'Sample' }).locator('select').selectOption({ label: 'Man (17,495 vertices)' });
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'man.obj');
  await page.evaluate(() => window.cageApp.ready());
  await expect(upAxisMenu(page).locator('option:checked')).toHaveText('Y up');
});

test('orbiting a Z-up view turns about z: the eye keeps its height, the man stays upright', async ({ page }) => {
  await openApp(page, '?sample=man');
  const before = await headAndFeet(page);
  const eye0 = (await page.evaluate(() => window.cageApp.view())).eye;
  // Drag horizontally on empty space (left edge): the camera turns about the up axis.
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  await page.mouse.move(box.x + 40, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + 40 + 20 * i, box.y + box.height / 2);
  await page.mouse.up();
  const eye1 = (await page.evaluate(() => window.cageApp.view())).eye;
  const distance = Math.hypot(...eye0);
  expect(Math.hypot(eye1[0] - eye0[0], eye1[1] - eye0[1])).toBeGreaterThan(0.2 * distance); // it turned
  expect(Math.abs(eye1[2] - eye0[2])).toBeLessThan(1e-3 * distance); // about z
  const after = await headAndFeet(page);
  expect(after.feet.y - after.head.y).toBeGreaterThan(0.8 * (before.feet.y - before.head.y));
});
