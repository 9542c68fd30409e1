// Shared steps of the GPU frames browser tests (gpu_frames.spec.ts, gpu_frames_stores.spec.ts):
// opening a sample with two keys made by real input, the expected mesh at a time computed in
// Node, and the comparison of normals and pictures.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, type Page } from '@playwright/test';
import { cpuFramePath, openApp } from './page';
import { clickableVertices, projectCage, view } from './cage_gestures';

export const sample = (f: string) => fileURLToPath(new URL('../../../public/samples/' + f, import.meta.url));
export const sampleBytes = (f: string) => readFileSync(sample(f));
export const coreWasm = () => readFileSync(fileURLToPath(new URL('../../../web/core/generated/cagedeform_core.wasm', import.meta.url)));
/** Times between the keys (0 s and 2 s) the tests compare at. */
export const TIMES = [0.3, 0.7, 1, 1.37, 1.85];

export interface Binding {
  /** The Coordinates menu's entry (MVC is what a sample opens with). */
  coordinates: 'MVC' | 'Green';
  /** The Precision menu's label. */
  precision: 'fixed16 (2 bytes)' | 'float16 (2 bytes)' | 'float32 (4 bytes)';
}

const controller = (page: Page, name: string) => page.locator('.lil-controller', { hasText: name });

/**
 * Opens `sampleId` on `frames` bound as `binding`, then makes two keys: the rest pose at 0 s,
 * and at 2 s the cage stretched along x by the Stretch x field and one vertex dragged with the
 * mouse. Returns the rest mesh shown before them.
 */
export async function openWithTwoKeys(page: Page, sampleId: string, frames: 'gpu' | 'cpu', binding: Binding): Promise<number[]> {
  await openApp(page, `?sample=${sampleId}&frames=${frames}`);
  if (binding.coordinates === 'Green') {
    await controller(page, 'Coordinates').locator('select').selectOption({ label: 'Green' });
    await page.waitForFunction(() => window.cageApp.coordinates() === 'green' && !window.cageApp.state().busy);
  }
  const store = binding.precision.split(' ')[0];
  await controller(page, 'Precision').locator('select').selectOption({ label: binding.precision });
  await page.waitForFunction((s) => window.cageApp.weightStore() === s && !window.cageApp.state().busy, store);
  expect(await page.evaluate(() => window.cageApp.framePath())).toBe(frames === 'gpu' ? 'GPU' : await cpuFramePath(page));
  const rest = await page.evaluate(() => Array.from(window.cageApp.meshPositions()));
  await page.mouse.move(20, 20);
  await page.keyboard.press('k');
  await page.evaluate(() => window.cageApp.setTime(2));
  const field = controller(page, 'Stretch x').locator('input');
  await field.click();
  await field.press('Control+a');
  await field.pressSequentially('1.5');
  await field.press('Enter');
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const shown = await page.evaluate(() => Array.from(window.cageApp.cagePositions()));
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const size = page.viewportSize()!;
  const v = clickableVertices(shown, screen, eye, size.width, size.height)[0];
  await page.mouse.move(screen[v].x, screen[v].y);
  await page.mouse.down();
  await page.mouse.move(screen[v].x + 50, screen[v].y - 35, { steps: 4 });
  await page.mouse.up();
  await page.mouse.move(20, 20);
  await page.keyboard.press('k');
  expect(await page.evaluate(() => window.cageApp.keys().length)).toBe(2);
  return rest;
}

/** Plays to `t`; the mesh (read back from the GPU on GPU frames), its normals and the cage shown. */
export async function frameAt(page: Page, t: number): Promise<{ positions: number[]; normals: number[]; cage: number[]; path: string | null }> {
  await page.evaluate((time) => window.cageApp.setTime(time), t);
  return page.evaluate(() => ({
    positions: Array.from(window.cageApp.meshPositions()),
    normals: Array.from(window.cageApp.meshNormals()),
    cage: Array.from(window.cageApp.cagePositions()),
    path: window.cageApp.framePath(),
  }));
}

/** The largest angle (radians) between corresponding unit normals; a zero normal against a non-zero one counts as π. */
export function maxNormalAngle(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let worst = 0;
  for (let i = 0; i < a.length; i += 3) {
    const [ax, ay, az, bx, by, bz] = [a[i], a[i + 1], a[i + 2], b[i], b[i + 1], b[i + 2]];
    const la = Math.hypot(ax, ay, az), lb = Math.hypot(bx, by, bz);
    if (la === 0 || lb === 0) {
      if (la !== lb) worst = Math.PI;
      continue;
    }
    const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    worst = Math.max(worst, Math.atan2(Math.hypot(cx, cy, cz), ax * bx + ay * by + az * bz));
  }
  return worst;
}
