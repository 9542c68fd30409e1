// The pieces the GPU uploads of layered arrays are made of (web/app/gpu/gl_layers.ts nextPiece):
// for fast-check-chosen ranges, spanning layers, they cover the range in order, each inside one
// layer and one rectangle of it (a partial row or whole rows), and every texel i lands where
// the shaders' layered(i) reads it (written here from the formula in the file's header).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { LAYER_SIZE, LAYER_TEXELS, nextPiece } from '../../web/app/gpu/gl_layers';

/** layered(i): (i mod S, ⌊i / S⌋ mod S, ⌊i / S²⌋). */
const layered = (i: number) => [i % LAYER_SIZE, Math.floor(i / LAYER_SIZE) % LAYER_SIZE, Math.floor(i / LAYER_TEXELS)];

describe('nextPiece', () => {
  it('covers a range piece by piece where layered(i) reads each texel', () => {
    const piece = new Int32Array(5);
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 3 * LAYER_TEXELS }), fc.integer({ min: 1, max: 2 * LAYER_TEXELS + 5 * LAYER_SIZE }), (first, count) => {
        let at = first, left = count, pieces = 0;
        while (left > 0) {
          const done = nextPiece(at, left, piece);
          const [x, y, layer, width, height] = piece;
          expect(done).toBe(width * height);
          expect(done).toBeGreaterThan(0);
          expect(done).toBeLessThanOrEqual(left);
          expect(x + width).toBeLessThanOrEqual(LAYER_SIZE);
          expect(y + height).toBeLessThanOrEqual(LAYER_SIZE);
          if (height > 1) expect([x, width]).toEqual([0, LAYER_SIZE]); // whole rows
          // Texel j of the piece (row-major in its rectangle) is texel at + j of the array.
          for (const j of [0, width - 1, done - width, done - 1]) expect([x + (j % width), y + Math.floor(j / width), layer]).toEqual(layered(at + j));
          at += done;
          left -= done;
          pieces++;
        }
        expect(at).toBe(first + count);
        // At most a partial row at each end and one rectangle per layer touched, plus one per layer boundary.
        expect(pieces).toBeLessThanOrEqual(3 * (Math.floor((first + count - 1) / LAYER_TEXELS) - Math.floor(first / LAYER_TEXELS) + 1));
      }),
      { numRuns: 300 },
    );
  });
});
