// Shared steps for browser tests: open the app, wait for it, read its state through the hook.
import { expect, type Page } from '@playwright/test';
import { encodeShareLink } from '../../../web/core/share_link';

export async function openApp(page: Page, query = ''): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/' + query);
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  expect(errors, 'uncaught page errors').toEqual([]);
}

/** Waits until the page's hook answers and nothing is busy (after a load or a reload). */
export async function appStarted(page: Page): Promise<void> {
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  await expect.poll(async () => (await appState(page)).busy).toBe(false);
}

/**
 * The CPU frame path as the page names it (framePath(), the playback readout): its core's
 * threads, one per core (at most 8) where the page is cross-origin isolated, else one
 * (web/core/wasm_module.ts).
 */
export async function cpuFramePath(page: Page): Promise<string> {
  const threads = await page.evaluate(() => (crossOriginIsolated ? Math.min(8, navigator.hardwareConcurrency || 2) : 1));
  return threads === 1 ? 'CPU, 1 thread' : `CPU, ${threads} threads`;
}

/** The panel's Stretch x number field. */
export function stretchInput(page: Page) {
  return page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
}

/** Types a Stretch x factor as a user would and waits until the page is idle again. */
export async function stretchX(page: Page, value: string): Promise<void> {
  await stretchInput(page).fill(value);
  await stretchInput(page).press('Enter');
  await expect.poll(async () => (await appState(page)).busy).toBe(false);
}

export function appState(page: Page) {
  return page.evaluate(() => window.cageApp.state());
}

export async function positions(page: Page, kind: 'mesh' | 'cage'): Promise<number[]> {
  return page.evaluate((k) => Array.from(k === 'mesh' ? window.cageApp.meshPositions() : window.cageApp.cagePositions()), kind);
}

/** The view's canvas after two more frames: RGBA bytes of every pixel, row by row. */
export async function canvasPixels(page: Page): Promise<Uint8Array> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const base64 = await page.evaluate(() => {
    const source = document.querySelector('#viewport canvas') as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const context = copy.getContext('2d')!;
    context.drawImage(source, 0, 0);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    let text = '';
    for (let i = 0; i < data.length; i += 0x8000) text += String.fromCharCode(...data.subarray(i, i + 0x8000));
    return btoa(text);
  });
  return new Uint8Array(Buffer.from(base64, 'base64'));
}

/** Whether pixel `i` (its byte offset) of `data` has the background colour (the first pixel's, within 24 summed levels). */
export function isBackground(data: Uint8Array, i: number): boolean {
  return Math.abs(data[i] - data[0]) + Math.abs(data[i + 1] - data[1]) + Math.abs(data[i + 2] - data[2]) <= 24;
}

/** Fraction of canvas pixels that differ from the background colour. */
export async function nonBackgroundFraction(page: Page): Promise<number> {
  const data = await canvasPixels(page);
  let differing = 0;
  for (let i = 0; i < data.length; i += 4) if (!isBackground(data, i)) differing++;
  return differing / (data.length / 4);
}

/** Makes every worker stall for `ms` on each progress message, so a click lands mid-binding. */
export async function slowWorkerProgress(page: Page, ms = 300): Promise<void> {
  for (const worker of page.workers()) {
    await worker.evaluate((ms) => {
      const post = self.postMessage.bind(self);
      (self as unknown as { postMessage: unknown }).postMessage = (message: { type: string }, transfer?: Transferable[]) => {
        if (message.type === 'progress') {
          const until = performance.now() + ms;
          while (performance.now() < until);
        }
        post(message, transfer ?? []);
      };
    }, ms);
  }
}

/** A link (fragment) whose mesh is a local file the page must ask for, with the sample Spot's cage at `cage`. */
export function linkNamingFile(name: string, sha256: string, cage: Float64Array): Promise<string> {
  return encodeShareLink({
    version: 1,
    mesh: { kind: 'file', name, sha256 },
    cage: { kind: 'sample', id: 'spot' },
    restCage: cage,
    cagePositions: cage,
    camera: { position: [0, 0, 3], target: [0, 0, 0] },
  });
}
