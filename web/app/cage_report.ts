// The cage report in the panel: size, topology, enclosure, intersections, tightness, time per step.
import type { GltfLayout } from '../core/mesh_types';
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

/** Warnings worth a banner when `cage` is shown: mesh vertices outside it, vertices on no face. */
export function cageWarnings(cage: CageDocument, meshVertices: number): string[] {
  const warnings: string[] = [];
  const outside = Math.round((1 - (cage.quality?.insideFraction ?? 1)) * meshVertices);
  if (outside > 0) warnings.push(`${outside} mesh vertices lie outside the cage ${cage.name}; they still follow it, less smoothly.`);
  const unused = cage.unusedVertices ?? 0;
  if (unused > 0)
    warnings.push(
      unused === 1
        ? `1 vertex of the cage ${cage.name} belongs to no face: it can be dragged but moves nothing.`
        : `${unused} vertices of the cage ${cage.name} belong to no face: they can be dragged but move nothing.`,
    );
  return warnings;
}

/**
 * Which of a glTF's meshes the cage deforms (every mesh node of the scene: all are bound), one
 * entry per node with its number of parts (primitives); '' for a file with one part.
 */
export function describeDeformedMeshes(layout: GltfLayout | undefined): string {
  if (!layout || layout.parts.length < 2) return '';
  const nodes = new Map<number, { name: string; parts: number }>();
  for (const part of layout.parts) {
    const entry = nodes.get(part.node) ?? { name: part.name || `node ${part.node}`, parts: 0 };
    entry.parts++;
    nodes.set(part.node, entry);
  }
  const list = [...nodes.values()].map((n) => (n.parts > 1 ? `${n.name} (${n.parts} parts)` : n.name));
  return `deformed: ${list.join(', ')} (every mesh node of the scene)`;
}
