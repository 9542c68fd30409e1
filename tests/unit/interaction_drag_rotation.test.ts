import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { dragRotationScale, inViewPlane, rotateScaleAboutJoint } from '../../web/app/interaction/drag_rotation';
import type { Vec3 } from '../../web/app/interaction/joint_group_selection';

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const vec = fc.tuple(coord, coord, coord);
const unit = vec.filter((v) => Math.hypot(...v) > 0.1).map((v) => {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l] as Vec3;
});

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a: Vec3) => Math.hypot(...a);
const at = (f: ArrayLike<number>, i: number): Vec3 => [f[3 * i], f[3 * i + 1], f[3 * i + 2]];

/** Places P on the plane through S perpendicular to n, offset by an in-plane vector. */
function onPlane(S: Vec3, n: Vec3, offset: Vec3): Vec3 {
  const o = inViewPlane(offset, n);
  return [S[0] + o[0], S[1] + o[1], S[2] + o[2]];
}

describe('dragRotationScale', () => {
  it('a quarter turn and a doubling, looking down −z', () => {
    const n: Vec3 = [0, 0, -1];
    // Looking down −z, counter-clockwise about n is clockwise as seen in the x-y plane from +z.
    const t = dragRotationScale([0, 0, 0], [1, 0, 5], [0, -2, 5], n);
    expect(t.angle).toBeCloseTo(Math.PI / 2, 12);
    expect(t.scale).toBeCloseTo(2, 12);
    const u = dragRotationScale([0, 0, 0], [1, 0, 5], [0, 2, 5], n);
    expect(u.angle).toBeCloseTo(-Math.PI / 2, 12);
  });

  it('is the identity when the pointer has not moved, or the click is on the joint axis', () => {
    expect(dragRotationScale([1, 2, 3], [4, 5, 6], [4, 5, 6], [0, 0, 1])).toEqual({ angle: 0, scale: 1 });
    expect(dragRotationScale([1, 2, 3], [1, 2, 8], [5, 5, 8], [0, 0, 1])).toEqual({ angle: 0, scale: 1 });
    const t = dragRotationScale([0, 0, 0], [0, 0, 0], [1, 1, 0], [0, 0, 1]);
    expect(Number.isFinite(t.angle) && Number.isFinite(t.scale)).toBe(true);
  });
});

describe('rotateScaleAboutJoint', () => {
  it('takes the click point exactly to the pointer and leaves the joint in place', () => {
    fc.assert(
      fc.property(vec, vec, vec, unit, (J, S, offset, n) => {
        fc.pre(len(inViewPlane(sub(S, J), n)) > 1e-3);
        const P = onPlane(S, n, offset);
        const t = dragRotationScale(J, S, P, n);
        const out = new Float64Array(6);
        rotateScaleAboutJoint(new Float64Array([...S, ...J]), [0, 1], J, n, t, out);
        const tol = 1e-9 * (1 + len(S) + len(J) + len(P)) * Math.max(1, t.scale);
        for (let k = 0; k < 3; k++) {
          expect(Math.abs(out[k] - P[k])).toBeLessThan(tol);
          expect(Math.abs(out[3 + k] - J[k])).toBeLessThan(tol);
        }
      }),
      { numRuns: 500 },
    );
  });

  it('keeps each vertex in its view plane, turns it by θ about the view axis and scales its distance to the axis by s', () => {
    fc.assert(
      fc.property(fc.array(vec, { minLength: 1, maxLength: 8 }), vec, unit, fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: 0.1, max: 4, noNaN: true }), (points, J, n, angle, scale) => {
        const source = new Float64Array(points.flat());
        const indices = points.map((_, i) => i);
        const out = new Float64Array(source.length);
        rotateScaleAboutJoint(source, indices, J, n, { angle, scale }, out);
        for (let i = 0; i < points.length; i++) {
          const d = sub(at(source, i), J);
          const e = sub(at(out, i), J);
          const tol = 1e-9 * (1 + len(d) + len(J)) * scale;
          expect(Math.abs(dot(d, n) - dot(e, n))).toBeLessThan(tol); // same depth
          const p = inViewPlane(d, n), q = inViewPlane(e, n);
          expect(Math.abs(len(q) - scale * len(p))).toBeLessThan(tol);
          if (len(p) > 1e-3) {
            const cross: Vec3 = [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];
            const turned = Math.atan2(dot(cross, n), dot(p, q));
            const wrapped = Math.atan2(Math.sin(turned - angle), Math.cos(turned - angle));
            expect(Math.abs(wrapped)).toBeLessThan(1e-7);
          }
        }
      }),
      { numRuns: 500 },
    );
  });

  it('composes two drags into the drag from the first start to the last pointer', () => {
    // Dragging S→P then P→Q about the same joint equals dragging S→Q (rotations about one axis
    // commute and add; length ratios multiply).
    fc.assert(
      fc.property(vec, vec, vec, vec, unit, vec, (J, S, o1, o2, n, v) => {
        fc.pre(len(inViewPlane(sub(S, J), n)) > 0.5);
        const P = onPlane(S, n, o1), Q = onPlane(S, n, o2);
        fc.pre(len(inViewPlane(sub(P, J), n)) > 0.5);
        const once = new Float64Array(3), twice = new Float64Array(3), direct = new Float64Array(3);
        rotateScaleAboutJoint(v, [0], J, n, dragRotationScale(J, S, P, n), once);
        rotateScaleAboutJoint(once, [0], J, n, dragRotationScale(J, P, Q, n), twice);
        rotateScaleAboutJoint(v, [0], J, n, dragRotationScale(J, S, Q, n), direct);
        const tol = 1e-8 * (1 + len(v) + len(J) + len(S) + len(Q)) * (1 + len(Q) / 0.5);
        for (let k = 0; k < 3; k++) expect(Math.abs(twice[k] - direct[k])).toBeLessThan(tol);
      }),
      { numRuns: 300 },
    );
  });
});
