// Real file input for browser tests: a `drop` event carrying a File, as a user's drag would.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';

export function fixture(name: string): string {
  return fileURLToPath(new URL('../../fixtures/' + name, import.meta.url));
}

export async function dropFile(page: Page, path: string, name = path.split('/').pop()!): Promise<void> {
  await dropBytes(page, name, readFileSync(path));
}

/** Drops a file with these bytes on the page, as a user's drag from the desktop would. */
export async function dropBytes(page: Page, name: string, bytes: Uint8Array): Promise<void> {
  const base64 = Buffer.from(bytes).toString('base64');
  const dataTransfer = await page.evaluateHandle(
    ({ base64, name }) => {
      const binary = atob(base64);
      const bytes = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
      const transfer = new DataTransfer();
      transfer.items.add(new File([bytes], name));
      return transfer;
    },
    { base64, name },
  );
  await page.dispatchEvent('#viewport', 'dragenter', { dataTransfer });
  await page.dispatchEvent('#viewport', 'drop', { dataTransfer });
}

/**
 * Drops a file on a page that shows a mesh and answers the question the page then asks (new
 * mesh, or cage for the current one) by clicking, as a user does.
 */
export async function dropAs(page: Page, name: string, bytes: Uint8Array, role: 'mesh' | 'cage'): Promise<void> {
  await dropBytes(page, name, bytes);
  await page.locator(`dialog button[data-role="${role}"]`).click();
}

/** Largest coordinate difference between two position arrays, relative to the first's diagonal. */
export function relativeDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  let worst = 0;
  for (let i = 0; i < a.length; i++) {
    min[i % 3] = Math.min(min[i % 3], a[i]);
    max[i % 3] = Math.max(max[i % 3], a[i]);
    worst = Math.max(worst, Math.abs(a[i] - b[i]));
  }
  return worst / Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}
