// `cagedeform animate MESH CAGE POSE1 POSE2 ... --times T1,T2,... --out anim.glb`: the GLB the
// page exports for those keys (each POSE is a cage in the rest cage's vertex order): the mesh
// with one morph target per key and the weight animation that plays the app's curve.
import { writeFile } from 'node:fs/promises';
import { numberOption, parseWithList } from './args';
import { CliError, readMesh } from './node_core';
import { prepareCage } from './prepare_cage';
import { bindOnThreads } from './thread_bind';
import {
  ANIMATION_LIMITS, AnimationError, DEFAULT_ANIMATION_SETTINGS, KeyTrack, checkAnimationSettings,
} from '../core/animation/key_track';
import { NO_STRETCH } from '../core/animation/cage_stretch';
import { writeAnimationGlb } from '../core/gltf/glb_writer';

export const animateHelp =
  'animate MESH CAGE POSE1 POSE2 ... --times T1,T2,... --out anim.glb [--interpolation spline|linear] [--duration S] [--fps F]   keyframed cage poses as an animated GLB';

export async function animateCommand(args: string[]): Promise<object> {
  const { values, files, list } = parseWithList(
    args,
    { out: { type: 'string' }, times: { type: 'string' }, interpolation: { type: 'string' }, duration: { type: 'string' }, fps: { type: 'string' } },
    ['MESH', 'CAGE'],
    'POSE1 [POSE2 ...]',
  );
  if (typeof values.out !== 'string') throw new CliError('--out anim.glb is required');
  if (typeof values.times !== 'string') throw new CliError('--times T1,T2,... is required (one time in seconds per pose)');
  const times = values.times.split(',').map((t) => Number(t.trim()));
  if (times.some((t) => !Number.isFinite(t) || t < 0)) throw new CliError(`--times must be numbers of seconds >= 0 (got ${values.times})`);
  if (times.length !== list.length) throw new CliError(`--times gives ${times.length} times for ${list.length} poses`);
  const lastTime = Math.max(...times);
  let settings;
  try {
    settings = checkAnimationSettings({
      ...DEFAULT_ANIMATION_SETTINGS,
      interpolation: values.interpolation ?? DEFAULT_ANIMATION_SETTINGS.interpolation,
      duration: numberOption(values.duration, 'duration', ANIMATION_LIMITS.minDuration, ANIMATION_LIMITS.maxDuration) ?? Math.max(lastTime, ANIMATION_LIMITS.minDuration),
      fps: numberOption(values.fps, 'fps', ANIMATION_LIMITS.minFps, ANIMATION_LIMITS.maxFps) ?? DEFAULT_ANIMATION_SETTINGS.fps,
    });
  } catch (error) {
    throw error instanceof AnimationError ? new CliError(error.reason) : error;
  }

  const start = performance.now();
  const mesh = await readMesh(files[0]);
  const restCage = await readMesh(files[1]);
  const cage = await prepareCage(restCage);
  const track = new KeyTrack(cage.positions);
  for (let k = 0; k < list.length; k++) {
    const pose = await readMesh(list[k]);
    if (pose.positions.length !== cage.positions.length)
      throw new CliError(`${pose.name} has ${pose.positions.length / 3} vertices but the cage has ${cage.positions.length / 3}: not a pose of the same cage`);
    // Same vertex count is not enough: another cage of 102 vertices is not a pose of this one.
    if (pose.triangles.length > 0 && !sameIndices(pose.triangles, restCage.triangles))
      throw new CliError(`${pose.name} has other faces than ${restCage.name}: not a pose of the same cage (a pose keeps the cage's vertex order and faces)`);
    if (track.indexAt(times[k]) >= 0) throw new CliError(`two poses are at ${times[k]} s: give each key its own time`);
    try {
      track.add(times[k], pose.positions, NO_STRETCH, settings.duration);
    } catch (error) {
      throw error instanceof AnimationError ? new CliError(error.reason) : error;
    }
  }
  const interpolator = await bindOnThreads(mesh.positions, cage, 'mvc');
  let result;
  try {
    const keyMeshes = track.displayed.map((display) => interpolator.full(display).slice());
    result = await writeAnimationGlb({
      mesh,
      keyMeshes,
      project: { coordinates: 'mvc', cage, settings, keys: track.snapshot() },
    });
  } finally {
    interpolator.dispose();
  }
  await writeFile(values.out, result.bytes);
  return {
    keys: track.length,
    morphTargets: result.morphTargets,
    bytes: result.bytes.length,
    seconds: Math.round(performance.now() - start) / 1000,
    vertices: mesh.positions.length / 3,
    glbVertices: result.vertices,
    interpolation: settings.interpolation,
    duration: settings.duration,
    out: values.out,
  };
}

function sameIndices(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
