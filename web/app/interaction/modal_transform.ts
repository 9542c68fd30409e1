// Blender-style modal transforms (G move, R turn, S scale) of cage vertices: pure math and key
// handling, no three.js, no DOM.
//
// Definitions. P is the pivot, n the unit view direction, and the frame F is either the world
// axes (e_x, e_y, e_z) or the view axes (camera right, up, forward). H(ray) is where a pointer ray
// meets the plane through P perpendicular to n; S = H(start ray). The result is an affine map
//   v' = P + M (v − P) + t
// from the mode, the constraint (none; axis a = F_k; or "exclude F_k", the plane normal to a) and
// the typed number x (when one is typed it replaces the pointer):
//   move    t = H − S (free);  t = (λ − λ₀) a  with λ the parameter of the point of the line P + λa
//           closest to the ray (axis);  t = (H_a − H_a₀), H_a the ray's hit on the plane through P
//           normal to a (exclude).  Typed: t = x e_x (free), x a (axis), x (F_i + F_j) (exclude k).
//           M = I.
//   rotate  θ = atan2(n·(A×B), A·B) with A = S − P, B = H − P (both in the view plane): the turn
//           of the pointer about P, counter-clockwise about n. Axis (or exclude) a: the turn about
//           a by θ·sign(a·n), so the cage follows the pointer. Free: about n. Typed: x degrees,
//           counter-clockwise about a (right-hand rule; about n when free). M = R(a, θ), t = 0.
//   scale   s = |B| / |A| (typed: s = x).  Free M = s I;  axis M = I + (s − 1) a aᵀ;
//           exclude M = s I + (1 − s) a aᵀ.  t = 0.
// Axis keys cycle, per key: X → world x → view x (the "local", view-aligned axis) → none;
// Shift+X the same for "exclude x". A different key starts its own cycle at the world axis.
// Typing: digits and '.' append (one '.'), '-' toggles the sign, Backspace deletes the last
// character; the text is shown as typed, and an empty entry falls back to the pointer.

import type { Vec3 } from './joint_group_selection';

export type ModalKind = 'move' | 'rotate' | 'scale';

/** A point or direction as three.js vectors have it. */
export interface XYZ {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

export interface Constraint {
  frame: 'world' | 'view';
  axis: 0 | 1 | 2;
  /** true: the plane normal to the axis (Shift+axis key). */
  exclude: boolean;
}

/** The next constraint after pressing axis key `axis` (with Shift: exclude), see the file comment. */
export function nextConstraint(current: Constraint | null, axis: 0 | 1 | 2, exclude: boolean): Constraint | null {
  if (!current || current.axis !== axis || current.exclude !== exclude) return { frame: 'world', axis, exclude };
  if (current.frame === 'world') return { frame: 'view', axis, exclude };
  return null;
}

/** The typed text after key `key`, or null when the key is not part of a number. */
export function typedAfter(text: string, key: string): string | null {
  if (key.length === 1 && key >= '0' && key <= '9') return text + key;
  if (key === '.') return text.includes('.') ? text : text + '.';
  if (key === '-') return text.startsWith('-') ? text.slice(1) : '-' + text;
  if (key === 'Backspace') return text.slice(0, -1);
  return null;
}

/** The number the text means, or null while it means none yet ('', '-', '.', '-.'). */
export function typedValue(text: string): number | null {
  if (!/\d/.test(text)) return null;
  const value = Number(text.endsWith('.') ? text.slice(0, -1) : text);
  return Number.isFinite(value) ? value : null;
}

/** v' = P + M (v − P) + t; M row-major. */
export interface Affine {
  m: Float64Array; // 9
  t: Float64Array; // 3
}

export function identityAffine(): Affine {
  return { m: new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1]), t: new Float64Array(3) };
}

/**
 * Applies v' = P + M (v − P) + t to the listed vertices, written v' = v + (M − I)(v − P) + t so
 * that a move (M = I) adds t exactly.
 * @param[out] out  out[3i..3i+2] for indices[i]
 */
export function applyAffine(source: ArrayLike<number>, indices: ArrayLike<number>, pivot: ArrayLike<number>, a: Affine, out: Float64Array): void {
  const m = a.m, t = a.t;
  const m0 = m[0] - 1, m4 = m[4] - 1, m8 = m[8] - 1;
  for (let i = 0; i < indices.length; i++) {
    const v = indices[i];
    const x = source[3 * v], y = source[3 * v + 1], z = source[3 * v + 2];
    const dx = x - pivot[0], dy = y - pivot[1], dz = z - pivot[2];
    out[3 * i] = x + (m0 * dx + m[1] * dy + m[2] * dz) + t[0];
    out[3 * i + 1] = y + (m[3] * dx + m4 * dy + m[5] * dz) + t[1];
    out[3 * i + 2] = z + (m[6] * dx + m[7] * dy + m8 * dz) + t[2];
  }
}

/** M = R(a, θ), counter-clockwise about the unit vector a (Rodrigues). */
export function rotationMatrix(ax: number, ay: number, az: number, theta: number, m: Float64Array): void {
  const c = Math.cos(theta), s = Math.sin(theta), k = 1 - c;
  m[0] = c + k * ax * ax; m[1] = k * ax * ay - s * az; m[2] = k * ax * az + s * ay;
  m[3] = k * ay * ax + s * az; m[4] = c + k * ay * ay; m[5] = k * ay * az - s * ax;
  m[6] = k * az * ax - s * ay; m[7] = k * az * ay + s * ax; m[8] = c + k * az * az;
}

/** M = α I + β a aᵀ. */
function scaleMatrix(alpha: number, beta: number, ax: number, ay: number, az: number, m: Float64Array): void {
  m[0] = alpha + beta * ax * ax; m[1] = beta * ax * ay; m[2] = beta * ax * az;
  m[3] = beta * ay * ax; m[4] = alpha + beta * ay * ay; m[5] = beta * ay * az;
  m[6] = beta * az * ax; m[7] = beta * az * ay; m[8] = alpha + beta * az * az;
}

const WORLD: readonly Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/** The state of one modal transform, from its key press to Enter / Esc. Allocates nothing per update. */
export class ModalTransform {
  constraint: Constraint | null = null;
  typed = '';
  readonly pivot: Float64Array;
  private readonly n: Vec3;
  /** View axes: camera right, up, forward (= n). */
  private readonly viewAxes: readonly Vec3[];
  private readonly start = new Float64Array(3);
  private readonly hit = new Float64Array(3);
  private readonly startRay = new Float64Array(6);
  private readonly ray = new Float64Array(6);
  private readonly axis = new Float64Array(3);
  readonly affine = identityAffine();
  /** The amount shown: units moved (along the constraint), degrees, or the factor. */
  amount = 0;

  /**
   * @param pivot  P
   * @param viewAxes  camera right, up and forward (unit, orthogonal)
   * @param origin, direction  the pointer ray when the key was pressed
   */
  constructor(readonly kind: ModalKind, pivot: Vec3, viewAxes: readonly Vec3[], origin: Vec3, direction: Vec3) {
    this.pivot = Float64Array.from(pivot);
    this.viewAxes = viewAxes;
    this.n = viewAxes[2];
    for (let k = 0; k < 3; k++) (this.startRay[k] = this.ray[k] = origin[k]), (this.startRay[3 + k] = this.ray[3 + k] = direction[k]);
    if (!this.viewHit(this.startRay, this.start)) this.start.set(this.pivot);
    this.update();
  }

  /** Axis key X/Y/Z (0, 1, 2), with Shift: exclude. */
  axisKey(axis: 0 | 1 | 2, exclude: boolean): void {
    this.constraint = nextConstraint(this.constraint, axis, exclude);
    this.update();
  }

  /** A typing key; false when it is not one. */
  typeKey(key: string): boolean {
    const next = typedAfter(this.typed, key);
    if (next === null) return false;
    this.typed = next;
    this.update();
    return true;
  }

  /** The pointer moved: its ray (read, not kept; objects, so that no double is boxed per event). */
  pointer(origin: XYZ, direction: XYZ): void {
    const r = this.ray;
    r[0] = origin.x, r[1] = origin.y, r[2] = origin.z, r[3] = direction.x, r[4] = direction.y, r[5] = direction.z;
    this.update();
  }

  /** Recomputes `affine` and `amount` (see the file comment). */
  update(): void {
    const c = this.constraint;
    const a = this.axis;
    if (c) {
      const f = c.frame === 'world' ? WORLD[c.axis] : this.viewAxes[c.axis];
      a[0] = f[0], a[1] = f[1], a[2] = f[2];
    } else {
      a[0] = this.n[0], a[1] = this.n[1], a[2] = this.n[2];
    }
    const typed = typedValue(this.typed);
    const m = this.affine.m, t = this.affine.t;
    scaleMatrix(1, 0, 0, 0, 0, m);
    t.fill(0);
    if (this.kind === 'move') this.move(c, typed, t);
    else if (this.kind === 'rotate') {
      const theta = typed !== null ? (typed * Math.PI) / 180 : this.pointerTurn() * (c && a[0] * this.n[0] + a[1] * this.n[1] + a[2] * this.n[2] < 0 ? -1 : 1);
      rotationMatrix(a[0], a[1], a[2], theta, m);
      this.amount = (theta * 180) / Math.PI;
    } else {
      const s = typed !== null ? typed : this.pointerScale();
      if (!c) scaleMatrix(s, 0, 0, 0, 0, m);
      else if (c.exclude) scaleMatrix(s, 1 - s, a[0], a[1], a[2], m);
      else scaleMatrix(1, s - 1, a[0], a[1], a[2], m);
      this.amount = s;
    }
  }

  private move(c: Constraint | null, typed: number | null, t: Float64Array): void {
    const a = this.axis;
    if (typed !== null) {
      if (!c) t[0] = typed;
      else if (!c.exclude) for (let k = 0; k < 3; k++) t[k] = typed * a[k];
      else {
        const frame = c.frame === 'world' ? WORLD : this.viewAxes;
        for (let k = 0; k < 3; k++) t[k] = typed * (frame[(c.axis + 1) % 3][k] + frame[(c.axis + 2) % 3][k]);
      }
      this.amount = typed;
      return;
    }
    if (!c) {
      if (this.viewHit(this.ray, this.hit)) for (let k = 0; k < 3; k++) t[k] = this.hit[k] - this.start[k];
      this.amount = Math.sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    } else if (!c.exclude) {
      const l = lineParameter(this.pivot, a, this.ray), l0 = lineParameter(this.pivot, a, this.startRay);
      const d = Number.isFinite(l) && Number.isFinite(l0) ? l - l0 : 0;
      for (let k = 0; k < 3; k++) t[k] = d * a[k];
      this.amount = d;
    } else {
      const h = this.hit;
      if (planeHit(this.startRay, this.pivot, a, h)) {
        const x0 = h[0], y0 = h[1], z0 = h[2];
        if (planeHit(this.ray, this.pivot, a, h)) (t[0] = h[0] - x0), (t[1] = h[1] - y0), (t[2] = h[2] - z0);
      }
      this.amount = Math.sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    }
  }

  /** θ of the pointer about P in the view plane, counter-clockwise about n. */
  private pointerTurn(): number {
    if (!this.viewHit(this.ray, this.hit)) return 0;
    const n = this.n, p = this.pivot, s = this.start, h = this.hit;
    const ax = s[0] - p[0], ay = s[1] - p[1], az = s[2] - p[2];
    const bx = h[0] - p[0], by = h[1] - p[1], bz = h[2] - p[2];
    const la = ax * ax + ay * ay + az * az, lb = bx * bx + by * by + bz * bz;
    if (!(la > 1e-18) || !(lb > 1e-18)) return 0;
    const cross = n[0] * (ay * bz - az * by) + n[1] * (az * bx - ax * bz) + n[2] * (ax * by - ay * bx);
    return Math.atan2(cross, ax * bx + ay * by + az * bz);
  }

  /** |B| / |A| in the view plane. */
  private pointerScale(): number {
    if (!this.viewHit(this.ray, this.hit)) return 1;
    const p = this.pivot, s = this.start, h = this.hit;
    const la = Math.sqrt((s[0] - p[0]) ** 2 + (s[1] - p[1]) ** 2 + (s[2] - p[2]) ** 2);
    const lb = Math.sqrt((h[0] - p[0]) ** 2 + (h[1] - p[1]) ** 2 + (h[2] - p[2]) ** 2);
    return la > 1e-12 ? lb / la : 1;
  }

  /** H(ray): the hit on the plane through P perpendicular to n. */
  private viewHit(ray: Float64Array, out: Float64Array): boolean {
    return planeHit(ray, this.pivot, this.n, out);
  }
}

/** Where the ray (origin ray[0..2], direction ray[3..5]) meets the plane through p with normal a. */
function planeHit(ray: Float64Array, p: ArrayLike<number>, a: ArrayLike<number>, out: Float64Array): boolean {
  const denom = ray[3] * a[0] + ray[4] * a[1] + ray[5] * a[2];
  if (Math.abs(denom) < 1e-9) return false;
  const s = ((p[0] - ray[0]) * a[0] + (p[1] - ray[1]) * a[1] + (p[2] - ray[2]) * a[2]) / denom;
  if (!(s >= 0) || !Number.isFinite(s)) return false;
  for (let k = 0; k < 3; k++) out[k] = ray[k] + s * ray[3 + k];
  return true;
}

/**
 * λ of the point P + λa of the line closest to the ray; NaN when the ray runs along the line.
 * With w = P − O, b = a·D, c = D·D, d = a·w, e = D·w (a unit): λ = (b e − c d) / (c − b²).
 */
export function lineParameter(p: ArrayLike<number>, a: ArrayLike<number>, ray: Float64Array): number {
  const wx = p[0] - ray[0], wy = p[1] - ray[1], wz = p[2] - ray[2];
  const b = a[0] * ray[3] + a[1] * ray[4] + a[2] * ray[5];
  const c = ray[3] * ray[3] + ray[4] * ray[4] + ray[5] * ray[5];
  const d = a[0] * wx + a[1] * wy + a[2] * wz;
  const e = ray[3] * wx + ray[4] * wy + ray[5] * wz;
  const denom = c - b * b;
  if (!(denom > 1e-9 * c)) return NaN;
  return (b * e - c * d) / denom;
}
