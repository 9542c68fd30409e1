// KeyMeshes, playback between keys as a blend of the keys' meshes (web/core/animation/key_meshes.ts):
// with mean value coordinates in every store the blend is the full frame at the curve's cage (the
// mesh is affine in the cage) up to float32 rounding, and in fixed16 up to its frames' own rounding
// of the per-frame coefficients (fixed16_weights.h: about 1.4e-4 of the displacement, here 0.04 of
// the diagonal, so 6e-6 of it); a frame on a key is that key's full frame
// bit for bit, a key edit (a new revision) is seen at once, and a track with more keys than
// slots evicts and recomputes without changing any result. With Green coordinates the identity
// fails (the reason the page gives Green scenes no key meshes): shown here by how far it misses.
import { describe, expect, it } from 'vitest';
import { basisAt, CurveEvaluator, type Interpolation } from '../../web/core/animation/cage_curve';
import { KeyMeshes, type KeyBlend } from '../../web/core/animation/key_meshes';
import { KeyTrack } from '../../web/core/animation/key_track';
import { loadCoreForTests } from './support/load_core';
import { diagonal } from './support/random_meshes';
import { boundSpot as deformation, spot as mesh, spotCage as cage } from './support/bound_spot';

const c = cage.positions.length / 3;
const meshDiagonal = diagonal(mesh.positions);

/** `count` keys 0.5 s apart: the rest cage bent, twisted and stretched a little more at each. */
function track(count: number): KeyTrack {
  const t = new KeyTrack(cage.positions);
  for (let k = 0; k < count; k++) {
    const pose = cage.positions.map((x, i) => {
      const v = Math.floor(i / 3), a = i % 3;
      return x + 0.04 * meshDiagonal * Math.sin(0.7 * k + 0.3 * v + a) * (k > 0 ? 1 : 0);
    });
    t.add(0.5 * k, pose, [1, 1 + 0.1 * (k % 2), 1], 10);
  }
  return t;
}

function blendAt(tr: KeyTrack, interpolation: Interpolation, t: number, blend: KeyBlend): void {
  blend.count = basisAt(tr.times, tr.length, interpolation, t, blend.index, blend.value);
  blend.revision = tr.revision;
  blend.keys = tr.displayed;
}

function worstOverDiagonal(a: Float32Array, b: Float32Array): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst / meshDiagonal;
}

function newBlend(): KeyBlend {
  return { revision: -1, keys: [], index: new Int32Array(4), value: new Float64Array(4), count: 0 };
}

describe('KeyMeshes', () => {
  for (const store of ['float32', 'float16', 'fixed16'] as const) {
    it(`MVC ${store}: blends are the full frame at the curve's cage, keys bit for bit`, async () => {
      const core = await loadCoreForTests();
      const d = await deformation('mvc', store);
      const meshes = new KeyMeshes(core, d.pointCount, (cage) => d.full(cage), 64);
      const tr = track(5), blend = newBlend(), curve = new CurveEvaluator(), cageAt = new Float64Array(3 * c);
      let worst = 0;
      for (const interpolation of ['spline', 'linear'] as const) {
        for (let t = 0; t <= 2; t += 0.0625) {
          blendAt(tr, interpolation, t, blend);
          const blended = meshes.blend(blend)!.slice();
          curve.evaluate(tr.times, tr.displayed, interpolation, t, cageAt);
          const full = d.full(cageAt);
          if (blend.count === 1) expect(blended).toEqual(full); // on a key (every 0.5 s)
          else worst = Math.max(worst, worstOverDiagonal(blended, full));
        }
      }
      expect(worst).toBeGreaterThan(0); // the blend is not the full frame computed another way
      console.log(`${store}: worst blend − full frame = ${worst.toExponential(2)} of the diagonal`);
      expect(worst).toBeLessThan(1e-5);
      meshes.dispose();
      d.dispose();
    });
  }

  it('sees a key edit at once and gives the same meshes when it must evict (more keys than slots)', async () => {
    const core = await loadCoreForTests();
    const d = await deformation('mvc', 'fixed16');
    const roomy = new KeyMeshes(core, d.pointCount, (cage) => d.full(cage), 64);
    const tight = new KeyMeshes(core, d.pointCount, (cage) => d.full(cage), 4); // 4 slots for 8 keys
    const tr = track(8), blend = newBlend();
    const walk = (meshes: KeyMeshes) => {
      const out: Float32Array[] = [];
      for (let t = 3.4; t >= 0.1; t -= 0.3) { blendAt(tr, 'spline', t, blend); out.push(meshes.blend(blend)!.slice()); }
      return out;
    };
    const first = walk(roomy);
    expect(walk(tight)).toEqual(first);
    expect(tight.heapBytes).toBe(12 * d.pointCount * 5 + 48); // four slots and the out block
    // A key edit: the next blend uses the edited key's mesh.
    const edited = tr.keys[2].pose.map((x) => x * 1.1);
    tr.set(2, edited, tr.keys[2].stretch);
    blendAt(tr, 'spline', 1.0, blend); // on key 2
    const display = tr.displayed[2];
    expect(roomy.blend(blend)!.slice()).toEqual(d.full(display).slice());
    roomy.dispose();
    tight.dispose();
    d.dispose();
  });

  it('Green coordinates are not affine in the cage: the blend would miss the full frame', async () => {
    const core = await loadCoreForTests();
    const d = await deformation('green', 'float32');
    const meshes = new KeyMeshes(core, d.pointCount, (cage) => d.full(cage), 64);
    const tr = track(3), blend = newBlend(), curve = new CurveEvaluator(), cageAt = new Float64Array(3 * c);
    blendAt(tr, 'linear', 0.25, blend);
    const blended = meshes.blend(blend)!.slice();
    curve.evaluate(tr.times, tr.displayed, 'linear', 0.25, cageAt);
    expect(worstOverDiagonal(blended, d.full(cageAt))).toBeGreaterThan(1e-4);
    meshes.dispose();
    d.dispose();
  });
});
