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
//   Since format 3, 'E' an edited rest cage (share_link_format/cage_edit_section.ts): the edits
//   on top of the cage the link names, or the cage itself, whichever is shorter, with the
//   edited cage's SHA-256; the displacement and keys are then relative to the edited cage.
//   A link without an edited cage is still written in format 1 or 2.
// - Decoding stops reading the DecompressionStream past MAX_SHARE_PAYLOAD_BYTES ("too large").
// The rest cage is not in the link: the receiver rebuilds it (sample, generated or file) and
// applyDisplacement() checks that it matches (vertex count and size). A generated cage is named
// by its settings and generator version (a version flag; absent: 1 in format 1, 2 in format 2).
//
// One job per file in share_link_format/: formats.ts (versions and what differs between them),
// envelope.ts (version text, CRC-32, base64url), compression.ts, bytes.ts, pose_fields.ts (mesh,
// cage, camera), displacement.ts, animation_section.ts, validation.ts. This file puts the
// payload together and takes it apart.

import { COORDINATE_KINDS } from './coordinate_kind';
import { damaged, fail } from './share_link_format/errors';
import { ByteReader, ByteWriter } from './share_link_format/bytes';
import {
  ANIMATION_TAG, CAGE_EDIT_TAG, COORDINATES_TAG, MAX_SHARE_CAGE_VERTICES, SECTION_ORDER, SHARE_LINK_VERSION, STRETCH_TAG, sectionAllowed,
} from './share_link_format/formats';
import { openVersionedPayload, sealPayload } from './share_link_format/envelope';
import { readCage, readCamera, readMesh, writeCage, writeCamera, writeMesh } from './share_link_format/pose_fields';
import { quantizationStep, quantize, readDisplacement, writeDisplacement } from './share_link_format/displacement';
import { readAnimation, writeAnimation } from './share_link_format/animation_section';
import { readCageEdit, writeCageEdit } from './share_link_format/cage_edit_section';
import { checkAnimation, checkCage, checkCamera, checkMesh, checkStretch } from './share_link_format/validation';
import type { DecodedSharePose, SharePose } from './share_link_format/types';

export {
  MAX_SHARE_CAGE_VERTICES, MAX_SHARE_LINK_CHARS, MAX_SHARE_PAYLOAD_BYTES, SHARE_LINK_VERSION, SHARE_STEPS_PER_DIAGONAL,
} from './share_link_format/formats';
export { ShareLinkError } from './share_link_format/errors';
export { crc32, fromBase64Url, openPayload, sealPayload, toBase64Url } from './share_link_format/envelope';
export { applyDisplacement, quantizationStep } from './share_link_format/displacement';
export { applyKeys } from './share_link_format/animation_section';
export { applyCageEdit, cageFingerprint } from './share_link_format/cage_edit_section';
export type { EditedCage, EncodedCageEdit } from './share_link_format/cage_edit_section';
export type * from './share_link_format/types';

/**
 * Encodes a pose into a URL fragment (the text after `#`).
 * @param[in] pose  mesh and cage references, rest and current cage positions, camera
 * @returns `v1.`, `v2.` or `v3.` (pose.version) followed by base64url characters
 * @throws ShareLinkError when a field is invalid (the same checks as decoding)
 */
export async function encodeShareLink(pose: SharePose): Promise<string> {
  if (pose.version !== 1 && pose.version !== 2 && pose.version !== SHARE_LINK_VERSION) fail(`cannot write link format ${String(pose.version)}`);
  if (pose.cageEdit && pose.version < 3) fail('an edited cage needs link format 3');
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
  if (pose.cageEdit) {
    if (pose.cageEdit.cage.positions !== rest && !pose.cageEdit.cage.positions.every((x, i) => Object.is(x, rest[i])))
      fail('the rest cage is not the edited cage');
    w.u8(CAGE_EDIT_TAG);
    await writeCageEdit(w, pose.cageEdit);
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
  const cage = readCage(r, version);
  const camera = readCamera(r);
  const displacement = readDisplacement(r);
  const decoded: DecodedSharePose = { version, mesh, cage, displacement, camera };
  // Sections in SECTION_ORDER, each at most once, those the format allows.
  let last = -1;
  while (!r.done()) {
    const tag = r.u8();
    const order = SECTION_ORDER.indexOf(tag);
    if (order <= last || !sectionAllowed(version, tag)) damaged('there is unexpected data at the end');
    last = order;
    if (tag === STRETCH_TAG) {
      decoded.stretch = [r.f64(), r.f64(), r.f64()];
      checkStretch(decoded.stretch);
    } else if (tag === ANIMATION_TAG) {
      decoded.animation = readAnimation(r, displacement);
    } else if (tag === CAGE_EDIT_TAG) {
      decoded.cageEdit = readCageEdit(r);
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
