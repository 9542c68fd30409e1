// Playback frames allocate (almost) nothing: two keys on Spot play for 4 s of real time while
// Chrome's sampling heap profiler records every JavaScript allocation with its call stack.
// Measured under the deformer's flush (mesh update and normals) and under Animator.tick (the
// curve, the shown pose, the timeline strip). On both frame paths: the CPU's (the default in
// SwiftShader) and the GPU's (?frames=gpu: row vectors, two transform-feedback passes).
import { expect, test, type CDPSession } from '@playwright/test';
import { cpuFramePath, openApp, positions } from './support/page';
import { clickableVertices, projectCage, view } from './support/cage_gestures';

interface ProfileNode {
  callFrame: { functionName: string };
  selfSize: number;
  children: ProfileNode[];
}

/** Bytes allocated under a function called `name` (or `Class.name`, as minified code names methods). */
function bytesUnder(node: ProfileNode, name: string, inside = false): number {
  const f = node.callFrame.functionName;
  const here = inside || f === name || f.endsWith('.' + name);
  return (here ? node.selfSize : 0) + node.children.reduce((sum, child) => sum + bytesUnder(child, name, here), 0);
}

/** Bytes allocated under `inner` where it runs under `outer`. */
function bytesUnderBoth(node: ProfileNode, outer: string, inner: string): number {
  const f = node.callFrame.functionName;
  if (f === outer || f.endsWith('.' + outer)) return bytesUnder(node, inner);
  return node.children.reduce((sum, child) => sum + bytesUnderBoth(child, outer, inner), 0);
}

async function sample(cdp: CDPSession, during: () => Promise<void>): Promise<ProfileNode> {
  await cdp.send('HeapProfiler.startSampling', { samplingInterval: 64, includeObjectsCollectedByMajorGC: true, includeObjectsCollectedByMinorGC: true } as never);
  await during();
  return ((await cdp.send('HeapProfiler.stopSampling')) as unknown as { profile: { head: ProfileNode } }).profile.head;
}

for (const frames of ['cpu', 'gpu'] as const) test(`playback frames on the ${frames.toUpperCase()} path: the mesh update and normals allocate under 64 KB in 4 s (12 MB before), the curve and the timeline little`, async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page, `?frames=${frames}`);
  expect(await page.evaluate(() => window.cageApp.framePath())).toBe(frames === 'gpu' ? 'GPU' : await cpuFramePath(page));
  const cage = await positions(page, 'cage');
  await page.keyboard.press('k');
  const box = (await page.locator('.timeline-track').boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const size = page.viewportSize()!;
  const v = clickableVertices(cage, screen, eye, size.width, size.height)[0];
  await page.mouse.move(screen[v].x, screen[v].y);
  await page.mouse.down();
  await page.mouse.move(screen[v].x + 40, screen[v].y - 30, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.press('k');
  expect(await page.evaluate(() => window.cageApp.keys().length)).toBe(2);

  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.enable');
  await page.mouse.move(box.x + 10, box.y - 200); // off the cage: the pointer plays no part
  await page.keyboard.press(' ');
  await page.waitForTimeout(3000); // warm-up: the frame code gets compiled
  const before = await page.evaluate(() => window.cageApp.time());
  const head = await sample(cdp, () => page.waitForTimeout(4000));
  await page.keyboard.press(' ');
  expect(await page.evaluate(() => window.cageApp.time())).not.toBe(before); // it did play
  // three.js's resetState (required after the GPU path's own GL calls, once per frame) makes a
  // few small objects each time (state maps): counted apart, so the limit is on our own code.
  const reset = bytesUnderBoth(head, 'flush', 'resetState'), flush = bytesUnder(head, 'flush') - reset, tick = bytesUnder(head, 'tick');
  console.log(JSON.stringify({ playbackAllocation: { frames, seconds: 4, flushBytes: flush, resetStateBytes: reset, tickBytes: tick } }));
  // Before the normals stopped calling Math.hypot: 9–12 MB under flush in 4 s. What tick still
  // shows (tens of KB) are doubles boxed by not-yet-optimized code (the curve runs a few times
  // per frame only), not arrays or strings made per frame.
  expect(flush).toBeLessThan(64 * 1024);
  expect(reset).toBeLessThan(128 * 1024); // about 190 bytes a frame at 60 frames a second
  expect(tick).toBeLessThan(512 * 1024);
});
