import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MeshFormatError } from '../../web/core/mesh_types';
import { parseObj } from '../../web/core/obj_parser';
import { TextScanner } from '../../web/core/text_scanner';
import { triangulatePolygon } from '../../web/core/polygon_triangulation';

const sharedMalformed = fileURLToPath(new URL('../../../shared/data/malformed/', import.meta.url));

/** Twice the signed area of a 2D triangle. */
function area2(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/** Winding number of a closed 2D polygon around (px, py). */
function winding(xs: number[], ys: number[], px: number, py: number): number {
  let w = 0;
  for (let i = 0; i < xs.length; i++) {
    const j = (i + 1) % xs.length;
    if (ys[i] <= py) {
      if (ys[j] > py && area2(xs[i], ys[i], xs[j], ys[j], px, py) > 0) w++;
    } else if (ys[j] <= py && area2(xs[i], ys[i], xs[j], ys[j], px, py) < 0) w--;
  }
  return w;
}

/**
 * Checks that triangles (indices into xs/ys) tile a counter-clockwise polygon: every triangle is
 * counter-clockwise, and at sample points the number of triangles covering the point equals the
 * polygon's winding number there (1 inside, 0 outside and in holes): no overlap, no gap.
 */
function expectTiling(polyX: number[], polyY: number[], xs: number[], ys: number[], T: ArrayLike<number>): void {
  for (let t = 0; t < T.length; t += 3) {
    expect(area2(xs[T[t]], ys[T[t]], xs[T[t + 1]], ys[T[t + 1]], xs[T[t + 2]], ys[T[t + 2]])).toBeGreaterThan(0);
  }
  const minX = Math.min(...polyX), maxX = Math.max(...polyX), minY = Math.min(...polyY), maxY = Math.max(...polyY);
  const n = 41;
  let inside = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      // Irrational offsets keep samples off the (rational) edges.
      const px = minX + (maxX - minX) * ((i + Math.SQRT1_2 / 3) / n);
      const py = minY + (maxY - minY) * ((j + Math.PI / 7) / n);
      let covered = 0;
      for (let t = 0; t < T.length; t += 3) {
        const a = T[t], b = T[t + 1], c = T[t + 2];
        if (area2(xs[a], ys[a], xs[b], ys[b], px, py) > 0 && area2(xs[b], ys[b], xs[c], ys[c], px, py) > 0 &&
            area2(xs[c], ys[c], xs[a], ys[a], px, py) > 0) covered++;
      }
      const w = winding(polyX, polyY, px, py);
      expect(covered, `sample (${px}, ${py})`).toBe(w);
      inside += w;
    }
  }
  expect(inside).toBeGreaterThan(n); // the samples did reach the inside
}

describe('parseObj: golden cases', () => {
  it('splits a quad into 2 triangles by a fan from its first corner', () => {
    // 4 ---- 3
    // |    / |
    // |  /   |
    // 1 ---- 2     f 1 2 3 4  ->  (1 2 3) (1 3 4)
    const m = parseObj('quad.obj', 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n');
    expect(Array.from(m.positions)).toEqual([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
    expect(Array.from(m.triangles)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(m.polygonCount).toBe(1);
    expect(m.name).toBe('quad.obj');
  });

  it('fans a convex pentagon and keeps triangles as they are', () => {
    const m = parseObj('penta.obj', 'v 1 0 0\nv 0.3 0.95 0\nv -0.8 0.6 0\nv -0.8 -0.6 0\nv 0.3 -0.95 0\nf 1 2 3 4 5\nf 5 1 3\n');
    expect(Array.from(m.triangles)).toEqual([0, 1, 2, 0, 2, 3, 0, 3, 4, 4, 0, 2]);
    expect(m.polygonCount).toBe(2);
  });

  it('resolves negative (relative) indices against the vertices read so far', () => {
    // Two quads written with relative indices, each right after its own 4 vertices.
    const text = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf -4 -3 -2 -1\nf -8 -7 -3\n';
    const m = parseObj('rel.obj', text);
    expect(Array.from(m.triangles)).toEqual([0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7, 0, 1, 5]);
    expect(Array.from(m.obj!.cornerVertex)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 5]);
  });

  it('ear-clips a concave L-shaped hexagon without overlap', () => {
    //  4 -- 3
    //  |    |
    //  |    2 -- 1        corner 2 is reflex: a fan from corner 1 would fold over it
    //  |         |
    //  5 ------- 6
    const xs = [2, 1, 1, 0, 0, 2], ys = [1, 1, 2, 2, 0, 0];
    const text = xs.map((x, i) => `v ${x} ${ys[i]} 0\n`).join('') + 'f 1 2 3 4 5 6\n';
    const m = parseObj('L.obj', text);
    expect(Array.from(m.triangles)).toEqual([5, 0, 1, 1, 2, 3, 1, 3, 4, 1, 4, 5]);
    expectTiling(xs, ys, xs, ys, m.triangles);
  });

  it('ear-clips a square with a square hole joined by a bridge edge (keyhole)', () => {
    // 4 ---------- 3      outer 1 2 3 4 counter-clockwise, bridge 1-5,
    // |  6 ---- 7  |      hole 5 6 7 8 clockwise, back over the bridge 5-1:
    // |  |      |  |      f 1 2 3 4 1 5 6 7 8 5 (1 and 5 are visited twice)
    // |  5 ---- 8  |
    // 1 ---------- 2
    const xs = [0, 4, 4, 0, 1, 1, 3, 3], ys = [0, 0, 4, 4, 1, 3, 3, 1];
    const text = xs.map((x, i) => `v ${x} ${ys[i]} 0\n`).join('') + 'f 1 2 3 4 1 5 6 7 8 5\n';
    const m = parseObj('keyhole.obj', text);
    expect(m.triangles.length).toBe(3 * 8);
    const ring = [0, 1, 2, 3, 0, 4, 5, 6, 7, 4];
    expectTiling(ring.map((i) => xs[i]), ring.map((i) => ys[i]), xs, ys, m.triangles);
  });

  it('ear-clips in the polygon plane whatever its orientation in space', () => {
    // The L-shape in the plane x = 2, seen from -x (so its projection is clockwise).
    const ys = [2, 1, 1, 0, 0, 2], zs = [1, 1, 2, 2, 0, 0];
    const text = ys.map((y, i) => `v 2 ${y} ${zs[i]}\n`).join('') + 'f 6 5 4 3 2 1\n';
    const m = parseObj('L-x.obj', text);
    // Mirror to make the polygon counter-clockwise, then check the tiling.
    const u = ys.map((y) => -y);
    const T = m.triangles;
    expect(T.length).toBe(12);
    expectTiling([...u].reverse(), [...zs].reverse(), u, zs, T);
  });

  it('reads every corner form, vt with 1 to 3 numbers, w and vertex colours', () => {
    const text = [
      'v 0 0 0 1', 'v 1 0 0 0.5 0.25 0.125', 'v 1 1 0', 'v 0 1 0 1 0 0 1',
      'vt 0.5', 'vt 0 1', 'vt 0.25 0.5 0.75',
      'vn 0 0 1',
      'f 1/1/1 2/2/1 3/3/1', 'f 1//1 3//1 4//1', 'f 1/2 3/1 4/3', 'f 4/1/ 1 2',
    ].join('\n');
    const m = parseObj('forms.obj', text);
    expect(Array.from(m.positions)).toEqual([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
    const r = m.obj!;
    expect(Array.from(r.texcoords)).toEqual([0.5, 0, 1, 0.25, 0.5, 0.75]);
    expect(Array.from(r.texcoordOffsets)).toEqual([0, 1, 3, 6]);
    expect(r.normalCount).toBe(1);
    expect(Array.from(r.faceOffsets)).toEqual([0, 3, 6, 9, 12]);
    expect(Array.from(r.cornerVertex)).toEqual([0, 1, 2, 0, 2, 3, 0, 2, 3, 3, 0, 1]);
    expect(Array.from(r.cornerTexcoord)).toEqual([0, 1, 2, -1, -1, -1, 1, 0, 2, 0, -1, -1]);
    expect(Array.from(r.cornerNormal)).toEqual([0, 0, 0, 0, 0, 0, -1, -1, -1, -1, -1, -1]);
  });

  it('gives corners before the first texture coordinate or normal -1, and all corners -1 when there are none', () => {
    const text = ['v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'vt 0 0', 'vn 0 0 1', 'f 1 2 3', 'f 1 3 4', 'f 1/1 2/1 3/1', 'f 1//1 3//1 4//1'].join('\n');
    const r = parseObj('late.obj', text).obj!;
    expect(Array.from(r.cornerTexcoord)).toEqual([-1, -1, -1, -1, -1, -1, 0, 0, 0, -1, -1, -1]);
    expect(Array.from(r.cornerNormal)).toEqual([-1, -1, -1, -1, -1, -1, -1, -1, -1, 0, 0, 0]);
    const plain = parseObj('plain.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 1\n').obj!;
    expect(Array.from(plain.cornerTexcoord)).toEqual([-1, -1, -1, -1, -1, -1]);
    expect(Array.from(plain.cornerNormal)).toEqual([-1, -1, -1, -1, -1, -1]);
  });

  it('copes with CRLF, lone CR, tabs, runs of spaces, comments, continuations and no final newline', () => {
    const text = '# header\r\nv\t0  0\t 0 # a comment\r\nv 1 0 \\\r\n 0\rv 0 1 0\n\n   \nf 1 \\\n 2 3';
    const m = parseObj('messy.obj', text);
    expect(Array.from(m.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(Array.from(m.triangles)).toEqual([0, 1, 2]);
    // Line numbers stay right across CRLF, lone CR and continuations.
    try {
      parseObj('messy2.obj', text + '\nf 1 2 4');
      expect.unreachable();
    } catch (e) {
      expect((e as MeshFormatError).line).toBe(10);
      expect((e as MeshFormatError).reason).toBe("face index 4 out of range (the file has 3 vertices)");
    }
  });

  it('skips a UTF-8 byte order mark and reads Latin-1 names', () => {
    const bytes = new Uint8Array([0xef, 0xbb, 0xbf, ...new TextEncoder().encode('usemtl Terraind'), 0xe6, 107, 10,
      ...new TextEncoder().encode('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n')]);
    const m = parseObj('bom.obj', bytes);
    expect(m.obj!.statements).toEqual([{ beforeFace: 0, text: 'usemtl Terraindæk' }]);
  });

  it('keeps group, object, smoothing and material statements with their place among the faces', () => {
    const text = 'mtllib a b.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\ng left  \nusemtl red\ns 1\nf 1 2 3\ng right\nusemtl\nf 1 3 2\ns off\n';
    expect(parseObj('g.obj', text).obj!.statements).toEqual([
      { beforeFace: 0, text: 'mtllib a b.mtl' },
      { beforeFace: 0, text: 'o thing' },
      { beforeFace: 0, text: 'g left' },
      { beforeFace: 0, text: 'usemtl red' },
      { beforeFace: 0, text: 's 1' },
      { beforeFace: 1, text: 'g right' },
      { beforeFace: 1, text: 'usemtl' },
      { beforeFace: 2, text: 's off' },
    ]);
  });

  it('accepts forward references and skips lines, points and free-form statements', () => {
    const m = parseObj('fwd.obj', 'f 1 2 3\nl 1 2\np 3\ncstype bspline\nv 0 0 0\nv 1 0 0\nv 0 1 0\n');
    expect(Array.from(m.triangles)).toEqual([0, 1, 2]);
  });

  it('reads the number formats of the OBJ files seen in the wild', () => {
    const m = parseObj('n.obj', 'v 1e-3 +1 .5\nv 2. -0 1E+2\nv -.25e1 1.7976931348623157e308 5e-324\nv 0.000000000000000000001 123456789012345678 -7\nf 1 2 3\nf 2 3 4\n');
    expect(Array.from(m.positions)).toEqual([0.001, 1, 0.5, 2, -0, 100, -2.5, 1.7976931348623157e308, 5e-324, 1e-21, 123456789012345678, -7]);
  });

  it('reads every decimal the way Number() does (correctly rounded)', () => {
    const read = (token: string): number => {
      const s = new TextScanner('n', new TextEncoder().encode(token), 0);
      return s.readNumber('coordinate');
    };
    fc.assert(fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
      for (const token of [String(x), x.toExponential(), x.toPrecision(7), x.toPrecision(17)]) {
        expect(Object.is(read(token), Number(token))).toBe(true);
      }
    }), { numRuns: 2000 });
    fc.assert(fc.property(fc.integer({ min: -99999999, max: 99999999 }), fc.integer({ min: -30, max: 30 }), (m, e) => {
      const token = `${m}e${e}`;
      expect(Object.is(read(token), Number(token))).toBe(true);
      const fixed = (m / 1000).toFixed(6);
      expect(read(fixed)).toBe(Number(fixed));
    }), { numRuns: 2000 });
  });
});

describe('triangulatePolygon: degenerate input', () => {
  it('always yields n-2 triangles with valid indices, even for a self-intersecting star or collinear points', () => {
    const star = [0, 1, 0, 0.59, -0.81, 0, -0.95, 0.31, 0, 0.95, 0.31, 0, -0.59, -0.81, 0];
    const line = [0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0];
    for (const P of [star, line]) {
      const out = new Int32Array(9);
      expect(triangulatePolygon(P, [0, 1, 2, 3, 4], 0, 5, out, 0)).toBe(3);
      for (const i of out) expect(i >= 0 && i < 5).toBe(true);
      // each triangle uses 3 distinct corners
      for (let t = 0; t < 9; t += 3) expect(new Set([out[t], out[t + 1], out[t + 2]]).size).toBe(3);
    }
  });
});

describe.skipIf(!existsSync(sharedMalformed + 'concave_polygon.obj'))('assimp concave_polygon.obj', () => {
  it('ear-clips the 66-corner keyhole polygon into 64 triangles tiling it', () => {
    const m = parseObj('concave_polygon.obj', readFileSync(sharedMalformed + 'concave_polygon.obj'));
    const r = m.obj!;
    expect(r.faceOffsets[1]).toBe(66);
    expect(m.triangles.length).toBe(3 * 64);
    // The polygon lies in the plane x = -1.146; tile-check it in (y, z), oriented counter-clockwise.
    const ys: number[] = [], zs: number[] = [];
    for (let i = 0; i < m.positions.length; i += 3) { ys.push(m.positions[i + 1]); zs.push(m.positions[i + 2]); }
    const ring = Array.from(r.cornerVertex);
    let signed = 0;
    for (let i = 0; i < ring.length; i++) {
      const a = ring[i], b = ring[(i + 1) % ring.length];
      signed += ys[a] * zs[b] - ys[b] * zs[a];
    }
    const flip = signed < 0 ? -1 : 1;
    const u = ys.map((y) => flip * y);
    expectTiling(ring.map((i) => u[i]), ring.map((i) => zs[i]), u, zs, m.triangles);
  });
});
