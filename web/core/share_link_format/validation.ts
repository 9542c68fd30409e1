// Validation shared by the encoder (so no bad link is ever made) and the decoder: every field a
// link names, with the reason a bad one is refused.
import { cageSettingsProblem } from '../cage';
import { AnimationError, checkAnimationSettings, checkKeys, type AnimationSettings, type KeyData } from '../animation/key_track';
import { isValidStretch } from '../animation/cage_stretch';
import { fail } from './errors';
import type { ShareCageRef, ShareCamera, ShareMeshRef, Vec3 } from './types';

const sampleId = /^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$/;
const hex64 = /^[0-9a-f]{64}$/;

function checkSampleId(what: string, id: string): void {
  if (!sampleId.test(id)) fail(`${what} sample id '${id.slice(0, 80)}' is not valid (letters, digits, '_', '-', '.', at most 64)`);
}

function checkFileName(what: string, name: string): void {
  if (name.length === 0 || name.length > 255) fail(`${what} file name must have 1 to 255 characters`);
  // eslint-disable-next-line no-control-regex
  if (/[\u0000-\u001f\u007f/\\]/.test(name)) fail(`${what} file name contains a control character or a slash`);
}

function checkUrl(url: string): void {
  if (url.length > 2048) fail('the mesh URL is longer than 2048 characters');
  let parsed: URL;
  try {
    parsed = new URL(url);
  } catch {
    return fail(`the mesh URL '${url.slice(0, 80)}' is not a valid absolute URL`);
  }
  if (parsed.protocol !== 'http:' && parsed.protocol !== 'https:') {
    fail(`the mesh URL must be http or https (got '${parsed.protocol}')`);
  }
}

export function checkMesh(mesh: ShareMeshRef): void {
  switch (mesh.kind) {
    case 'sample': return checkSampleId('mesh', mesh.id);
    case 'url': return checkUrl(mesh.url);
    case 'file':
      checkFileName('mesh', mesh.name);
      if (!hex64.test(mesh.sha256)) fail('the mesh SHA-256 must be 64 lowercase hex digits');
      return;
    default: fail(`unknown mesh kind '${(mesh as { kind: unknown }).kind}'`);
  }
}

export function checkCage(cage: ShareCageRef): void {
  switch (cage.kind) {
    case 'sample': return checkSampleId('cage', cage.id);
    case 'generated': {
      const problem = cageSettingsProblem(cage.settings);
      if (problem) fail(problem);
      return;
    }
    case 'file':
      checkFileName('cage', cage.name);
      if (!hex64.test(cage.sha256)) fail('the cage SHA-256 must be 64 lowercase hex digits');
      return;
    default: fail(`unknown cage kind '${(cage as { kind: unknown }).kind}'`);
  }
}

function checkVec(what: string, v: unknown): void {
  if (!Array.isArray(v) || v.length !== 3 || !v.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) < 3e38)) {
    fail(`the camera ${what} must be 3 finite numbers`);
  }
}

export function checkCamera(c: ShareCamera): void {
  checkVec('position', c.position);
  checkVec('target', c.target);
  if (c.up !== undefined) {
    checkVec('up vector', c.up);
    if (c.up[0] === 0 && c.up[1] === 0 && c.up[2] === 0) fail('the camera up vector is zero');
  }
  if (c.position.every((x, i) => x === c.target[i])) fail('the camera position equals its target');
  if (c.fov !== undefined && !(Number.isFinite(c.fov) && c.fov > 0 && c.fov < 180)) {
    fail(`the camera field of view ${c.fov} is not between 0 and 180 degrees`);
  }
}

export function checkStretch(s: Vec3): void {
  if (!isValidStretch(s)) fail('stretch factors must be 3 numbers from 1/64 to 64');
}

/** Key and settings validation (key_track.ts) as link errors. */
export function checkAnimation(a: { settings: unknown; playhead: number; keys: KeyData[] }, vertexCount: number): AnimationSettings {
  try {
    const settings = checkAnimationSettings(a.settings);
    checkKeys(a.keys, vertexCount, settings.duration);
    if (!(a.playhead >= 0 && a.playhead <= settings.duration)) fail(`the playhead ${a.playhead} s is outside the clip (0 to ${settings.duration} s)`);
    return settings;
  } catch (e) {
    if (e instanceof AnimationError) return fail(`the animation in the link is not valid: ${e.reason}`);
    throw e;
  }
}
