import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CagePose } from '../../web/app/cage_pose';
import { applyStretch } from '../../web/core/animation/cage_stretch';

const coordinate = fc.double({ min: -10, max: 10, noNaN: true });
const factor = fc.double({ min: 0.25, max: 4, noNaN: true });

describe('CagePose.setDisplayedMany', () => {
  it('moves the listed vertices exactly as setDisplayed does one by one, under any stretch', () => {
    fc.assert(
      fc.property(
        fc.array(coordinate, { minLength: 12, maxLength: 12 }),
        fc.tuple(factor, factor, factor),
        fc.uniqueArray(fc.integer({ min: 0, max: 3 }), { minLength: 1, maxLength: 4 }),
        fc.array(coordinate, { minLength: 12, maxLength: 12 }),
        (rest, stretch, indices, targets) => {
          const one = new CagePose(new Float64Array(rest)), many = new CagePose(new Float64Array(rest));
          one.stretch = [...stretch];
          many.stretch = [...stretch];
          const values = new Float64Array(targets.slice(0, 3 * indices.length));
          indices.forEach((v, i) => one.setDisplayed(v, values[3 * i], values[3 * i + 1], values[3 * i + 2]));
          many.setDisplayedMany(indices, values);
          expect(Array.from(many.display)).toEqual(Array.from(one.display));
          expect(Array.from(many.pose)).toEqual(Array.from(one.pose));
          // Independent check: stretching the pose again gives the displayed positions.
          const again = new Float64Array(12);
          applyStretch(many.pose, many.barycentre, many.stretch, again);
          indices.forEach((v, i) => {
            for (let k = 0; k < 3; k++) expect(again[3 * v + k]).toBeCloseTo(values[3 * i + k], 9);
          });
        },
      ),
    );
  });
});
