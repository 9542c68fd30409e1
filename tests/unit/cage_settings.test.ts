// Cage settings: one type, one default, one check (web/core/cage.ts), and the older shapes that
// share links and saved sessions of earlier versions still carry.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  CAGE_GENERATOR_CHOICES, CAGE_GENERATOR_MAX_VERSION, CAGE_GENERATOR_MIN_VERSION, CAGE_GENERATOR_VERSION, CAGE_SETTINGS_LIMITS, DEFAULT_CAGE_SETTINGS, cageMirrorPairedFraction,
  cageSettingsFromLegacy, cageSettingsProblem, checkCageSettings, describeCageSettings, evaluateCage, generateCage, type CageSettings,
} from '../../web/core/cage';
import { applyDisplacement } from '../../web/core/share_link';
import { CoreError } from '../../web/core/status';
import { decodeShareLink, encodeShareLink } from '../../web/core/share_link';
import { parseObj } from '../../web/core/obj_parser';
import { SESSION_VERSION, cageOfSession, sessionOf, upgradeSession } from '../../web/app/session_format';
import type { ShownState } from '../../web/app/documents';
import { fixturePath, loadCoreForTests } from './support/load_core';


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
    // All made by generator version 1.
    expect(cageSettingsFromLegacy({ sparseness: 0.35, targetFaces: 320 })).toEqual({ kind: 'faces', value: 320, generator: 1 });
    expect(cageSettingsFromLegacy({ sparseness: 0.7 })).toEqual({ kind: 'sparseness', value: 0.7, generator: 1 });
    expect(cageSettingsFromLegacy({ sparseness: 0.7, targetFaces: 0 })).toEqual({ kind: 'sparseness', value: 0.7, generator: 1 });
    expect(cageSettingsFromLegacy({})).toEqual({ kind: 'sparseness', value: 0.5, generator: 1 });
    expect(cageSettingsFromLegacy(undefined)).toEqual({ kind: 'sparseness', value: 0.5, generator: 1 });
  });

  it('is checked before the core is called, with the same message everywhere', async () => {
    const core = await loadCoreForTests();
    const tri = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(() => generateCage(core, tri, new Int32Array([0, 1, 2]), { kind: 'faces', value: 3 })).toThrow(
      /generating a cage \(the cage target face count 3 is not a whole number from 4 to 1,000,000\)/,
    );
  });
});

describe('cage generator versions', () => {
  it('accepts versions 1 to the newest one, refuses others with a reason', () => {
    for (const generator of [CAGE_GENERATOR_MIN_VERSION, CAGE_GENERATOR_VERSION, CAGE_GENERATOR_MAX_VERSION]) expect(cageSettingsProblem({ kind: 'faces', value: 300, generator })).toBeNull();
    for (const generator of [0, 1.5, NaN, '1']) expect(cageSettingsProblem({ kind: 'faces', value: 300, generator })).toMatch(/generator version .* is not a whole number/);
    expect(cageSettingsProblem({ kind: 'faces', value: 300, generator: CAGE_GENERATOR_MAX_VERSION + 1 })).toMatch(new RegExp(`generator version ${CAGE_GENERATOR_MAX_VERSION + 1} is newer than this app's .*update the app`));
  });

  it('offers the default and the newer versions to choose from, each accepted, and no older one', () => {
    const offered = Object.keys(CAGE_GENERATOR_CHOICES).map(Number);
    expect(offered).toContain(CAGE_GENERATOR_VERSION);
    expect(offered).toContain(CAGE_GENERATOR_MAX_VERSION);
    for (const generator of offered) {
      expect(generator).toBeGreaterThanOrEqual(CAGE_GENERATOR_VERSION);
      expect(cageSettingsProblem({ kind: 'faces', value: 300, generator })).toBeNull();
    }
  });

  it('the default and the newest version are the wasm core\'s', async () => {
    const core = (await loadCoreForTests()) as unknown as { _cd_cage_generator_version(): number; _cd_cage_generator_max_version(): number };
    expect(core._cd_cage_generator_version()).toBe(CAGE_GENERATOR_VERSION);
    expect(core._cd_cage_generator_max_version()).toBe(CAGE_GENERATOR_MAX_VERSION);
    expect(CAGE_GENERATOR_MAX_VERSION).toBeGreaterThanOrEqual(CAGE_GENERATOR_VERSION);
  });

  it('generator 7, chosen by name, redistributes faces: another cage than 6, valid, no larger; the default stays 6', async () => {
    const core = await loadCoreForTests();
    const mesh = parseObj('man.obj', readFileSync(fixturePath('man.obj')));
    const v6 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 6 });
    const v7 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 7 });
    const byDefault = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300 });
    expect(Array.from(byDefault.positions)).toEqual(Array.from(v6.positions));
    expect(v7.triangles.length / 3).toBeLessThanOrEqual(300);
    expect(v7.positions.length === v6.positions.length && v7.positions.every((x, i) => x === v6.positions[i])).toBe(false);
    const q6 = evaluateCage(core, mesh.positions, mesh.triangles, v6.positions, v6.triangles);
    const q7 = evaluateCage(core, mesh.positions, mesh.triangles, v7.positions, v7.triangles);
    expect(q7).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
    expect(q7.volumeRatio).toBeLessThan(q6.volumeRatio);
    expect(describeCageSettings({ kind: 'faces', value: 300, generator: 7 })).toBe('300 target faces, generator 7');
  });

  it('generator 8, chosen by name, optimises the vertices jointly after 7: same faces, valid, smaller than 6 and no larger than 7', async () => {
    const core = await loadCoreForTests();
    const mesh = parseObj('man.obj', readFileSync(fixturePath('man.obj')));
    const v6 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 6 });
    const v7 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 7 });
    const v8 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 8 });
    expect(Array.from(v8.triangles)).toEqual(Array.from(v7.triangles)); // only the positions move
    expect(v8.positions.every((x, i) => x === v7.positions[i])).toBe(false);
    const q6 = evaluateCage(core, mesh.positions, mesh.triangles, v6.positions, v6.triangles);
    const q7 = evaluateCage(core, mesh.positions, mesh.triangles, v7.positions, v7.triangles);
    const q8 = evaluateCage(core, mesh.positions, mesh.triangles, v8.positions, v8.triangles);
    expect(q8).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
    expect(q8.volumeRatio).toBeLessThan(q6.volumeRatio);
    expect(q8.volumeRatio).toBeLessThanOrEqual(q7.volumeRatio);
    expect(describeCageSettings({ kind: 'faces', value: 300, generator: 8 })).toBe('300 target faces, generator 8');
  });

  it('version 1 rebuilds the cage of the old spot link exactly as commit f09d58e made it', async () => {
    // The fixture was written by the f09d58e build for { sparseness: 0.5, targetFaces: 300 } on
    // samples/spot.obj, the settings of the old link in tests/e2e/old_formats.spec.ts.
    const core = await loadCoreForTests();
    const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj'))) // = public/samples/spot.obj;
    const reference = parseObj('ref.obj', readFileSync(fixturePath('spot_faces300_generator1_f09d58e.obj')));
    const v1 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 1 });
    expect(Array.from(v1.triangles)).toEqual(Array.from(reference.triangles));
    expect(Array.from(v1.positions)).toEqual(Array.from(reference.positions));
    // The current generator makes another cage from the same settings (hence the version).
    const v2 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300 });
    expect(v2.positions.length === v1.positions.length && v2.positions.every((x, i) => x === v1.positions[i])).toBe(false);
  });

  it('version 2 rebuilds the cage of a link made at commit c85bf92 exactly, version 3 a tighter one', async () => {
    // The fixture was written by the c85bf92 build (generator 2, the default then) for
    // { kind: 'faces', value: 300 } on spot.obj.
    const core = await loadCoreForTests();
    const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
    const reference = parseObj('ref.obj', readFileSync(fixturePath('spot_cage300_generator2_c85bf92.obj')));
    const v2 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 2 });
    expect(Array.from(v2.triangles)).toEqual(Array.from(reference.triangles));
    expect(Array.from(v2.positions)).toEqual(Array.from(reference.positions));
    const v3 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 3 });
    const rate = (cage: { positions: Float64Array; triangles: Int32Array }) => evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles);
    const q2 = rate(v2), q3 = rate(v3);
    expect(q3).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
    expect(q3.meanDistance).toBeLessThan(q2.meanDistance);
    expect(q3.volumeRatio).toBeLessThan(q2.volumeRatio);
  });

  it('version 3 rebuilds the cage of a link made at commit 629f6b9 exactly, version 4 that of commit 5573bff; 5 one at least as tight, and 6, the default, one at least as tight as 5', async () => {
    // The fixtures were written by those builds (generator 3, the default at 629f6b9; generator
    // 4 at 5573bff) for { kind: 'faces', value: 300 } on spot.obj.
    const core = await loadCoreForTests();
    const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
    const cages = [];
    for (const [generator, file] of [[3, 'spot_cage300_generator3_629f6b9.obj'], [4, 'spot_cage300_generator4_5573bff.obj']] as const) {
      const reference = parseObj('ref.obj', readFileSync(fixturePath(file)));
      const cage = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator });
      expect(Array.from(cage.triangles)).toEqual(Array.from(reference.triangles));
      expect(Array.from(cage.positions)).toEqual(Array.from(reference.positions));
      cages.push(cage);
    }
    const [v3, v4] = cages;
    const byDefault = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300 });
    const v5 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 5 });
    const v6 = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 6 });
    expect(Array.from(byDefault.positions)).toEqual(Array.from(v6.positions));
    expect(v4.positions.length === v3.positions.length && v4.positions.every((x, i) => x === v3.positions[i])).toBe(false);
    const q4 = evaluateCage(core, mesh.positions, mesh.triangles, v4.positions, v4.triangles);
    expect(q4).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
    const q5 = evaluateCage(core, mesh.positions, mesh.triangles, v5.positions, v5.triangles);
    expect(q5).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
    expect(q5.volumeRatio).toBeLessThanOrEqual(q4.volumeRatio);
    const q6 = evaluateCage(core, mesh.positions, mesh.triangles, v6.positions, v6.triangles);
    expect(q6).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
    expect(q6.volumeRatio).toBeLessThanOrEqual(q5.volumeRatio);
  });

  it('links record the version: format 2 without it means 2, with it the version written', async () => {
    const rest = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const pose = (settings: CageSettings, version: 1 | 2) => ({
      version, mesh: { kind: 'sample' as const, id: 'spot' }, cage: { kind: 'generated' as const, settings },
      camera: { position: [0, 0, 3] as [number, number, number], target: [0, 0, 0] as [number, number, number] },
      restCage: rest, cagePositions: rest,
    });
    for (const version of [1, 2] as const) {
      for (const generator of [1, 2, 3, 4, 5, 6]) {
        const link = await decodeShareLink(await encodeShareLink(pose({ kind: 'faces', value: 300, generator }, version)));
        expect(link.cage).toEqual({ kind: 'generated', settings: { kind: 'faces', value: 300, generator } });
      }
    }
    // Settings without a version are today's generator, and a format-2 link of them is as before.
    const plain = await encodeShareLink(pose({ kind: 'faces', value: 300 }, 2));
    expect(plain).toBe(await encodeShareLink(pose({ kind: 'faces', value: 300, generator: CAGE_GENERATOR_VERSION }, 2)));
    expect((await decodeShareLink(plain)).cage).toEqual({ kind: 'generated', settings: { kind: 'faces', value: 300, generator: CAGE_GENERATOR_VERSION } });
  });
});

describe('generator 5: s_F chooses only the face count; the symmetry option', () => {
  it('an old generator-4 s_F link (made at b890567) rebuilds its loose cage bit for bit and applies its pose', async () => {
    const core = await loadCoreForTests();
    const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
    const link = await decodeShareLink(readFileSync(fixturePath('links/v2_spot_sF05_generator4.txt'), 'utf8').trim());
    expect(link.cage).toEqual({ kind: 'generated', settings: { kind: 'sparseness', value: 0.5, generator: 4 } });
    if (link.cage.kind !== 'generated') throw new Error('a generated cage');
    const rebuilt = generateCage(core, mesh.positions, mesh.triangles, link.cage.settings);
    const reference = parseObj('ref.obj', readFileSync(fixturePath('spot_sF05_generator4_b890567.obj')));
    expect(Array.from(rebuilt.triangles)).toEqual(Array.from(reference.triangles));
    expect(Array.from(rebuilt.positions)).toEqual(Array.from(reference.positions));
    // The link's pose (a stretch by 1.25 in x) lands on the rebuilt cage.
    const posed = applyDisplacement(rebuilt.positions, link.displacement);
    const step = link.displacement.step;
    for (let i = 0; i < posed.length; i++) expect(Math.abs(posed[i] - rebuilt.positions[i] * (i % 3 === 0 ? 1.25 : 1))).toBeLessThanOrEqual(step);
  });

  it('today s_F gives the cage of its face count as a target, far tighter than generator 4', async () => {
    const core = await loadCoreForTests();
    const mesh = parseObj('cow.obj', readFileSync(fixturePath('cow.obj')));
    const old = generateCage(core, mesh.positions, mesh.triangles, { kind: 'sparseness', value: 0.5, generator: 4 });
    const now = generateCage(core, mesh.positions, mesh.triangles, { kind: 'sparseness', value: 0.5 });
    const faces = old.triangles.length / 3;
    const target = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: faces });
    expect(Array.from(now.positions)).toEqual(Array.from(target.positions));
    expect(Array.from(now.triangles)).toEqual(Array.from(target.triangles));
    const rate = (c: typeof old) => evaluateCage(core, mesh.positions, mesh.triangles, c.positions, c.triangles);
    const qOld = rate(old), qNow = rate(now);
    expect(qNow).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
    expect(qNow.meanDistance).toBeLessThan(qOld.meanDistance / 4);
    expect(qNow.volumeRatio).toBeLessThan(1.3);
  });

  it('checks the symmetry with the rest of the settings', () => {
    for (const symmetry of ['x', 'y', 'z'] as const) expect(cageSettingsProblem({ kind: 'faces', value: 300, symmetry })).toBeNull();
    for (const symmetry of ['w', 0, '', null]) expect(cageSettingsProblem({ kind: 'faces', value: 300, symmetry })).toBe(`the cage symmetry ${String(symmetry)} is not one of x, y, z`);
    expect(cageSettingsProblem({ kind: 'faces', value: 300, symmetry: 'x', generator: 4 })).toBe('the cage symmetry needs generator version 5 or later (got 4)');
    expect(describeCageSettings({ kind: 'faces', value: 300, symmetry: 'x' })).toBe('300 target faces, symmetric in x');
  });

  it('a symmetric cage pairs its vertices with their reflections, and links and sessions carry the option', async () => {
    const core = await loadCoreForTests();
    const mesh = parseObj('man.obj', readFileSync(fixturePath('man.obj')));
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < mesh.positions.length; i += 3) { lo = Math.min(lo, mesh.positions[i]); hi = Math.max(hi, mesh.positions[i]); }
    const settings: CageSettings = { kind: 'faces', value: 500, symmetry: 'x' };
    const cage = generateCage(core, mesh.positions, mesh.triangles, settings);
    const plain = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 500 });
    const q = evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles);
    expect(q).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
    expect(cageMirrorPairedFraction(core, cage.positions, cage.triangles, 'x', (lo + hi) / 2)).toBeGreaterThanOrEqual(0.95);
    expect(cageMirrorPairedFraction(core, plain.positions, plain.triangles, 'x', (lo + hi) / 2)).toBeLessThan(0.5);
    const pose = { version: 2 as const, mesh: { kind: 'sample' as const, id: 'man' }, cage: { kind: 'generated' as const, settings },
      camera: { position: [0, 0, 3] as [number, number, number], target: [0, 0, 0] as [number, number, number] }, restCage: cage.positions, cagePositions: cage.positions };
    const decoded = await decodeShareLink(await encodeShareLink(pose));
    expect(decoded.cage).toEqual({ kind: 'generated', settings: { ...settings, generator: CAGE_GENERATOR_VERSION } });
    if (decoded.cage.kind !== 'generated') throw new Error('a generated cage');
    const again = generateCage(core, mesh.positions, mesh.triangles, decoded.cage.settings);
    expect(Array.from(again.positions)).toEqual(Array.from(cage.positions));
    const shown = {
      mesh: { origin: { kind: 'sample', id: 'man' }, mesh: { name: 'man.obj' } },
      cage: { name: 'generated cage', source: 'generated', positions: cage.positions, triangles: cage.triangles, settings },
      pose: { positions: cage.positions }, camera: { position: [0, 0, 3], target: [0, 0, 0] }, coordinates: 'mvc',
    } as unknown as ShownState;
    expect(upgradeSession(sessionOf(shown))?.cage.settings).toEqual({ ...settings, generator: CAGE_GENERATOR_VERSION });
  });
});

describe('links and sessions made before CageSettings', () => {
  // Made by the app before this change (commit f09d58e), from a 4-vertex rest cage.
  const oldLinks: Array<[string, object, unknown]> = [
    ['v1.ILuib2NgKS7IL2FkTgODa_YHmBgQwMEBicPAsson4kXVtt12jIyv9ggxMDABAA', { sparseness: 0.35, targetFaces: 320 }, { kind: 'faces', value: 320, generator: 1 }],
    ['v1.3U6lL2NgKS7IL2FkTAODZ_YMCODggMRhYFnlE_GiattuO0bGV3uEGBiYAA', { sparseness: 0.7 }, { kind: 'sparseness', value: 0.7, generator: 1 }],
    ['v1.rciZFWNgKS7IL2Fk-sXIgAAODkgcBpZVPhEvqrbttmNkfLVHiIGBCQA', { targetFaces: 250 }, { kind: 'faces', value: 250, generator: 1 }],
    ['v1.OXsuvWNgKS7IL2FkQAIODsg8llU-ES-qtu22Y2R8tUeIgYEJAA', {}, { kind: 'sparseness', value: 0.5, generator: 1 }],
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
    expect(upgradeSession(v1({ sparseness: 0.5, targetFaces: 400 }))?.cage.settings).toEqual({ kind: 'faces', value: 400, generator: 1 });
    expect(upgradeSession(v1({ sparseness: 0.3 }))?.cage.settings).toEqual({ kind: 'sparseness', value: 0.3, generator: 1 });
    const upgraded = upgradeSession(v1({ targetFaces: 200 }))!;
    expect(upgraded.version).toBe(SESSION_VERSION);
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

  it('gives sessions before version 4 generator 1 and version 4 ones without it generator 2', () => {
    const faces = { kind: 'faces', value: 300 };
    const at = (version: number, settings: object) => ({ ...v1(undefined), version, coordinates: 'mvc', cage: { ...cage, settings } });
    expect(upgradeSession(at(2, faces))?.cage.settings).toEqual({ ...faces, generator: 1 });
    expect(upgradeSession(at(3, faces))?.cage.settings).toEqual({ ...faces, generator: 1 });
    expect(upgradeSession(at(4, faces))?.cage.settings).toEqual({ ...faces, generator: 2 });
    expect(upgradeSession(at(4, { ...faces, generator: 1 }))?.cage.settings).toEqual({ ...faces, generator: 1 });
    expect(upgradeSession(at(4, { ...faces, generator: 99 }))).toBeNull();
  });

  it('saves the generator version with a generated cage, so the session reopens with today\'s generator', () => {
    const shown = {
      mesh: { origin: { kind: 'sample', id: 'spot' }, mesh: { name: 'spot.obj' } },
      cage: { name: 'generated cage', source: 'generated', positions: new Float64Array(12), triangles: new Int32Array(12), settings: { kind: 'faces', value: 300 } },
      pose: { positions: new Float64Array(12) }, camera: { position: [0, 0, 3], target: [0, 0, 0] }, coordinates: 'mvc',
    } as unknown as ShownState;
    const saved = sessionOf(shown);
    expect(saved.cage.settings).toEqual({ kind: 'faces', value: 300, generator: CAGE_GENERATOR_VERSION });
    expect(upgradeSession(saved)?.cage.settings).toEqual({ kind: 'faces', value: 300, generator: CAGE_GENERATOR_VERSION });
  });

  it('keeps the Precision of a session, and opens records without it (or with one it does not know) as auto', () => {
    const shown = {
      mesh: { origin: { kind: 'sample', id: 'spot' }, mesh: { name: 'spot.obj' } },
      cage: { name: 'spot_cage', source: 'sample', positions: new Float64Array(12), triangles: new Int32Array(12) },
      pose: { positions: new Float64Array(12) }, camera: { position: [0, 0, 3], target: [0, 0, 0] }, coordinates: 'mvc', weightStore: 'float16',
    } as unknown as ShownState;
    const saved = sessionOf(shown);
    expect(saved.precision).toBe('float16');
    expect(upgradeSession(saved)?.precision).toBe('float16');
    const older = { ...v1(undefined, 'sample'), version: 4, coordinates: 'mvc' }; // saved before Precision
    expect(upgradeSession(older)).not.toBeNull();
    expect(upgradeSession(older)?.precision).toBeUndefined();
    const unknown = upgradeSession({ ...older, precision: 'float8' });
    expect(unknown).not.toBeNull();
    expect(unknown).not.toHaveProperty('precision');
    expect(upgradeSession({ ...older, precision: 'toString' })).not.toHaveProperty('precision');
  });

  it('opens a version 3 session (before keys) without an animation, and keeps a version 4 one', () => {
    const v3 = { ...v1(undefined, 'sample'), version: 3, coordinates: 'mvc' };
    const opened = upgradeSession(v3)!;
    expect(opened.version).toBe(SESSION_VERSION);
    expect(opened.animation).toBeUndefined();
    const animation = { settings: { duration: 2, fps: 24, loop: false, interpolation: 'linear' }, playhead: 0.5, keys: [{ time: 0.5, pose: new Float64Array(12), stretch: [1, 1, 1] }] };
    expect(upgradeSession({ ...v3, version: 4, animation })?.animation).toEqual(animation);
  });

  it('keeps an edited cage and the cage it was edited from (version 5), and refuses a damaged one', () => {
    const base = { name: 'generated cage', source: 'generated', positions: new Float64Array(12), triangles: new Int32Array(12), settings: { kind: 'faces', value: 300 } };
    const shown = {
      mesh: { origin: { kind: 'sample', id: 'spot' }, mesh: { name: 'spot.obj' } },
      cage: { name: 'generated cage (edited)', source: 'edited', positions: new Float64Array(15).fill(1), triangles: new Int32Array(18), edit: { base, keptVertices: Int32Array.of(0, 1, 3) } },
      pose: { positions: new Float64Array(15) }, camera: { position: [0, 0, 3], target: [0, 0, 0] }, coordinates: 'mvc',
    } as unknown as ShownState;
    const saved = upgradeSession(structuredClone(sessionOf(shown)))!;
    expect(saved.version).toBe(SESSION_VERSION);
    const cage = cageOfSession(saved);
    expect(cage.source).toBe('edited');
    expect([...cage.positions]).toEqual([...shown.cage.positions]);
    expect([...cage.edit!.keptVertices]).toEqual([0, 1, 3]);
    expect(cage.edit!.base.settings).toEqual({ kind: 'faces', value: 300, generator: CAGE_GENERATOR_VERSION });
    expect(cage.edit!.base.positions.length).toBe(12);
    const damaged = structuredClone(sessionOf(shown)) as unknown as { cage: { edit: { keptVertices: unknown } } };
    damaged.cage.edit.keptVertices = [0, 1, 3];
    expect(upgradeSession(damaged)).toBeNull();
  });
});
