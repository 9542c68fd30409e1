// The fixed16 store's row order (web/core/row_pairing.ts) on the fixture cages: a permutation of
// the rows whose pairs are edge-adjacent vertices (and, for Green, faces sharing an edge) for
// nearly all of them, with the face pairs starting at an even position.
import { describe, expect, it } from 'vitest';
import { adjacentPairCount, pairedRowOrder } from '../../web/core/row_pairing';
import { fixturePath } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

describe.each(['spot_cage200', 'man_cage320', 'bunny_cage200', 'camel_lazycage500'])('pairedRowOrder on %s', (name) => {
  const cage = readMeshFile(fixturePath(name + '.obj'));
  const c = cage.positions.length / 3, t = cage.triangles.length / 3;

  it.each([false, true])('is a permutation whose pairs are nearly all adjacent (with faces: %s)', (withFaces) => {
    const order = pairedRowOrder(c, cage.triangles, withFaces);
    const rows = withFaces ? c + t : c;
    expect([...order].sort((a, b) => a - b)).toEqual(Array.from({ length: rows }, (_, i) => i));
    const pairs = Math.floor(rows / 2), adjacent = adjacentPairCount(order, c, cage.triangles);
    console.log(`${name}${withFaces ? ' (φ and ψ rows)' : ''}: ${adjacent} of ${pairs} row pairs adjacent`);
    expect(adjacent / pairs).toBeGreaterThan(0.9);
    if (withFaces) {
      // No pair mixes a vertex row with a face row, except a single vertex left for the end.
      let mixed = 0;
      for (let q = 0; 2 * q + 1 < rows; q++) if ((order[2 * q] < c) !== (order[2 * q + 1] < c)) mixed++;
      expect(mixed).toBeLessThanOrEqual(1);
    }
  });
});
