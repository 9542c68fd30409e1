// The pointer path allocates nothing per event: hovering over the cage, dragging a cage vertex,
// turning an S-group and dragging a stretch slider with real mouse moves, while Chrome's sampling
// heap profiler records every JavaScript allocation (also those already collected) with its call
// stack. What "nothing" can mean in a sampled measurement: the profiler takes a sample about every
// 64 bytes allocated and scales it up, so 150 events that each allocated even one heap number
// (12 bytes, a boxed double) would show about 1,800 bytes; a Float32Array(3) made per event in
// onPointerMove or PoseEditor.stretchChanged was measured at 32,000–41,000 per 300 events (every
// test failed). The bound, 512 bytes per 150 events (3.4 bytes per event, the median of three
// rounds), leaves room for a one-off (a deoptimization, a first-use transition: 70–240 bytes
// seen) and catches any per-event allocation of ours.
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

/** Bytes sampled per round of 150 events at most: see the top of the file. */
const NOTHING = 512;

/**
 * Bytes sampled under `under` while `moves(round)` runs, the median of three rounds: a per-event
 * allocation shows in every round, a one-off (seen once in about ten runs: a few KB in one
 * window, likely code being reoptimized on a loaded machine) in one only. A round over the bound
 * prints its profile.
 */
async function sampled(cdp: CDPSession, moves: (round: number) => Promise<void>, under = 'onPointerMove'): Promise<number> {
  const rounds: number[] = [];
  for (let round = 0; round < 3; round++) {
    await cdp.send('HeapProfiler.startSampling', {
      samplingInterval: 64,
      includeObjectsCollectedByMajorGC: true,
      includeObjectsCollectedByMinorGC: true,
    } as never);
    await moves(round);
    const { profile } = (await cdp.send('HeapProfiler.stopSampling')) as unknown as { profile: { head: ProfileNode } };
    const bytes = bytesUnder(profile.head, under);
    if (process.env.ALLOC_DEBUG || bytes >= NOTHING) dump(profile.head, under);
    rounds.push(bytes);
  }
  console.log(JSON.stringify({ rounds }));
  return [...rounds].sort((a, b) => a - b)[1];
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
  const EVENTS = 150;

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
  // events (measured the same way); the drag then went down to 16,996 (coordinates boxed one at a
  // time into CagePose) and 6,264 (the closure context of CageInteraction.state(), allocated on
  // every call while the code that makes the picker's closures lived in the same function). Now 0.
  expect(hoverBytes).toBeLessThan(NOTHING);
  expect(dragBytes).toBeLessThan(NOTHING);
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
  const EVENTS = 150;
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
  // (boxed arguments, an iterator); 6,120 until state() stopped allocating a closure context.
  expect(turnBytes).toBeLessThan(NOTHING);
});

test('dragging a Stretch slider allocates nothing in our change handler', async ({ page }) => {
  await openApp(page);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.enable');
  const rest = await positions(page, 'mesh');
  const slider = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('.lil-slider');
  const box = (await slider.boundingBox())!;
  const y = box.y + box.height / 2;
  // The slider spans 0.25 … 4: move between about 1 and 2.5.
  const xAt = (value: number) => Math.round(box.x + ((value - 0.25) / (4 - 0.25)) * box.width);
  const EVENTS = 150;
  await page.mouse.move(xAt(1), y);
  await page.mouse.down();
  // Warm-up (see warmUp): lil-gui follows the mouse through window mousemove listeners.
  await page.evaluate(
    ({ from, to, y }) => {
      for (let i = 0; i < 20000; i++) window.dispatchEvent(new MouseEvent('mousemove', { clientX: from + (to - from) * (0.5 + 0.5 * Math.sin(i / 9)), clientY: y, buttons: 1 }));
    },
    { from: xAt(1), to: xAt(2.5), y },
  );
  const stretchBytes = await sampled(
    cdp,
    async () => {
      for (let i = 0; i < EVENTS; i++) await page.mouse.move(xAt(1.75 + 0.75 * Math.sin(i / 9)), y);
    },
    'stretchChanged',
  );
  await page.mouse.up();
  const value = Number(await page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input').inputValue());
  expect(value).not.toBe(1); // the slider did move
  await expect.poll(async () => positions(page, 'mesh')).not.toEqual(rest); // and the mesh with it

  console.log(JSON.stringify({ pointerAllocation: { events: EVENTS, stretchBytes } }));
  // 16,668 bytes per 300 events while CageInteraction.queueIdleUpdate (called per change) made
  // its callback and options object on every call. What lil-gui allocates itself (the value, the
  // field's text) is not under our handler.
  expect(stretchBytes).toBeLessThan(NOTHING);
});
