// Σ φ v' + Σ ψ s n' recomputed in the page from the hook's coordinates and the cage, with the
// stretch factor and normals written here independently of the app (Lipman et al. 2008).
import type { Page } from '@playwright/test';

/** Σ φ v' + Σ ψ s n' for every mesh vertex, in double, from the hook's coordinates and the cage. */
export async function greenPositions(page: Page, rest: number[], triangles: number[]): Promise<number[]> {
  return page.evaluate(({ rest, triangles }) => {
    const data = window.cageApp.coordinateValues()!;
    if (data.kind !== 'green') throw new Error('not bound with Green coordinates');
    const cage = Array.from(window.cageApp.cagePositions());
    const c = cage.length / 3, t = triangles.length / 3, n = data.values.length / data.rows;
    if (data.rows !== c + t) throw new Error('unexpected row count');
    const sub = (p: number[], i: number, j: number) => [0, 1, 2].map((k) => p[3 * i + k] - p[3 * j + k]);
    const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    // Outward: the app shows cages wound outward; check it by the signed volume.
    let volume = 0;
    for (let f = 0; f < t; f++) volume += dot(rest.slice(3 * triangles[3 * f], 3 * triangles[3 * f] + 3), cross(sub(rest, triangles[3 * f + 1], triangles[3 * f]), sub(rest, triangles[3 * f + 2], triangles[3 * f])));
    const sign = volume > 0 ? 1 : -1;
    const faceVectors: number[][] = [];
    for (let f = 0; f < t; f++) {
      const [a, b, cc] = [triangles[3 * f], triangles[3 * f + 1], triangles[3 * f + 2]];
      const u = sub(rest, b, a), v = sub(rest, cc, a), u2 = sub(cage, b, a), v2 = sub(cage, cc, a);
      const area = Math.hypot(...cross(u, v)) / 2;
      // Lipman et al. 2008: s = sqrt(|u'|²|v|² − 2(u'·v')(u·v) + |v'|²|u|²) / (sqrt(8) area)
      const s = Math.sqrt(dot(u2, u2) * dot(v, v) - 2 * dot(u2, v2) * dot(u, v) + dot(v2, v2) * dot(u, u)) / (Math.sqrt(8) * area);
      const normal = cross(u2, v2);
      const length = Math.hypot(...normal);
      faceVectors.push(normal.map((x) => (sign * s * x) / length));
    }
    const out = new Array(3 * n).fill(0);
    for (let r = 0; r < c + t; r++) {
      const vector = r < c ? cage.slice(3 * r, 3 * r + 3) : faceVectors[r - c];
      for (let p = 0; p < n; p++) {
        const w = data.values[r * n + p];
        out[3 * p] += w * vector[0];
        out[3 * p + 1] += w * vector[1];
        out[3 * p + 2] += w * vector[2];
      }
    }
    return out;
  }, { rest, triangles });
}
