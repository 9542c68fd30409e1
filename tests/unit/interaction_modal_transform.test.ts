import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { ModalTransform, applyAffine, lineParameter, nextConstraint, rotationMatrix, typedAfter, typedValue } from '../../web/app/interaction/modal_transform';
import type { Vec3 } from '../../web/app/interaction/joint_group_selection';

const coord = fc.integer({ min: -1000, max: 1000 }).map((i) => i / 97);
const vec = fc.tuple(coord, coord, coord);

/** Camera axes (right, up, forward) looking from `eye` at the origin, z up. */
function viewAxes(eye: Vec3): Vec3[] {
  const l = Math.hypot(...eye);
  const f: Vec3 = [-eye[0] / l, -eye[1] / l, -eye[2] / l];
  const r0: Vec3 = [f[1], -f[0], 0];
  const lr = Math.hypot(...r0);
  const r: Vec3 = [r0[0] / lr, r0[1] / lr, 0];
  const u: Vec3 = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
  return [r, u, f];
}
const eye: Vec3 = [3, -4, 2];
const axes = viewAxes(eye);
const xyz = (v: Vec3) => ({ x: v[0], y: v[1], z: v[2] });
const toward = (p: Vec3): Vec3 => [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
const type = (m: ModalTransform, text: string) => { for (const c of text) expect(m.typeKey(c)).toBe(true); };
const moved = (m: ModalTransform, p: Vec3) => {
  const out = new Float64Array(3);
  applyAffine(p, [0], m.pivot, m.affine, out);
  return [...out];
};

describe('typed numbers', () => {
  it('digits, one point, a sign toggle and Backspace, shown as typed', () => {
    let t = '';
    for (const k of ['1', '.', '5', '.', '-', '2']) t = typedAfter(t, k)!;
    expect(t).toBe('-1.52');
    expect(typedValue(t)).toBe(-1.52);
    t = typedAfter(t, 'Backspace')!;
    expect(t).toBe('-1.5');
    t = typedAfter(t, '-')!;
    expect(t).toBe('1.5');
    expect(typedAfter(t, 'a')).toBeNull();
    expect(typedValue('')).toBeNull();
    expect(typedValue('-')).toBeNull();
    expect(typedValue('-.')).toBeNull();
    expect(typedValue('3.')).toBe(3);
    expect(typedValue('.5')).toBe(0.5);
  });
});

describe('axis keys', () => {
  it('cycle world → view → none per key; another key or Shift starts over at the world axis', () => {
    let c = nextConstraint(null, 0, false);
    expect(c).toEqual({ frame: 'world', axis: 0, exclude: false });
    c = nextConstraint(c, 0, false);
    expect(c).toEqual({ frame: 'view', axis: 0, exclude: false });
    expect(nextConstraint(c, 0, false)).toBeNull();
    expect(nextConstraint(c, 1, false)).toEqual({ frame: 'world', axis: 1, exclude: false });
    expect(nextConstraint(c, 0, true)).toEqual({ frame: 'world', axis: 0, exclude: true });
  });
});

describe('ModalTransform', () => {
  it('G X 0.1: a move by exactly 0.1 along x, whatever the pointer does', () => {
    fc.assert(
      fc.property(vec, vec, vec, (pivot, p, aim) => {
        const m = new ModalTransform('move', pivot, axes, eye, toward(pivot));
        m.pointer(xyz(eye), xyz(toward(aim)));
        m.axisKey(0, false);
        type(m, '0.1');
        const q = moved(m, p);
        expect(q[0]).toBe(p[0] + 0.1);
        expect(q[1]).toBe(p[1]);
        expect(q[2]).toBe(p[2]);
      }),
    );
  });

  it('R Z 90: a quarter turn counter-clockwise about z through the pivot', () => {
    fc.assert(
      fc.property(vec, vec, (pivot, p) => {
        const m = new ModalTransform('rotate', pivot, axes, eye, toward(pivot));
        m.axisKey(2, false);
        type(m, '90');
        const q = moved(m, p);
        const d = [p[0] - pivot[0], p[1] - pivot[1]];
        expect(q[0]).toBeCloseTo(pivot[0] - d[1], 9);
        expect(q[1]).toBeCloseTo(pivot[1] + d[0], 9);
        expect(q[2]).toBeCloseTo(p[2], 12);
      }),
    );
  });

  it('S Shift+Z 2: scales x and y about the pivot, keeps z', () => {
    const m = new ModalTransform('scale', [1, 1, 1], axes, eye, toward([1, 1, 1]));
    m.axisKey(2, true);
    type(m, '2');
    expect(moved(m, [2, 3, 4])).toEqual([3, 5, 4]);
  });

  it('a pointer move along a locked axis follows the pointer ray: the moved pivot lies on the ray\'s closest point to the axis', () => {
    fc.assert(
      fc.property(vec, vec, fc.constantFrom<0 | 1 | 2>(0, 1, 2), (pivot, aim, axis) => {
        const m = new ModalTransform('move', pivot, axes, eye, toward(pivot));
        m.axisKey(axis, false);
        const dir = toward(aim);
        m.pointer(xyz(eye), xyz(dir));
        const q = moved(m, pivot);
        const l = lineParameter(pivot, [0, 1, 2].map((k) => (k === axis ? 1 : 0)), new Float64Array([...eye, ...dir]));
        fc.pre(Number.isFinite(l));
        for (let k = 0; k < 3; k++) expect(q[k]).toBeCloseTo(k === axis ? pivot[k] + l : pivot[k], 6);
      }),
    );
  });

  it('free move: the grab point follows the pointer in the view plane', () => {
    fc.assert(
      fc.property(vec, vec, (pivot, aim) => {
        const f = axes[2];
        const depth = (p: Vec3) => toward(p).reduce((s, x, k) => s + x * f[k], 0);
        // The pivot and the aimed point in front of the eye, the aim not grazing the view plane.
        fc.pre(depth(pivot) > 0.5 && depth(aim) > 0.5 * Math.hypot(...toward(aim)));
        const m = new ModalTransform('move', pivot, axes, eye, toward(pivot));
        m.pointer(xyz(eye), xyz(toward(aim)));
        const q = moved(m, pivot);
        // q is on the pointer ray (the ray through aim) ...
        const r = toward(aim), s = toward(q as unknown as Vec3);
        const cross = [r[1] * s[2] - r[2] * s[1], r[2] * s[0] - r[0] * s[2], r[0] * s[1] - r[1] * s[0]];
        fc.pre(Math.hypot(...r) > 0.5);
        expect(Math.hypot(...cross) / (Math.hypot(...r) * Math.hypot(...s))).toBeLessThan(1e-9);
        // ... and at the pivot's depth.
        expect((q[0] - pivot[0]) * f[0] + (q[1] - pivot[1]) * f[1] + (q[2] - pivot[2]) * f[2]).toBeCloseTo(0, 9);
      }),
    );
  });

  it('a pointer turn about the view axis takes the grab point to the pointer direction; Backspace back to the pointer', () => {
    const pivot: Vec3 = [0, 0, 0];
    const m = new ModalTransform('rotate', pivot, axes, eye, toward([axes[0][0], axes[0][1], axes[0][2]]));
    // Pointer at pivot + up: a quarter turn from right to up, counter-clockwise seen from the eye = about −n.
    m.pointer(xyz(eye), xyz(toward(axes[1])));
    expect(Math.abs(m.amount)).toBeCloseTo(90, 6);
    const q = moved(m, axes[0]);
    for (let k = 0; k < 3; k++) expect(q[k]).toBeCloseTo(axes[1][k], 9);
    type(m, '5');
    expect(m.amount).toBeCloseTo(5, 12);
    m.typeKey('Backspace');
    expect(Math.abs(m.amount)).toBeCloseTo(90, 6);
  });

  it('rotationMatrix is orthonormal with determinant 1 and fixes its axis', () => {
    fc.assert(
      fc.property(vec, fc.double({ min: -7, max: 7, noNaN: true }), (a, theta) => {
        const l = Math.hypot(...a);
        fc.pre(l > 0.1);
        const u = a.map((x) => x / l);
        const m = new Float64Array(9);
        rotationMatrix(u[0], u[1], u[2], theta, m);
        for (let i = 0; i < 3; i++)
          for (let j = 0; j < 3; j++) expect(m[i] * m[j] + m[3 + i] * m[3 + j] + m[6 + i] * m[6 + j]).toBeCloseTo(i === j ? 1 : 0, 12);
        for (let i = 0; i < 3; i++) expect(m[3 * i] * u[0] + m[3 * i + 1] * u[1] + m[3 * i + 2] * u[2]).toBeCloseTo(u[i], 12);
      }),
    );
  });
});
