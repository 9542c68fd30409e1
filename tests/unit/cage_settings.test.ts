// Cage settings: one type, one default, one check (web/core/cage.ts), and the older shapes that
// share links and saved sessions of earlier versions still carry.
import { describe, expect, it } from 'vitest';
import { CAGE_SETTINGS_LIMITS, DEFAULT_CAGE_SETTINGS, cageSettingsFromLegacy, cageSettingsProblem, checkCageSettings, generateCage } from '../../web/core/cage';
import { CoreError } from '../../web/core/status';
import { decodeShareLink } from '../../web/core/share_link';
import { upgradeSession } from '../../web/app/session_format';
import { loadCoreForTests } from './support/load_core';


describe('cage settings', () => {
  it('accepts the default and every value inside the limits, refuses what is outside', () => {
    expect(cageSettingsProblem(DEFAULT_CAGE_SETTINGS)).toBeNull();
    const { sparseness, faces } = CAGE_SETTINGS_LIMITS;
    for (const value of [sparseness.min, sparseness.initial, sparseness.max]) expect(cageSettingsProblem({ kind: 'sparseness', value })).toBeNull();
    for (const value of [faces.min, faces.initial, faces.max]) expect(cageSettingsProblem({ kind: 'faces', value })).toBeNull();
    for (const value of [0, -1, sparseness.min / 2, sparseness.max * 1.01, NaN, Infinity, '0.5']) {
      expect(cageSettingsProblem({ kind: 'sparseness', value })).toMatch(/^the cage sparseness .* is not a number from 0.01 to 100$/);
    }
    for (const value of [faces.min - 1, faces.max + 1, 10.5, NaN, '400']) {
      expect(cageSettingsProblem({ kind: 'faces', value })).toMatch(/^the cage target face count .* is not a whole number from 4 to 1,000,000$/);
    }
    for (const bad of [null, undefined, {}, { kind: 'voxels', value: 3 }, { sparseness: 0.5 }]) {
      expect(cageSettingsProblem(bad)).toBe('the cage settings must be a sparseness or a target face count');
    }
    expect(() => checkCageSettings({ kind: 'faces', value: 2 })).toThrow(CoreError);
  });

  it('reads the older shape: target faces > 0 win, nothing means s_F 0.5', () => {
    expect(cageSettingsFromLegacy({ sparseness: 0.35, targetFaces: 320 })).toEqual({ kind: 'faces', value: 320 });
    expect(cageSettingsFromLegacy({ sparseness: 0.7 })).toEqual({ kind: 'sparseness', value: 0.7 });
    expect(cageSettingsFromLegacy({ sparseness: 0.7, targetFaces: 0 })).toEqual({ kind: 'sparseness', value: 0.7 });
    expect(cageSettingsFromLegacy({})).toEqual({ kind: 'sparseness', value: 0.5 });
    expect(cageSettingsFromLegacy(undefined)).toEqual({ kind: 'sparseness', value: 0.5 });
  });

  it('is checked before the core is called, with the same message everywhere', async () => {
    const core = await loadCoreForTests();
    const tri = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(() => generateCage(core, tri, new Int32Array([0, 1, 2]), { kind: 'faces', value: 3 })).toThrow(
      /generating a cage \(the cage target face count 3 is not a whole number from 4 to 1,000,000\)/,
    );
  });
});

describe('links and sessions made before CageSettings', () => {
  // Made by the app before this change (commit f09d58e), from a 4-vertex rest cage.
  const oldLinks: Array<[string, object, unknown]> = [
    ['v1.ILuib2NgKS7IL2FkTgODa_YHmBgQwMEBicPAsson4kXVtt12jIyv9ggxMDABAA', { sparseness: 0.35, targetFaces: 320 }, { kind: 'faces', value: 320 }],
    ['v1.3U6lL2NgKS7IL2FkTAODZ_YMCODggMRhYFnlE_GiattuO0bGV3uEGBiYAA', { sparseness: 0.7 }, { kind: 'sparseness', value: 0.7 }],
    ['v1.rciZFWNgKS7IL2Fk-sXIgAAODkgcBpZVPhEvqrbttmNkfLVHiIGBCQA', { targetFaces: 250 }, { kind: 'faces', value: 250 }],
    ['v1.OXsuvWNgKS7IL2FkQAIODsg8llU-ES-qtu22Y2R8tUeIgYEJAA', {}, { kind: 'sparseness', value: 0.5 }],
  ];
  for (const [fragment, made, settings] of oldLinks) {
    it(`opens an old link made with ${JSON.stringify(made)}`, async () => {
      const link = await decodeShareLink(fragment);
      expect(link.cage).toEqual({ kind: 'generated', settings });
      expect(link.mesh).toEqual({ kind: 'sample', id: 'spot' });
      expect(link.displacement.vertexCount).toBe(4);
    });
  }

  const cage = { name: 'generated cage', source: 'generated', positions: new Float64Array(12), triangles: new Int32Array(12) };
  const v1 = (params: object | undefined, source = 'generated') => ({
    version: 1,
    mesh: { kind: 'sample', id: 'spot' },
    cage: { ...cage, source, ...(params ? { params } : {}) },
    pose: { pose: new Float64Array(12), stretch: [1, 1, 1] },
    savedAt: 1,
  });

  it('upgrades a version 1 session to CageSettings', () => {
    expect(upgradeSession(v1({ sparseness: 0.5, targetFaces: 400 }))?.cage.settings).toEqual({ kind: 'faces', value: 400 });
    expect(upgradeSession(v1({ sparseness: 0.3 }))?.cage.settings).toEqual({ kind: 'sparseness', value: 0.3 });
    const upgraded = upgradeSession(v1({ targetFaces: 200 }))!;
    expect(upgraded.version).toBe(4);
    expect(upgraded.coordinates).toBe('mvc'); // sessions before Green coordinates open as MVC
    expect(upgraded.cage).not.toHaveProperty('params');
    expect(upgraded.mesh).toEqual({ kind: 'sample', id: 'spot' });
    // A sample or file cage has no settings.
    expect(upgradeSession(v1(undefined, 'sample'))?.cage.settings).toBeUndefined();
  });

  it('drops a session it cannot use instead of failing later', () => {
    expect(upgradeSession(v1({ targetFaces: 2 }))).toBeNull();
    expect(upgradeSession({ ...v1(undefined), version: 3 })).toBeNull();
    expect(upgradeSession(null)).toBeNull();
    expect(upgradeSession({ version: 2 })).toBeNull();
    expect(upgradeSession({ ...v1(undefined, 'sample'), version: 3, coordinates: 'harmonic' })).toBeNull();
  });

  it('keeps the coordinates of a version 3 session, and opens version 2 as MVC', () => {
    const v2 = { ...v1(undefined, 'sample'), version: 2 };
    expect(upgradeSession(v2)?.coordinates).toBe('mvc');
    expect(upgradeSession({ ...v2, version: 3, coordinates: 'green' })?.coordinates).toBe('green');
  });

  it('opens a version 3 session (before keys) without an animation, and keeps a version 4 one', () => {
    const v3 = { ...v1(undefined, 'sample'), version: 3, coordinates: 'mvc' };
    const opened = upgradeSession(v3)!;
    expect(opened.version).toBe(4);
    expect(opened.animation).toBeUndefined();
    const animation = { settings: { duration: 2, fps: 24, loop: false, interpolation: 'linear' }, playhead: 0.5, keys: [{ time: 0.5, pose: new Float64Array(12), stretch: [1, 1, 1] }] };
    expect(upgradeSession({ ...v3, version: 4, animation })?.animation).toEqual(animation);
  });
});
