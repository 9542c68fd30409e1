// Regenerates docs/screenshot.png (the README's picture) from the built site: `npm run screenshots`.
// Serves dist/ with `vite preview`, opens the `man` sample in Debian's chromium (software WebGL),
// widens it (Stretch x) through the panel as a user would, and saves the whole page.
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { preview } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const out = fileURLToPath(new URL('../docs/screenshot.png', import.meta.url));

process.chdir(root); // vite.config.ts (root 'web', outDir '../dist') is read from here
const server = await preview({ logLevel: 'warn', preview: { host: '127.0.0.1', port: 4299, strictPort: false } });
const url = server.resolvedUrls?.local[0];
if (!url) throw new Error('screenshots: vite preview gave no address');
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  await page.goto(url + '?sample=man');
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => (window as unknown as { cageApp: { ready(): Promise<void> } }).cageApp.ready());
  const field = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await field.click();
  await field.press('Control+a');
  await field.pressSequentially('1.5');
  await field.press('Enter');
  await page.waitForTimeout(1500);
  await page.screenshot({ path: out });
  console.log('screenshots: wrote ' + out);
} finally {
  await browser.close();
  await new Promise<void>((done) => server.httpServer.close(() => done()));
}
