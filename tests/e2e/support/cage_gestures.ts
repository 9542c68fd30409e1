// Helpers for the handle and stretch browser tests: the sample cage's topology (read from the
// served file, not from the app), an independent group computation, vector maths, and choosing
// cage vertices that are safe to click (in front, on screen, away from the panels).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';

export type V3 = [number, number, number];

export function readObjFaces(sampleFile: string): { positions: number[]; triangles: number[] } {
  const path = fileURLToPath(new URL('../../../public/samples/' + sampleFile, import.meta.url));
  const positions: number[] = [];
  const triangles: number[] = [];
  for (const line of readFileSync(path, 'utf8').split('\n')) {
    const parts = line.trim().split(/\s+/);
    if (parts[0] === 'v') positions.push(+parts[1], +parts[2], +parts[3]);
    if (parts[0] === 'f') {
      const ids = parts.slice(1).map((p) => parseInt(p.split('/')[0], 10) - 1);
      for (let k = 1; k + 1 < ids.length; k++) triangles.push(ids[0], ids[k], ids[k + 1]);
    }
  }
  return { positions, triangles };
}

export const at = (f: ArrayLike<number>, i: number): V3 => [f[3 * i], f[3 * i + 1], f[3 * i + 2]];
export const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const add = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const scale = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const norm = (a: V3) => Math.hypot(a[0], a[1], a[2]);
export const perp = (a: V3, n: V3): V3 => sub(a, scale(n, dot(a, n)));

/** Bounding-box diagonal of #V×3 positions. */
export function diagonal(p: ArrayLike<number>): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], p[i]);
    hi[i % 3] = Math.max(hi[i % 3], p[i]);
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/**
 * Reference group (written independently of the app): breadth-first over triangle edges from the
 * vertex nearest to C_S, through vertices strictly closer to C_S than the joint.
 * @returns the group and the smallest gap between any vertex's distance to C_S and d_max
 */
export function referenceGroup(positions: ArrayLike<number>, triangles: number[], joint: number, cs: V3): { group: number[]; margin: number } {
  const n = positions.length / 3;
  const neighbours: Set<number>[] = Array.from({ length: n }, () => new Set());
  for (let t = 0; t < triangles.length; t += 3)
    for (let k = 0; k < 3; k++) {
      const a = triangles[t + k], b = triangles[t + ((k + 1) % 3)];
      neighbours[a].add(b);
      neighbours[b].add(a);
    }
  const d = (v: number) => norm(sub(at(positions, v), cs));
  const dMax = d(joint);
  let start = 0;
  for (let v = 1; v < n; v++) if (d(v) < d(start)) start = v;
  let margin = Infinity;
  for (let v = 0; v < n; v++) if (v !== joint) margin = Math.min(margin, Math.abs(d(v) - dMax));
  const group = new Set<number>();
  const queue = d(start) < dMax && start !== joint ? [start] : [];
  for (const v of queue) group.add(v);
  while (queue.length) {
    const v = queue.shift()!;
    for (const u of neighbours[v]) if (!group.has(u) && u !== joint && d(u) < dMax) {
      group.add(u);
      queue.push(u);
    }
  }
  return { group: [...group].sort((a, b) => a - b), margin };
}

export interface Screen {
  x: number;
  y: number;
}

export async function projectCage(page: Page): Promise<Screen[]> {
  return page.evaluate(() => {
    const n = window.cageApp.state().cage!.vertexCount;
    return Array.from({ length: n }, (_, i) => window.cageApp.project('cage', i));
  });
}

export async function view(page: Page): Promise<{ eye: V3; direction: V3 }> {
  return page.evaluate(() => window.cageApp.view());
}

/** Inside the canvas and clear of the toolbar (top left), the panel (right) and the status line (bottom). */
export function safeOnScreen(p: Screen, width: number, height: number): boolean {
  return p.x > 90 && p.x < width - 300 && p.y > 70 && p.y < height - 90;
}

/**
 * Cage vertices that a click at their projection picks unambiguously: on the camera side of the
 * cage (so the mesh cannot hide them), on screen, and with no other projection within 6 px.
 */
export function clickableVertices(cage: ArrayLike<number>, screen: Screen[], eye: V3, width: number, height: number): number[] {
  const n = screen.length;
  let centre: V3 = [0, 0, 0];
  for (let v = 0; v < n; v++) centre = add(centre, scale(at(cage, v), 1 / n));
  const centreDistance = norm(sub(centre, eye));
  const out: number[] = [];
  for (let v = 0; v < n; v++) {
    if (!safeOnScreen(screen[v], width, height)) continue;
    if (norm(sub(at(cage, v), eye)) > centreDistance) continue;
    let crowded = false;
    for (let u = 0; u < n && !crowded; u++) crowded = u !== v && Math.hypot(screen[u].x - screen[v].x, screen[u].y - screen[v].y) < 6;
    if (!crowded) out.push(v);
  }
  return out.sort((a, b) => norm(sub(at(cage, a), eye)) - norm(sub(at(cage, b), eye)));
}

/**
 * Drags the first clickable cage vertex by (dx, dy) pixels with the mouse, in eight steps, on a
 * width × height view; returns its index. What it moves is what the page edits (the pose, or
 * the rest cage in edit cage mode).
 */
export async function dragCageVertex(page: Page, dx: number, dy: number, width = 1100, height = 750): Promise<number> {
  const cage = await page.evaluate(() => Array.from(window.cageApp.cagePositions()));
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const v = clickableVertices(cage, screen, eye, width, height)[0];
  const p = screen[v];
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(p.x + (dx * i) / 8, p.y + (dy * i) / 8);
  await page.mouse.up();
  return v;
}
