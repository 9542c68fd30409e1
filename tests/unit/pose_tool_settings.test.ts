// The posing tools' settings as sessions store them: read back exactly, each invalid field at its
// default (a damaged or hand-edited record still opens), and records from before version 6
// (no tool settings) open with none, so the tools keep their defaults.
import { describe, expect, it } from 'vitest';
import { defaultPoseToolSettings, poseToolSettingsFrom, type PoseToolSettings } from '../../web/app/interaction/pose_tools';
import { upgradeSession } from '../../web/app/session_format';

const custom: PoseToolSettings = {
  mirror: 'x', softRadius: 0.3, falloff: 'linear', pivot: 'joint', gizmo: 'rotate', gizmoSpace: 'view', snapMove: 0.25, snapDegrees: 45,
};

describe('pose tool settings from a record', () => {
  it('reads valid settings back exactly', () => {
    expect(poseToolSettingsFrom(structuredClone(custom))).toEqual(custom);
  });

  it('puts each invalid or missing field at its default and keeps the valid ones', () => {
    const defaults = defaultPoseToolSettings();
    for (const [field, bad] of [
      ['mirror', 'w'], ['softRadius', -1], ['softRadius', NaN], ['softRadius', '0.3'], ['falloff', 'cubic'], ['pivot', 'cursor'],
      ['gizmo', 'move'], ['gizmoSpace', 'local'], ['snapMove', 0], ['snapMove', 2], ['snapDegrees', 0.5], ['snapDegrees', 180],
    ] as const) {
      const read = poseToolSettingsFrom({ ...custom, [field]: bad });
      expect(read[field], `${field} = ${String(bad)}`).toEqual(defaults[field]);
      expect({ ...read, [field]: custom[field] }).toEqual(custom);
    }
    expect(poseToolSettingsFrom(null)).toEqual(defaults);
    expect(poseToolSettingsFrom('mirror x')).toEqual(defaults);
    expect(poseToolSettingsFrom({ mirror: 'y' })).toEqual({ ...defaults, mirror: 'y' });
  });
});

describe('sessions with tool settings', () => {
  const record = (version: number, extra: object) => ({
    version, mesh: { kind: 'sample', id: 'man' }, coordinates: 'mvc', savedAt: 1,
    cage: { name: 'man cage', source: 'sample', positions: new Float64Array(12), triangles: new Int32Array([0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2]) },
    pose: { positions: new Float64Array(12) }, ...extra,
  });

  it('a version 6 record gives its settings back, invalid fields at their defaults', () => {
    expect(upgradeSession(record(6, { poseTools: custom }))?.poseTools).toEqual(custom);
    expect(upgradeSession(record(6, { poseTools: { ...custom, pivot: 42 } }))?.poseTools).toEqual({ ...custom, pivot: 'centre' });
  });

  it('a version 5 record (before tool settings) opens with none', () => {
    const upgraded = upgradeSession(record(5, {}));
    expect(upgraded?.version).toBe(6);
    expect(upgraded).not.toHaveProperty('poseTools');
  });
});
