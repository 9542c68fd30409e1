// The Stretch x slider with real input (typing into its number field, dragging the slider): the
// mesh becomes b + s(v − b) along x about the rest cage's barycentre b (MVC reproduce affine
// maps), and undo restores the exact previous positions.
import { expect, test, type Page } from '@playwright/test';
import { openApp, positions } from './support/page';
import { diagonal } from './support/cage_gestures';

function controller(page: Page, name: string) {
  return page.locator('.lil-controller', { hasText: name });
}

/** Largest deviation of `mesh` from the rest mesh stretched by `s` along x about b. */
function stretchError(mesh: number[], rest: number[], bx: number, s: number): number {
  let worst = 0;
  for (let i = 0; i < rest.length; i++) {
    const expected = i % 3 === 0 ? bx + s * (rest[i] - bx) : rest[i];
    worst = Math.max(worst, Math.abs(mesh[i] - expected));
  }
  return worst;
}

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('typing a Stretch x factor stretches the mesh about the cage barycentre; undo restores it exactly', async ({ page }) => {
  const rest = await positions(page, 'mesh');
  const cage = await positions(page, 'cage');
  const n = cage.length / 3;
  let bx = 0;
  for (let v = 0; v < n; v++) bx += cage[3 * v] / n;
  const diag = diagonal(rest);

  const field = controller(page, 'Stretch x').locator('input');
  await field.click();
  await field.press('Control+a');
  await field.pressSequentially('1.5');
  await field.press('Enter');
  await expect.poll(async () => stretchError(await positions(page, 'mesh'), rest, bx, 1.5)).toBeLessThan(1e-4 * diag);
  // Not trivially equal: the mesh did widen.
  expect(stretchError(await positions(page, 'mesh'), rest, bx, 1)).toBeGreaterThan(0.05 * diag);

  await page.keyboard.press('Control+z');
  expect(await positions(page, 'mesh')).toEqual(rest);
  expect(await positions(page, 'cage')).toEqual(cage);
  await expect.poll(async () => Number(await field.inputValue())).toBe(1);
  await page.keyboard.press('Control+Shift+z');
  expect(stretchError(await positions(page, 'mesh'), rest, bx, 1.5)).toBeLessThan(1e-4 * diag);
  await expect.poll(async () => Number(await field.inputValue())).toBe(1.5);
});

test('dragging the Stretch x slider is one undoable edit', async ({ page }) => {
  const rest = await positions(page, 'mesh');
  const cage = await positions(page, 'cage');
  const n = cage.length / 3;
  let bx = 0;
  for (let v = 0; v < n; v++) bx += cage[3 * v] / n;
  const diag = diagonal(rest);

  const slider = controller(page, 'Stretch x').locator('.lil-slider');
  const box = (await slider.boundingBox())!;
  // The slider spans 0.25 … 4; drag its handle from 1 to about 2.5.
  const xAt = (value: number) => box.x + ((value - 0.25) / (4 - 0.25)) * box.width;
  await page.mouse.move(xAt(1), box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(xAt(1.8), box.y + box.height / 2, { steps: 4 });
  await page.mouse.move(xAt(2.5), box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();

  const value = Number(await controller(page, 'Stretch x').locator('input').inputValue());
  // The release says what was done (the line no longer shows the previous edit's note).
  await expect(page.locator('#status')).toContainText(`Stretch x ×${value} (Ctrl+Z to undo).`);
  expect(value).toBeGreaterThan(2);
  expect(value).toBeLessThan(3);
  expect(stretchError(await positions(page, 'mesh'), rest, bx, value)).toBeLessThan(1e-4 * diag);

  // One drag with many intermediate values is one undo step back to the rest pose.
  await page.keyboard.press('Control+z');
  expect(await positions(page, 'mesh')).toEqual(rest);
  await expect.poll(async () => Number(await controller(page, 'Stretch x').locator('input').inputValue())).toBe(1);
  await page.keyboard.press('Control+z');
  expect(await positions(page, 'mesh')).toEqual(rest);
  await expect(page.locator('#status')).toContainText('Nothing to undo');
});

test('while the slider moves the mesh is a scale of the mesh it started from; the release is the full frame', async ({ page }) => {
  const rest = await positions(page, 'mesh');
  const diag = diagonal(rest);
  const field = controller(page, 'Stretch x').locator('input');
  const typeValue = async (value: number) => {
    await field.fill(String(value));
    await field.press('Enter');
  };
  const slider = controller(page, 'Stretch x').locator('.lil-slider');
  const box = (await slider.boundingBox())!;
  const xAt = (value: number) => box.x + ((value - 0.25) / (4 - 0.25)) * box.width;
  await page.mouse.move(xAt(1), box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(xAt(1.9), box.y + box.height / 2, { steps: 4 });
  // Mid-drag: the frame the page shows (stretch_preview.ts), at the slider's value now.
  const midValue = Number(await field.inputValue());
  const preview = await positions(page, 'mesh');
  await page.mouse.move(xAt(2.6), box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  const value = Number(await field.inputValue());
  expect(midValue).toBeGreaterThan(1.3);
  expect(value).toBeGreaterThan(midValue);
  const released = await positions(page, 'mesh');

  // The release is the full frame: the same value reached by typing (1 first, so the mesh
  // really is recomputed) gives the same bits.
  await typeValue(1);
  await typeValue(value);
  expect(await positions(page, 'mesh')).toEqual(released);
  // The mid-drag frame was the scaled mesh, not the full frame: rounding apart, no more.
  await typeValue(midValue);
  const full = await positions(page, 'mesh');
  let apart = 0;
  for (let i = 0; i < full.length; i++) apart = Math.max(apart, Math.abs(full[i] - preview[i]));
  console.log(JSON.stringify({ stretchPreview: { midValue, apartOverDiagonal: apart / diag } }));
  expect(apart).toBeGreaterThan(0);
  expect(apart).toBeLessThan(1e-5 * diag);
});
