// The cage report in the panel: size, topology, enclosure, intersections, tightness, time per step.
import { describeCageSettings } from '../core/cage';
import type { CageDocument } from './documents';
import { formatMilliseconds } from './status_line';

export function describeCage(cage: CageDocument, meshVertices: number): string {
  const q = cage.quality;
  const lines = [
    `${cage.name} (${cage.source}${cage.settings ? ', ' + describeCageSettings(cage.settings) : ''})`,
    `${cage.positions.length / 3} vertices, ${cage.triangles.length / 3} triangles` +
      (cage.unusedVertices ? ` (${cage.unusedVertices} in no face)` : ''),
  ];
  if (q) {
    lines.push(
      `closed ${yes(q.closed)} · manifold ${yes(q.manifold)} · outward ${yes(q.outward)}`,
      `inside: ${(q.insideFraction * 100).toFixed(2)}% of ${meshVertices} mesh vertices`,
      `cage–mesh intersecting pairs: ${q.intersections}`,
      `tightness: mean distance ${q.meanDistance.toFixed(4)}, Hausdorff ${q.hausdorff.toFixed(4)} of the diagonal; volume ×${q.volumeRatio.toFixed(2)}`,
    );
  }
  if (cage.timings) {
    lines.push(
      Object.entries(cage.timings)
        .map(([step, s]) => `${step} ${formatMilliseconds(s * 1000)}`)
        .join(', '),
    );
  }
  return lines.join('\n');
}

function yes(b: boolean): string {
  return b ? 'yes' : 'NO';
}
