// Share links: a pose (which mesh, which cage, how the cage is moved, the camera) packed into the
// URL fragment, the text after `#`.
//
// Fragment: `v2.` + base64url( CRC-32 (4 bytes, big endian) + deflate-raw(payload) ).
// - `v2` is the format version, readable before anything else so that a link from a newer app
//   says so. The CRC-32 covers the version text and the compressed bytes, so any changed
//   character is caught (CRC-32 detects every error burst up to 32 bits); it needs no secure
//   context, unlike crypto.subtle. It is not a signature: links are not secret or trusted, and
//   every decoded field is validated.
// - Payload: mesh and cage references (kind byte + length-prefixed UTF-8 strings, a raw SHA-256
//   for files), the camera (float32), then the cage displacement: current - rest per coordinate,
//   quantised with step = (rest bounding-box diagonal) / 2^20, so the reconstruction error is at
//   most step/2 = diagonal * 4.8e-7 per coordinate, far below 1e-4 of the diagonal. Vertices are
//   written as runs: a count of unmoved vertices (all three steps 0), a count of moved ones and
//   for each moved vertex its three steps as zigzag varints of the difference from the previous
//   moved vertex (neighbouring vertices move alike). deflate-raw (CompressionStream, in Node 20
//   and browsers) squeezes what is left.
// - Optional tagged sections follow the displacement: 'S' the stretch (three f64), and since
//   format 2 'A' the animation: settings, playhead and every key (time, stretch, and its cage
//   displacement quantised as above, written as runs of the difference from the previous key's
//   steps or from the current pose's, whichever differs in fewer vertices — keys differ only
//   where the pose changed, and the current pose is often a key). Format 1 links (no 'A') open.
// - Decoding stops reading the DecompressionStream past MAX_SHARE_PAYLOAD_BYTES ("too large").
// The rest cage is not in the link: the receiver rebuilds it (sample, generated or file) and
// applyDisplacement() checks that it matches (vertex count and size). A generated cage is named
// by its settings and generator version (a version flag; absent: 1 in format 1, 2 in format 2).

import { cageGeneratorOf, cageSettingsFromLegacy, cageSettingsProblem, type CageSettings } from './cage';
import {
  AnimationError, checkAnimationSettings, checkKeys, type AnimationSettings, type KeyData,
} from './animation/key_track';
import { isValidStretch, type Stretch } from './animation/cage_stretch';
import { COORDINATE_KINDS, type CoordinateKind } from './coordinate_kind';

/** The link format this code writes (and the newest it reads; format 1 links open too). */
export const SHARE_LINK_VERSION = 2;
/** Longest fragment accepted (characters), far above any real pose (typically < 2,000). */
export const MAX_SHARE_LINK_CHARS = 1 << 20;
/** Largest decompressed payload accepted (4 MiB): stops decompression bombs. */
export const MAX_SHARE_PAYLOAD_BYTES = 4 << 20;
/** Largest cage a link can move. */
export const MAX_SHARE_CAGE_VERTICES = 200_000;
/** Quantisation: the step is the rest cage's bounding-box diagonal divided by this. */
export const SHARE_STEPS_PER_DIAGONAL = 2 ** 20;

export type ShareMeshRef =
  | { kind: 'sample'; id: string }
  | { kind: 'url'; url: string }
  | { kind: 'file'; name: string; sha256: string };

export type ShareCageRef =
  | { kind: 'sample'; id: string }
  | { kind: 'generated'; settings: CageSettings }
  | { kind: 'file'; name: string; sha256: string };

export type Vec3 = [number, number, number];

export interface ShareCamera {
  position: Vec3;
  target: Vec3;
  up?: Vec3;
  /** Vertical field of view in degrees, in (0, 180). */
  fov?: number;
}

/** The animation a link carries: settings, playhead and keys (full poses, before stretch). */
export interface ShareAnimation {
  settings: AnimationSettings;
  /** Seconds, in [0, duration]. */
  playhead: number;
  keys: KeyData[];
}

/** The keys of a decoded link, quantised, to be applied with applyKeys(). */
export interface EncodedAnimation {
  settings: AnimationSettings;
  playhead: number;
  keys: Array<{ time: number; stretch: Stretch; displacement: CageDisplacement }>;
}

/** What encodeShareLink() needs. */
export interface SharePose {
  /** The format to write: 2 (SHARE_LINK_VERSION), or 1 for a link without keys that older apps open. */
  version: 1 | 2;
  mesh: ShareMeshRef;
  cage: ShareCageRef;
  /** #V by 3 rest cage positions (not encoded; the receiver rebuilds them). */
  restCage: Float64Array;
  /** #V by 3 current cage positions (before `stretch`, when one is given). */
  cagePositions: Float64Array;
  camera: ShareCamera;
  /**
   * Per-axis stretch factors about the rest cage's barycentre, applied after the displacement.
   * Kept apart because a stretch moves every vertex: as a displacement it would make the link
   * long, as three numbers it costs 25 bytes. Omitted or [1, 1, 1]: no stretch.
   */
  stretch?: Vec3;
  /** Keyframes, when there are any. */
  animation?: ShareAnimation;
  /** The coordinates the mesh is bound with; omitted (or 'mvc'): mean value coordinates. */
  coordinates?: CoordinateKind;
}

/** A quantised cage displacement, to be applied with applyDisplacement(). */
export interface CageDisplacement {
  vertexCount: number;
  /** Quantisation step (rest diagonal / SHARE_STEPS_PER_DIAGONAL). */
  step: number;
  /** #V by 3 displacements in steps. */
  steps: Int32Array;
}

/** What decodeShareLink() returns: the pose without the rest cage. */
export interface DecodedSharePose {
  /** The format the link was written in. */
  version: 1 | 2;
  mesh: ShareMeshRef;
  cage: ShareCageRef;
  displacement: CageDisplacement;
  camera: ShareCamera;
  stretch?: Vec3;
  animation?: EncodedAnimation;
  /** Absent in links made before Green coordinates (and in MVC links): mean value coordinates. */
  coordinates?: CoordinateKind;
}

/** A link that cannot be made or read, with the reason (`reason`) in plain words. */
export class ShareLinkError extends Error {
  constructor(readonly reason: string) {
    super('share link: ' + reason);
    this.name = 'ShareLinkError';
  }
}

const fail = (reason: string): never => { throw new ShareLinkError(reason); };
const damaged = (why: string): never => fail(`the link is damaged or was edited (${why})`);

// ---------------------------------------------------------------------------------------------
// Validation shared by the encoder (so no bad link is ever made) and the decoder.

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

function checkMesh(mesh: ShareMeshRef): void {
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

function checkCage(cage: ShareCageRef): void {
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

function checkCamera(c: ShareCamera): void {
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

/**
 * Quantisation step for a rest cage: its bounding-box diagonal / SHARE_STEPS_PER_DIAGONAL.
 * @param[in] rest  #V by 3 rest cage positions
 */
export function quantizationStep(rest: Float64Array): number {
  if (rest.length === 0 || rest.length % 3 !== 0) fail('the rest cage must have at least one vertex (3 numbers each)');
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = 0; i < rest.length; i += 3) {
    const x = rest[i], y = rest[i + 1], z = rest[i + 2];
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) fail(`rest cage vertex ${i / 3 + 1} is not finite`);
    if (x < x0) x0 = x; if (x > x1) x1 = x;
    if (y < y0) y0 = y; if (y > y1) y1 = y;
    if (z < z0) z0 = z; if (z > z1) z1 = z;
  }
  const diagonal = Math.hypot(x1 - x0, y1 - y0, z1 - z0);
  if (!(diagonal > 0) || !Number.isFinite(diagonal)) fail('the rest cage has zero size (all vertices at one point)');
  return diagonal / SHARE_STEPS_PER_DIAGONAL;
}

/** Marks the optional stretch section after the displacement. */
const STRETCH_TAG = 0x53;
/** Marks the optional animation section (format 2). */
const ANIMATION_TAG = 0x41;
/**
 * Marks the optional coordinates section (format 2, last): one byte, the index in
 * COORDINATE_KINDS. Written only for Green, so MVC links are as before and older links (which
 * never have it) open with mean value coordinates.
 */
const COORDINATES_TAG = 0x47;
/** The optional sections, in the order they are written; each appears at most once. */
const SECTION_ORDER = [STRETCH_TAG, ANIMATION_TAG, COORDINATES_TAG];

function checkStretch(s: Vec3): void {
  if (!isValidStretch(s)) fail('stretch factors must be 3 numbers from 1/64 to 64');
}

/** Key and settings validation (key_track.ts) as link errors. */
function checkAnimation(a: { settings: unknown; playhead: number; keys: KeyData[] }, vertexCount: number): AnimationSettings {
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

// ---------------------------------------------------------------------------------------------
// Bytes

class ByteWriter {
  private buf = new Uint8Array(256);
  length = 0;
  private room(n: number): void {
    if (this.length + n <= this.buf.length) return;
    const b = new Uint8Array(Math.max(2 * this.buf.length, this.length + n));
    b.set(this.buf);
    this.buf = b;
  }
  u8(x: number): void { this.room(1); this.buf[this.length++] = x; }
  /** Unsigned LEB128 varint of a safe integer (arithmetic, so values above 2^32 work). */
  varint(x: number): void {
    while (x >= 128) { this.u8((x % 128) + 128); x = Math.floor(x / 128); }
    this.u8(x);
  }
  zigzag(x: number): void { this.varint(x >= 0 ? 2 * x : -2 * x - 1); }
  bytes(b: Uint8Array): void { this.room(b.length); this.buf.set(b, this.length); this.length += b.length; }
  string(s: string): void { const b = new TextEncoder().encode(s); this.varint(b.length); this.bytes(b); }
  f32(x: number): void { const b = new Uint8Array(4); new DataView(b.buffer).setFloat32(0, x, true); this.bytes(b); }
  f64(x: number): void { const b = new Uint8Array(8); new DataView(b.buffer).setFloat64(0, x, true); this.bytes(b); }
  result(): Uint8Array { return this.buf.slice(0, this.length); }
}

class ByteReader {
  pos = 0;
  private readonly view: DataView;
  constructor(private readonly b: Uint8Array) {
    this.view = new DataView(b.buffer, b.byteOffset, b.byteLength);
  }
  private need(n: number): void { if (this.pos + n > this.b.length) damaged('the data ends early'); }
  done(): boolean { return this.pos === this.b.length; }
  u8(): number { this.need(1); return this.b[this.pos++]; }
  varint(): number {
    let x = 0, scale = 1;
    for (let i = 0; i < 8; i++) {
      const c = this.u8();
      x += (c & 127) * scale;
      if (c < 128) return x;
      scale *= 128;
    }
    return damaged('a number is too long');
  }
  zigzag(): number { const z = this.varint(); return z % 2 === 0 ? z / 2 : -(z + 1) / 2; }
  bytes(n: number): Uint8Array { this.need(n); const out = this.b.slice(this.pos, this.pos + n); this.pos += n; return out; }
  string(max: number, what: string): string {
    const n = this.varint();
    if (n > max) fail(`the ${what} is longer than ${max} bytes`);
    try {
      return new TextDecoder('utf-8', { fatal: true }).decode(this.bytes(n));
    } catch (e) {
      if (e instanceof ShareLinkError) throw e;
      return damaged(`the ${what} is not UTF-8 text`);
    }
  }
  f32(): number { this.need(4); const x = this.view.getFloat32(this.pos, true); this.pos += 4; return x; }
  f64(): number { this.need(8); const x = this.view.getFloat64(this.pos, true); this.pos += 8; return x; }
}

const toHex = (b: Uint8Array): string => Array.from(b, (x) => x.toString(16).padStart(2, '0')).join('');
const fromHex = (s: string): Uint8Array => Uint8Array.from({ length: 32 }, (_, i) => parseInt(s.slice(2 * i, 2 * i + 2), 16));

const MESH_KINDS = ['sample', 'url', 'file'] as const;
const CAGE_KINDS = ['sample', 'generated', 'file'] as const;

function writeMesh(w: ByteWriter, mesh: ShareMeshRef): void {
  w.u8(MESH_KINDS.indexOf(mesh.kind));
  if (mesh.kind === 'sample') w.string(mesh.id);
  else if (mesh.kind === 'url') w.string(mesh.url);
  else { w.string(mesh.name); w.bytes(fromHex(mesh.sha256)); }
}

function readMesh(r: ByteReader): ShareMeshRef {
  const kind = r.u8();
  if (kind === 0) return { kind: 'sample', id: r.string(64, 'mesh sample id') };
  if (kind === 1) return { kind: 'url', url: r.string(2048, 'mesh URL') };
  if (kind === 2) return { kind: 'file', name: r.string(1024, 'mesh file name'), sha256: toHex(r.bytes(32)) };
  return fail(`unknown mesh kind ${kind}`);
}

/**
 * The generator version of a generated cage whose link does not say (flag 4 absent): format 1
 * links were all made by generator 1, format 2 links before the flag by generator 2.
 */
const IMPLIED_CAGE_GENERATOR: Record<1 | 2, number> = { 1: 1, 2: 2 };

function writeCage(w: ByteWriter, cage: ShareCageRef, format: 1 | 2): void {
  w.u8(CAGE_KINDS.indexOf(cage.kind));
  if (cage.kind === 'sample') w.string(cage.id);
  else if (cage.kind === 'file') { w.string(cage.name); w.bytes(fromHex(cage.sha256)); }
  else {
    const generator = cageGeneratorOf(cage.settings);
    const flag = generator !== IMPLIED_CAGE_GENERATOR[format] ? 4 : 0;
    if (cage.settings.kind === 'sparseness') { w.u8(1 | flag); w.f64(cage.settings.value); }
    else { w.u8(2 | flag); w.varint(cage.settings.value); }
    if (flag) w.varint(generator);
  }
}

function readCage(r: ByteReader, format: 1 | 2): ShareCageRef {
  const kind = r.u8();
  if (kind === 0) return { kind: 'sample', id: r.string(64, 'cage sample id') };
  if (kind === 2) return { kind: 'file', name: r.string(1024, 'cage file name'), sha256: toHex(r.bytes(32)) };
  if (kind !== 1) return fail(`unknown cage kind ${kind}`);
  // Flags: 1 = a sparseness follows (f64), 2 = a target face count follows (varint), 4 = the
  // generator version follows (varint; absent: IMPLIED_CAGE_GENERATOR). This app writes exactly
  // one of 1 and 2; links made before CageSettings may have both or neither, read as then.
  const flags = r.u8();
  if (flags > 7) damaged('unknown cage options');
  const sparseness = flags & 1 ? r.f64() : undefined;
  const targetFaces = flags & 2 ? r.varint() : undefined;
  const generator = flags & 4 ? r.varint() : IMPLIED_CAGE_GENERATOR[format];
  return { kind: 'generated', settings: { ...cageSettingsFromLegacy({ sparseness, targetFaces }), generator } };
}

function writeCamera(w: ByteWriter, c: ShareCamera): void {
  w.u8((c.up ? 1 : 0) | (c.fov !== undefined ? 2 : 0));
  for (const x of [...c.position, ...c.target, ...(c.up ?? [])]) w.f32(x);
  if (c.fov !== undefined) w.f32(c.fov);
}

function readCamera(r: ByteReader): ShareCamera {
  const flags = r.u8();
  if (flags > 3) damaged('unknown camera options');
  const vec = (): Vec3 => [r.f32(), r.f32(), r.f32()];
  const camera: ShareCamera = { position: vec(), target: vec() };
  if (flags & 1) camera.up = vec();
  if (flags & 2) camera.fov = r.f32();
  return camera;
}

function writeDisplacement(w: ByteWriter, d: CageDisplacement): void {
  w.varint(d.vertexCount);
  w.f64(d.step);
  writeRuns(w, d.steps, d.vertexCount);
}

/** Runs of unmoved / moved vertices, moved ones as zigzag differences from the previous moved one. */
function writeRuns(w: ByteWriter, steps: Int32Array, n: number): void {
  const moved = (v: number): boolean => steps[3 * v] !== 0 || steps[3 * v + 1] !== 0 || steps[3 * v + 2] !== 0;
  let px = 0, py = 0, pz = 0;
  for (let v = 0; v < n;) {
    let still = 0;
    while (v + still < n && !moved(v + still)) still++;
    w.varint(still);
    v += still;
    if (v === n) break;
    let run = 0;
    while (v + run < n && moved(v + run)) run++;
    w.varint(run);
    for (let k = v; k < v + run; k++) {
      const x = steps[3 * k], y = steps[3 * k + 1], z = steps[3 * k + 2];
      w.zigzag(x - px); w.zigzag(y - py); w.zigzag(z - pz);
      px = x; py = y; pz = z;
    }
    v += run;
  }
}

function readDisplacement(r: ByteReader): CageDisplacement {
  const n = r.varint();
  if (n === 0 || n > MAX_SHARE_CAGE_VERTICES) fail(`the link moves ${n} cage vertices (the limit is 1 to ${MAX_SHARE_CAGE_VERTICES.toLocaleString('en-US')})`);
  const step = r.f64();
  if (!(Number.isFinite(step) && step > 0)) damaged('the quantisation step is not a positive number');
  return { vertexCount: n, step, steps: readRuns(r, n) };
}

function readRuns(r: ByteReader, n: number): Int32Array {
  const steps = new Int32Array(3 * n);
  let px = 0, py = 0, pz = 0;
  const int32 = (x: number): number => (Math.abs(x) <= 0x7fffffff ? x : damaged('a displacement is out of range'));
  for (let v = 0; v < n;) {
    const still = r.varint();
    if (v + still > n) damaged('the vertex runs do not add up to the vertex count');
    v += still;
    if (v === n) break;
    const run = r.varint();
    if (run === 0 || v + run > n) damaged('the vertex runs do not add up to the vertex count');
    for (let k = v; k < v + run; k++) {
      px = int32(px + r.zigzag()); py = int32(py + r.zigzag()); pz = int32(pz + r.zigzag());
      steps[3 * k] = px; steps[3 * k + 1] = py; steps[3 * k + 2] = pz;
    }
    v += run;
  }
  return steps;
}

/** Steps of `pose` from `rest` (see quantizationStep), refusing what cannot be encoded. */
function quantize(rest: Float64Array, pose: Float64Array, step: number, what: string): Int32Array {
  const steps = new Int32Array(rest.length);
  for (let i = 0; i < rest.length; i++) {
    const q = Math.round((pose[i] - rest[i]) / step);
    if (!Number.isFinite(q)) fail(`${what}: cage vertex ${Math.floor(i / 3) + 1} is not finite`);
    if (Math.abs(q) > 0x7fffffff) fail(`${what}: cage vertex ${Math.floor(i / 3) + 1} moved more than 2,000 cage sizes away`);
    steps[i] = q;
  }
  return steps;
}

/** Vertices whose steps differ between a and b. */
function movedBetween(a: Int32Array, b: Int32Array): number {
  let count = 0;
  for (let v = 0; v < a.length; v += 3) if (a[v] !== b[v] || a[v + 1] !== b[v + 1] || a[v + 2] !== b[v + 2]) count++;
  return count;
}

function writeAnimation(w: ByteWriter, a: ShareAnimation, settings: AnimationSettings, rest: Float64Array, step: number, current: Int32Array): void {
  const n = rest.length / 3;
  w.u8(ANIMATION_TAG);
  w.u8((settings.loop ? 1 : 0) | (settings.interpolation === 'linear' ? 2 : 0));
  w.f64(settings.duration);
  w.f64(settings.fps);
  w.f64(a.playhead);
  w.varint(a.keys.length);
  let previous: Int32Array = new Int32Array(rest.length);
  a.keys.forEach((key, k) => {
    const steps = quantize(rest, key.pose, step, `key ${k + 1}`);
    const stretched = key.stretch.some((x) => x !== 1);
    // Each key is written against the previous key or the current pose, whichever is closer
    // (the current pose is often one of the keys).
    const fromCurrent = movedBetween(steps, current) < movedBetween(steps, previous);
    const reference = fromCurrent ? current : previous;
    w.f64(key.time);
    w.u8((stretched ? 1 : 0) | (fromCurrent ? 2 : 0));
    if (stretched) for (const x of key.stretch) w.f64(x);
    const delta = new Int32Array(rest.length);
    for (let i = 0; i < delta.length; i++) delta[i] = steps[i] - reference[i];
    writeRuns(w, delta, n);
    previous = steps;
  });
}

function readAnimation(r: ByteReader, displacement: CageDisplacement): EncodedAnimation {
  const flags = r.u8();
  if (flags > 3) damaged('unknown animation options');
  const settings = { loop: (flags & 1) !== 0, interpolation: flags & 2 ? 'linear' : 'spline', duration: r.f64(), fps: r.f64() } as AnimationSettings;
  const playhead = r.f64();
  const count = r.varint();
  if (count > 4096) damaged('too many keys');
  const n = displacement.vertexCount;
  let previous: Int32Array = new Int32Array(3 * n);
  const keys: EncodedAnimation['keys'] = [];
  for (let k = 0; k < count; k++) {
    const time = r.f64();
    const options = r.u8();
    if (options > 3) damaged(`key ${k + 1} has unknown options`);
    const stretch: Stretch = options & 1 ? [r.f64(), r.f64(), r.f64()] : [1, 1, 1];
    const reference = options & 2 ? displacement.steps : previous;
    const delta = readRuns(r, n);
    const steps = new Int32Array(3 * n);
    for (let i = 0; i < steps.length; i++) {
      const x = reference[i] + delta[i];
      if (Math.abs(x) > 0x7fffffff) damaged('a displacement is out of range');
      steps[i] = x;
    }
    previous = steps;
    keys.push({ time, stretch, displacement: { vertexCount: n, step: displacement.step, steps } });
  }
  return { settings, playhead, keys };
}

// ---------------------------------------------------------------------------------------------
// Envelope: version, CRC-32, deflate-raw, base64url

const crcTable = (() => {
  const t = new Uint32Array(256);
  for (let i = 0; i < 256; i++) {
    let c = i;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[i] = c >>> 0;
  }
  return t;
})();

/** CRC-32 (IEEE, as in zip and PNG) of the concatenated parts. */
export function crc32(...parts: Uint8Array[]): number {
  let c = 0xffffffff;
  for (const p of parts) for (let i = 0; i < p.length; i++) c = crcTable[(c ^ p[i]) & 255] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const B64_INDEX = new Int16Array(128).fill(-1);
for (let i = 0; i < 64; i++) B64_INDEX[B64.charCodeAt(i)] = i;

/** base64url without padding. */
export function toBase64Url(b: Uint8Array): string {
  let s = '';
  for (let i = 0; i < b.length; i += 3) {
    const n = (b[i] << 16) | ((b[i + 1] ?? 0) << 8) | (b[i + 2] ?? 0);
    s += B64[n >>> 18] + B64[(n >>> 12) & 63];
    if (i + 1 < b.length) s += B64[(n >>> 6) & 63];
    if (i + 2 < b.length) s += B64[n & 63];
  }
  return s;
}

/** Strict base64url (no padding, no other characters). */
export function fromBase64Url(s: string): Uint8Array {
  if (s.length % 4 === 1) damaged('its length is not possible in base64url: characters are missing');
  const out = new Uint8Array(Math.floor((s.length * 3) / 4));
  let o = 0, acc = 0, bits = 0;
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    const v = c < 128 ? B64_INDEX[c] : -1;
    if (v < 0) damaged(`'${s[i]}' at position ${i + 1} is not a base64url character`);
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) { bits -= 8; out[o++] = (acc >>> bits) & 255; }
  }
  return out.subarray(0, o);
}

async function deflate(bytes: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([bytes as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/** Inflates, refusing output beyond `limit` bytes without reading the rest. */
async function inflateBounded(bytes: Uint8Array, limit: number): Promise<Uint8Array> {
  const stream = new Blob([bytes as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new DecompressionStream('deflate-raw'));
  const reader = stream.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.length;
      if (total > limit) {
        await reader.cancel().catch(() => undefined);
        fail(`the link is too large (more than ${limit / 1048576} MiB of pose data)`);
      }
      chunks.push(value);
    }
  } catch (e) {
    if (e instanceof ShareLinkError) throw e;
    damaged('it cannot be decompressed');
  }
  const out = new Uint8Array(total);
  let o = 0;
  for (const c of chunks) { out.set(c, o); o += c.length; }
  return out;
}

/**
 * Wraps payload bytes into a fragment: `v<version>.` + base64url(CRC-32 + deflate-raw(payload)).
 * Exposed for tests that build unusual links.
 */
export async function sealPayload(payload: Uint8Array, version = SHARE_LINK_VERSION): Promise<string> {
  const prefix = `v${version}.`;
  const compressed = await deflate(payload);
  const crc = crc32(new TextEncoder().encode(prefix), compressed);
  const sealed = new Uint8Array(4 + compressed.length);
  new DataView(sealed.buffer).setUint32(0, crc);
  sealed.set(compressed, 4);
  return prefix + toBase64Url(sealed);
}

/** Checks the envelope of a fragment and returns its payload bytes (see sealPayload). */
export async function openPayload(fragment: string): Promise<Uint8Array> {
  return (await openVersionedPayload(fragment)).payload;
}

async function openVersionedPayload(fragment: string): Promise<{ version: number; payload: Uint8Array }> {
  const trimmed = fragment.trim();
  const text = trimmed.startsWith('#') ? trimmed.slice(1) : trimmed;
  if (text.trim() === '') fail('the link has no pose in it (the part after # is empty)');
  if (text.length > MAX_SHARE_LINK_CHARS) fail(`the link is too large (${text.length} characters)`);
  const head = /^v(\d{1,9})\./.exec(text);
  if (!head) fail(`this is not a pose link (it should start with 'v${SHARE_LINK_VERSION}.')`);
  const version = Number(head![1]);
  if (version > SHARE_LINK_VERSION) {
    fail(`the link was made by a newer version of the app (link format ${version}; this app reads format ${SHARE_LINK_VERSION}); update the app`);
  }
  if (version < 1) fail(`this is not a pose link (unknown format ${version})`);
  const sealed = fromBase64Url(text.slice(head![0].length));
  if (sealed.length < 5) damaged('it is too short');
  const compressed = sealed.subarray(4);
  const crc = new DataView(sealed.buffer, sealed.byteOffset).getUint32(0);
  if (crc !== crc32(new TextEncoder().encode(head![0]), compressed)) damaged('the checksum does not match');
  return { version, payload: await inflateBounded(compressed, MAX_SHARE_PAYLOAD_BYTES) };
}

// ---------------------------------------------------------------------------------------------

/**
 * Encodes a pose into a URL fragment (the text after `#`).
 * @param[in] pose  mesh and cage references, rest and current cage positions, camera
 * @returns `v1.` or `v2.` (pose.version) followed by base64url characters
 * @throws ShareLinkError when a field is invalid (the same checks as decoding)
 */
export async function encodeShareLink(pose: SharePose): Promise<string> {
  if (pose.version !== 1 && pose.version !== SHARE_LINK_VERSION) fail(`cannot write link format ${String(pose.version)}`);
  if (pose.version === 1 && pose.animation && pose.animation.keys.length > 0) fail('link format 1 cannot carry keys');
  checkMesh(pose.mesh);
  checkCage(pose.cage);
  checkCamera(pose.camera);
  const { restCage: rest, cagePositions: current } = pose;
  const step = quantizationStep(rest);
  const n = rest.length / 3;
  if (current.length !== rest.length) fail(`the current cage has ${current.length / 3} vertices, the rest cage ${n}`);
  if (n > MAX_SHARE_CAGE_VERTICES) fail(`the cage has ${n} vertices, more than the ${MAX_SHARE_CAGE_VERTICES} a link can hold`);
  const steps = quantize(rest, current, step, 'the current pose');
  const settings = pose.animation ? checkAnimation(pose.animation, n) : undefined;
  const w = new ByteWriter();
  writeMesh(w, pose.mesh);
  writeCage(w, pose.cage, pose.version);
  writeCamera(w, pose.camera);
  writeDisplacement(w, { vertexCount: n, step, steps });
  if (pose.stretch && pose.stretch.some((s) => s !== 1)) {
    checkStretch(pose.stretch);
    w.u8(STRETCH_TAG);
    for (const s of pose.stretch) w.f64(s);
  }
  if (pose.animation && pose.animation.keys.length > 0) writeAnimation(w, pose.animation, settings!, rest, step, steps);
  if (pose.coordinates && pose.coordinates !== 'mvc') {
    if (pose.version < 2) fail('Green coordinates need link format 2');
    const index = COORDINATE_KINDS.indexOf(pose.coordinates);
    if (index < 0) fail(`unknown coordinates '${String(pose.coordinates)}'`);
    w.u8(COORDINATES_TAG);
    w.u8(index);
  }
  return sealPayload(w.result(), pose.version);
}

/**
 * Decodes a URL fragment made by encodeShareLink().
 * @param[in] fragment  the text after `#` (a leading `#` is allowed)
 * @returns the pose, with the cage displacement to apply to the rebuilt rest cage
 * @throws ShareLinkError saying what is wrong: empty, not a pose link, newer version, damaged or
 *   edited (bad base64url, checksum, truncated), too large, or an invalid field
 */
export async function decodeShareLink(fragment: string): Promise<DecodedSharePose> {
  const { version, payload } = await openVersionedPayload(fragment);
  const r = new ByteReader(payload);
  const mesh = readMesh(r);
  const cage = readCage(r, version as 1 | 2);
  const camera = readCamera(r);
  const displacement = readDisplacement(r);
  const decoded: DecodedSharePose = { version: version as 1 | 2, mesh, cage, displacement, camera };
  // Sections in SECTION_ORDER, each at most once; format 1 has the stretch only.
  let last = -1;
  while (!r.done()) {
    const tag = r.u8();
    const order = SECTION_ORDER.indexOf(tag);
    if (order <= last || (version < 2 && tag !== STRETCH_TAG)) damaged('there is unexpected data at the end');
    last = order;
    if (tag === STRETCH_TAG) {
      decoded.stretch = [r.f64(), r.f64(), r.f64()];
      checkStretch(decoded.stretch);
    } else if (tag === ANIMATION_TAG) {
      decoded.animation = readAnimation(r, displacement);
    } else {
      const index = r.u8();
      decoded.coordinates = COORDINATE_KINDS[index] ?? damaged(`unknown coordinates ${index}`);
    }
  }
  checkMesh(mesh);
  checkCage(cage);
  checkCamera(camera);
  if (decoded.animation) {
    const a = decoded.animation;
    // Positions are checked against the receiver's cage in applyKeys; here the rest of it.
    checkAnimation({ settings: a.settings, playhead: a.playhead, keys: a.keys.map((k) => ({ time: k.time, stretch: k.stretch, pose: new Float64Array(3 * displacement.vertexCount) })) }, displacement.vertexCount);
  }
  return decoded;
}

/**
 * The keys of a decoded link on the receiver's rest cage.
 * @throws ShareLinkError when the cage does not match or a key is not valid
 */
export function applyKeys(rest: Float64Array, animation: EncodedAnimation): KeyData[] {
  const keys = animation.keys.map((k) => ({ time: k.time, stretch: k.stretch, pose: applyDisplacement(rest, k.displacement) }));
  checkAnimation({ settings: animation.settings, playhead: animation.playhead, keys }, rest.length / 3);
  return keys;
}

/**
 * Applies a decoded displacement to the receiver's rest cage.
 * @param[in] rest     #V by 3 rest cage positions, rebuilt by the receiver
 * @param[in] encoded  the displacement from decodeShareLink()
 * @returns #V by 3 current cage positions (within step/2 of the encoder's, per coordinate)
 * @throws ShareLinkError when the cage does not match the one the link was made with
 */
export function applyDisplacement(rest: Float64Array, encoded: CageDisplacement): Float64Array {
  if (rest.length !== 3 * encoded.vertexCount) {
    fail(`the link moves a cage of ${encoded.vertexCount} vertices, but this cage has ${rest.length / 3}`);
  }
  if (encoded.steps.length !== rest.length) fail('the displacement does not hold 3 numbers per vertex');
  const step = quantizationStep(rest);
  if (Math.abs(step - encoded.step) > 1e-6 * step) {
    fail(`the cage is not the one the link was made with (its size differs by ${((encoded.step / step - 1) * 100).toPrecision(3)}%)`);
  }
  const out = new Float64Array(rest.length);
  for (let i = 0; i < rest.length; i++) out[i] = rest[i] + encoded.steps[i] * encoded.step;
  return out;
}
