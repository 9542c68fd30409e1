// The playback frame-time readout: two keys on Spot made with real input (K, a typed Stretch x,
// K), Space plays, and the status line's last line reads the frame time, the path and the rate;
// the figures are the page's own (not asserted for speed), positive and finite. Pausing and moving the view
// removes the line; the status line's other text is kept throughout.
import { expect, test } from '@playwright/test';
import { openApp } from './support/page';

const READOUT = /^Playback: ([\d.]+) ms per frame \(CPU, (?:1 thread|[2-8] threads)\)(?:, ([\d.]+) frames\/s)?$/;

test('playing shows the frame time in the status line; it goes when playback stops and the view changes', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.mouse.move(20, 20);
  await page.keyboard.press('k');
  await page.evaluate(() => window.cageApp.setTime(1));
  const field = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await field.click();
  await field.press('Control+a');
  await field.pressSequentially('1.5');
  await field.press('Enter');
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur()); // keys go to the page, not the field
  await page.keyboard.press('k');
  expect(await page.evaluate(() => window.cageApp.keys().length)).toBe(2);
  const readout = page.locator('#status [data-testid=frame-time]');
  await expect(readout).toHaveCount(0);
  const before = (await page.locator('#status').textContent()) ?? '';

  await page.keyboard.press(' ');
  await expect(readout).toHaveText(READOUT);
  // Rewritten while playing (every 500 ms), and still the same form after some frames.
  await page.waitForTimeout(1500);
  const text = (await readout.textContent())!;
  const [, ms, rate] = READOUT.exec(text)!;
  // The path named is the page's own: one thread per core where the page is isolated (vite preview).
  expect(text).toContain(`(${await page.evaluate(() => window.cageApp.framePath())})`);
  expect(Number(ms)).toBeGreaterThan(0);
  expect(Number.isFinite(Number(ms))).toBe(true);
  expect(rate).toBeDefined(); // after 1.5 s of playing there are intervals between frames
  expect(Number(rate)).toBeGreaterThan(0);
  // The steps and the note stay above it.
  expect(((await page.locator('#status').textContent()) ?? '').startsWith(before.split('\n')[0])).toBe(true);
  await page.keyboard.press(' ');
  expect(await page.evaluate(() => window.cageApp.time())).toBeGreaterThan(0);

  // The next frame drawn while not playing (an orbit) removes the line.
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  await page.mouse.move(box.x + 60, box.y + 60);
  await page.mouse.down();
  await page.mouse.move(box.x + 120, box.y + 70, { steps: 4 });
  await page.mouse.up();
  await expect(readout).toHaveCount(0);
});
