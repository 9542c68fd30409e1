// A small real animation for the glTF and CLI tests: Spot (UV seams) bound to its 102-vertex
// cage with the real wasm MVC weights, three keys that turn the head and the tail end of the
// cage and one that also stretches it.
import { readFileSync } from 'node:fs';
import { parseObj } from '../../../web/core/obj_parser';
import { computeWeights } from '../../../web/core/mvc';
import { Interpolator } from '../../../web/core/interpolator';
import { KeyTrack, type AnimationSettings } from '../../../web/core/animation/key_track';
import { CurveEvaluator } from '../../../web/core/animation/cage_curve';
import type { ParsedMesh } from '../../../web/core/mesh_types';
import type { ProjectData } from '../../../web/core/gltf/project_data';
import { fixturePath, loadCoreForTests } from './load_core';

/** Rotates the cage vertices with coordinate `axis` beyond `fraction` of the box by `degrees`. */
export function rotateBeyond(rest: Float64Array, fraction: number, degrees: number, axis = 0): Float64Array {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < rest.length; i++) { lo[i % 3] = Math.min(lo[i % 3], rest[i]); hi[i % 3] = Math.max(hi[i % 3], rest[i]); }
  const cut = lo[axis] + fraction * (hi[axis] - lo[axis]);
  const u = (axis + 1) % 3;
  const pu = (lo[u] + hi[u]) / 2;
  const a = (degrees * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  const out = rest.slice();
  for (let v = 0; v < rest.length / 3; v++) {
    const x = rest[3 * v + axis] - cut, y = rest[3 * v + u] - pu;
    if (fraction >= 0.5 ? x <= 0 : x >= 0) continue;
    out[3 * v + axis] = cut + c * x - s * y;
    out[3 * v + u] = pu + s * x + c * y;
  }
  return out;
}

export interface AnimationFixture {
  mesh: ParsedMesh;
  cage: ParsedMesh;
  track: KeyTrack;
  settings: AnimationSettings;
  interpolator: Interpolator;
  keyMeshes: Float32Array[];
  project: ProjectData;
  diagonal: number;
  /** The app's mesh at time t: W · curve(t), as a copy. */
  appMesh(t: number, settings?: AnimationSettings): Float32Array;
}

export async function spotAnimation(interpolation: 'spline' | 'linear' = 'spline'): Promise<AnimationFixture> {
  const core = await loadCoreForTests();
  const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
  const cage = parseObj('spot_cage200.obj', readFileSync(fixturePath('spot_cage200.obj')));
  const settings: AnimationSettings = { duration: 3, fps: 30, loop: true, interpolation };
  const track = new KeyTrack(cage.positions);
  track.add(0.4, rotateBeyond(cage.positions, 0.75, 25), [1, 1, 1], settings.duration);
  track.add(1.1, rotateBeyond(rotateBeyond(cage.positions, 0.75, -20), 0.2, 30), [1, 1.2, 1], settings.duration);
  track.add(2.5, rotateBeyond(cage.positions, 0.2, -35, 2), [1, 1, 1], settings.duration);
  const n = mesh.positions.length / 3, c = cage.positions.length / 3;
  const interpolator = new Interpolator(core, mesh.positions, cage.positions);
  interpolator.setCoordinateColumns(0, computeWeights(core, mesh.positions, cage.positions, cage.triangles), n);
  const keyMeshes = track.displayed.map((d) => interpolator.full(d).slice());
  const project: ProjectData = {
    coordinates: 'mvc',
    cage: { positions: cage.positions, triangles: cage.triangles },
    settings,
    keys: track.snapshot(),
  };
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < mesh.positions.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], mesh.positions[i]); hi[i % 3] = Math.max(hi[i % 3], mesh.positions[i]);
  }
  const curve = new CurveEvaluator();
  const display = new Float64Array(3 * c);
  return {
    mesh, cage, track, settings, interpolator, keyMeshes, project,
    diagonal: Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]),
    appMesh(t, s = settings) {
      curve.evaluate(track.times, track.displayed, s.interpolation, t, display);
      return interpolator.full(display).slice();
    },
  };
}

/** Largest coordinate difference. */
export function maxDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) throw new Error(`lengths differ: ${a.length} vs ${b.length}`);
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}
