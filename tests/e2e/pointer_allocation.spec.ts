// The pointer path allocates nothing per event: hovering over the cage and dragging a cage
// vertex with real mouse moves, while Chrome's sampling heap profiler records every JavaScript
// allocation (also those already collected) with its call stack. Bytes allocated under the
// pointermove listener must stay far below one small object per event.
import { expect, test, type CDPSession, type Page } from '@playwright/test';
import { openApp, positions } from './support/page';
import { clickableVertices, projectCage, view } from './support/cage_gestures';

interface ProfileNode {
  callFrame: { functionName: string };
  selfSize: number;
  children: ProfileNode[];
}

/** Bytes sampled in (and under) functions named `name`. */
function bytesUnder(node: ProfileNode, name: string, inside = false): number {
  const here = inside || node.callFrame.functionName === name;
  return (here ? node.selfSize : 0) + node.children.reduce((sum, child) => sum + bytesUnder(child, name, here), 0);
}

async function sampled(cdp: CDPSession, moves: () => Promise<void>): Promise<number> {
  await cdp.send('HeapProfiler.startSampling', {
    samplingInterval: 64,
    includeObjectsCollectedByMajorGC: true,
    includeObjectsCollectedByMinorGC: true,
  } as never);
  await moves();
  const { profile } = (await cdp.send('HeapProfiler.stopSampling')) as unknown as { profile: { head: ProfileNode } };
  if (process.env.ALLOC_DEBUG) dump(profile.head, 'onPointerMove');
  return bytesUnder(profile.head, 'onPointerMove');
}

function dump(node: ProfileNode, name: string, inside = false, depth = 0): void {
  const here = inside || node.callFrame.functionName === name;
  const total = bytesUnder(node, '', here);
  if (here && total > 0) console.log(' '.repeat(depth) + (node.callFrame.functionName || '(anon)') + ' ' + node.selfSize + ' / ' + total + ' ' + JSON.stringify(node.callFrame));
  for (const c of node.children) dump(c, name, here, here ? depth + 1 : depth);
}

/**
 * Runs the listener often enough for V8 to optimize it (unoptimized code boxes every double it
 * computes, which would be counted as allocations). Only the warm-up uses synthetic events; what
 * is measured comes from the real mouse.
 */
async function warmUp(page: Page, x: number, y: number, pressed: boolean) {
  await page.evaluate(
    ({ x, y, pressed }) => {
      const canvas = document.querySelector('#viewport canvas')!;
      for (let i = 0; i < 20000; i++) {
        const init = { clientX: x + 25 * Math.sin(i / 9), clientY: y + 25 * Math.cos(i / 13), pointerId: 1, isPrimary: true, buttons: pressed ? 1 : 0, bubbles: true };
        canvas.dispatchEvent(new PointerEvent('pointermove', init));
      }
    },
    { x, y, pressed },
  );
}

test('hover and drag moves allocate nothing in the pointermove listener', async ({ page }) => {
  await openApp(page);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.enable');
  const cage = await positions(page, 'cage');
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const size = page.viewportSize()!;
  const v = clickableVertices(cage, screen, eye, size.width, size.height)[0];
  const x = Math.round(screen[v].x), y = Math.round(screen[v].y);
  const EVENTS = 300;

  // Hover: the pointer passes over cage markers (the cursor changes); warm up once first.
  const hover = async () => {
    for (let i = 0; i < EVENTS; i++) await page.mouse.move(Math.round(x + 30 * Math.sin(i / 7)), Math.round(y + 30 * Math.cos(i / 11)));
  };
  await warmUp(page, x, y, false);
  const hoverBytes = await sampled(cdp, hover);

  // Drag one cage vertex back and forth.
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 0; i < 20; i++) await page.mouse.move(x + i, y); // past the drag threshold
  await warmUp(page, x + 20, y, true);
  const dragBytes = await sampled(cdp, async () => {
    for (let i = 0; i < EVENTS; i++) await page.mouse.move(Math.round(x + 20 + 25 * Math.sin(i / 9)), Math.round(y + 25 * Math.cos(i / 13)));
  });
  await page.mouse.up();
  expect(await positions(page, 'cage')).not.toEqual(cage); // the drag did move the cage

  console.log(JSON.stringify({ pointerAllocation: { events: EVENTS, hoverBytes, dragBytes } }));
  // Before the pointer path reused its buffers: hover 129,504 bytes, drag 303,284 bytes for 300
  // events (measured the same way). Hover now samples nothing. The drag path sampled about 55
  // bytes per event until the dragged coordinates stopped being passed to CagePose one double
  // at a time (each boxed into a heap number); it now samples about 22 bytes per event (one or
  // two heap numbers, under three.js's ray set-up as far as the profile tells), so the bound of
  // 40 bytes per event catches any per-event array, object or boxed coordinate of ours.
  expect(hoverBytes).toBeLessThan(1024);
  expect(dragBytes).toBeLessThan(40 * EVENTS);
});

test('an S-drag (turning a group about the joint) allocates nothing in the pointermove listener', async ({ page }) => {
  await openApp(page);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.enable');
  const cage = await positions(page, 'cage');
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const size = page.viewportSize()!;
  const clickable = clickableVertices(cage, screen, eye, size.width, size.height);
  const c = clickable[0];
  const j = clickable.find((k) => Math.hypot(screen[k].x - screen[c].x, screen[k].y - screen[c].y) >= 90);
  expect(j).toBeDefined();
  const EVENTS = 300;
  const x = Math.round(screen[c].x), y = Math.round(screen[c].y);
  await page.keyboard.down('j');
  await page.mouse.click(Math.round(screen[j!].x), Math.round(screen[j!].y));
  await page.keyboard.up('j');
  expect(await page.evaluate(() => window.cageApp.joint())).toBe(j);

  await page.keyboard.down('s');
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 0; i < 20; i++) await page.mouse.move(x + i, y); // past the drag threshold
  await warmUp(page, x + 20, y, true);
  const turnBytes = await sampled(cdp, async () => {
    for (let i = 0; i < EVENTS; i++) await page.mouse.move(Math.round(x + 20 + 25 * Math.sin(i / 9)), Math.round(y + 25 * Math.cos(i / 13)));
  });
  await page.mouse.up();
  await page.keyboard.up('s');
  expect((await page.evaluate(() => window.cageApp.selection())).length).toBeGreaterThan(0); // a group was turned
  expect(await positions(page, 'cage')).not.toEqual(cage);

  console.log(JSON.stringify({ pointerAllocation: { events: EVENTS, turnBytes } }));
  // 34,040 bytes per 300 events while drag_rotation.ts used Math.hypot and array destructuring
  // (boxed arguments, an iterator); about 6,300 since, the same residue as the plain drag.
  expect(turnBytes).toBeLessThan(40 * EVENTS);
});
