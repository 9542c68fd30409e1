// StretchPreview, a moving stretch slider's frames (web/core/stretch_preview.ts): with mean value
// coordinates, scaling the mesh computed for stretch S₀ by S S₀⁻¹ about the rest cage's barycentre
// gives the full frame for S, up to float32 rounding in float32 and float16 (partition of unity)
// and up to the store's own rounding in fixed16; an axis whose factor did not change is copied
// bit for bit. And the PoseEditor asks for a preview only while the slider moves: its release
// asks for the full frame.
import { describe, expect, it } from 'vitest';
import { StretchPreview } from '../../web/core/stretch_preview';
import { applyStretch, cageBarycentre, type Stretch } from '../../web/core/animation/cage_stretch';
import { PoseEditor } from '../../web/app/pose_editor';
import { CagePose } from '../../web/app/cage_pose';
import { diagonal } from './support/random_meshes';
import { boundSpot, spot as mesh, spotCage as cage } from './support/bound_spot';

const c = cage.positions.length / 3;

describe('StretchPreview', () => {
  // Each store's error per unit of cage displacement from the rest cage (weight_store.ts: float16
  // 2^-11 per weight, fixed16 about 1.4e-4; float32: rounding only, taken as 2^-20). Both sides
  // carry it: the base scaled by S S₀⁻¹ and the full frame for S.
  const perDisplacement = { float32: 2 ** -20, float16: 2 ** -11, fixed16: 1.4e-4 } as const;
  for (const store of ['float32', 'float16', 'fixed16'] as const) {
    it(`MVC ${store}: scaling the mesh for S₀ gives the full frame for S`, async () => {
      const d = await boundSpot('mvc', store);
      // A posed cage (not the rest), so the identity is tested away from the rest pose.
      const pose = cage.positions.map((x, i) => x + 0.03 * Math.sin(i));
      const b = cageBarycentre(cage.positions), display = new Float64Array(3 * c), scale = diagonal(mesh.positions);
      const full = (s: Stretch) => { applyStretch(pose, b, s, display); return d.full(display).slice(); };
      const preview = new StretchPreview();
      const s0: Stretch = [1.2, 1, 0.9];
      preview.begin(full(s0), s0);
      const moved = (s: Stretch) => { // the largest cage displacement from the rest cage
        applyStretch(pose, b, s, display);
        let m = 0;
        for (let v = 0; v < c; v++) m = Math.max(m, Math.hypot(...[0, 1, 2].map((k) => display[3 * v + k] - cage.positions[3 * v + k])));
        return m;
      };
      let worst = 0, worstRatio = 0;
      for (const s of [[1.5, 1, 0.9], [0.5, 1, 2.5], [3, 1, 0.25]] as Stretch[]) {
        const expected = full(s), got = preview.frame(s, b);
        const ratio = Math.max(...s.map((x, k) => Math.abs(x / s0[k])));
        const bound = perDisplacement[store] * (ratio * moved(s0) + moved(s));
        let error = 0;
        for (let i = 0; i < got.length; i++) error = Math.max(error, Math.abs(got[i] - expected[i]));
        expect(error).toBeLessThan(bound);
        worst = Math.max(worst, error / scale);
        worstRatio = Math.max(worstRatio, error / bound);
        // y keeps its factor: copied from the base bit for bit.
        const base = full(s0);
        for (let i = 1; i < got.length; i += 3) if (got[i] !== base[i]) throw new Error(`y of point ${(i - 1) / 3} changed`);
      }
      console.log(`${store}: worst stretch preview − full frame = ${worst.toExponential(2)} of the diagonal, ${worstRatio.toFixed(2)} of the bound`);
      d.dispose();
    });
  }

  it('the PoseEditor previews while a slider moves and asks for the full frame on release', () => {
    const calls: string[] = [];
    const pose = new CagePose(Float64Array.of(0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 2));
    const editor = new PoseEditor({ shown: () => undefined, changed: () => undefined, note: () => undefined });
    editor.attach({ pose, invalidate: () => calls.push('full'), previewStretch: () => calls.push('preview') });
    editor.stretchChanged(0, 1.5, false);
    editor.stretchChanged(0, 1.7, false);
    editor.stretchChanged(0, 1.8, true);
    expect(calls).toEqual(['preview', 'preview', 'full']);
    expect(pose.stretch).toEqual([1.8, 1, 1]);
    expect(editor.history.undo()?.label).toBe('stretch x');
  });
});
