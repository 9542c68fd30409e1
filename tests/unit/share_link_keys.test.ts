// Share links with keyframes (link format 2), and format 1 links made before keys existed.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseObj } from '../../web/core/obj_parser';
import {
  ShareLinkError, applyDisplacement, applyKeys, decodeShareLink, encodeShareLink, openPayload, quantizationStep, sealPayload,
  type SharePose,
} from '../../web/core/share_link';
import { DEFAULT_ANIMATION_SETTINGS, type KeyData } from '../../web/core/animation/key_track';
import { fixturePath } from './support/load_core';
import { maxDifference, rotateBeyond } from './support/animation_fixture';

const cage = parseObj('spot_cage500.obj', readFileSync(fixturePath('spot_cage500.obj')));
const rest = cage.positions;
const step = quantizationStep(rest);

/** Five keys of a walk-like cycle: head, tail and legs turned by different amounts, one stretched. */
const keys: KeyData[] = [
  { time: 0, pose: rotateBeyond(rest, 0.8, 10), stretch: [1, 1, 1] },
  { time: 0.75, pose: rotateBeyond(rotateBeyond(rest, 0.8, -15), 0.15, 20), stretch: [1, 1, 1] },
  { time: 1.5, pose: rotateBeyond(rotateBeyond(rest, 0.8, 25), 0.25, -30, 2), stretch: [1, 1.1, 1] },
  { time: 2.25, pose: rotateBeyond(rotateBeyond(rest, 0.15, -20), 0.75, 12, 2), stretch: [1, 1, 1] },
  { time: 3, pose: rotateBeyond(rest, 0.8, 10), stretch: [1, 1, 1] },
];
const settings = { ...DEFAULT_ANIMATION_SETTINGS, duration: 3, fps: 24, loop: false };

const pose = (extra: Partial<SharePose> = {}): SharePose => ({
  version: 2,
  mesh: { kind: 'sample', id: 'spot' },
  cage: { kind: 'generated', settings: { kind: 'faces', value: 500 } },
  restCage: rest,
  cagePositions: keys[2].pose,
  stretch: [1, 1.1, 1],
  camera: { position: [0, 0, 3], target: [0, 0, 0] },
  animation: { settings, playhead: 1.5, keys },
  ...extra,
});

async function reason(promise: Promise<unknown> | (() => unknown)): Promise<string> {
  try {
    await (typeof promise === 'function' ? promise() : promise);
  } catch (e) {
    expect(e).toBeInstanceOf(ShareLinkError);
    return (e as ShareLinkError).reason;
  }
  throw new Error('expected a ShareLinkError');
}

describe('share links with keys', () => {
  it(`carry 5 keys of a ${rest.length / 3}-vertex cage in under 4,000 characters, within step/2 per coordinate`, async () => {
    const link = await encodeShareLink(pose());
    console.log(`share link with 5 keys of a ${rest.length / 3}-vertex cage: ${link.length} characters`);
    expect(link).toMatch(/^v2\./);
    expect(link.length).toBeLessThan(4000);
    const decoded = await decodeShareLink(link);
    expect(decoded.version).toBe(2);
    expect(decoded.animation!.settings).toEqual(settings);
    expect(decoded.animation!.playhead).toBe(1.5);
    const back = applyKeys(rest, decoded.animation!);
    expect(back.map((k) => k.time)).toEqual(keys.map((k) => k.time));
    expect(back.map((k) => k.stretch)).toEqual(keys.map((k) => k.stretch));
    back.forEach((k, i) => expect(maxDifference(k.pose, keys[i].pose)).toBeLessThanOrEqual((step / 2) * (1 + 1e-9)));
    // Vertices a key did not move come back exactly.
    for (let i = 0; i < rest.length; i++) if (keys[0].pose[i] === rest[i]) expect(back[0].pose[i]).toBe(rest[i]);
  });

  it('a link without keys is as short as before, and format 1 can still be written for older apps', async () => {
    const without = await encodeShareLink(pose({ animation: undefined }));
    const v1 = await encodeShareLink(pose({ version: 1, animation: undefined }));
    expect(v1.startsWith('v1.')).toBe(true);
    expect(Math.abs(without.length - v1.length)).toBeLessThan(4);
    expect((await decodeShareLink(without)).animation).toBeUndefined();
    expect(await reason(encodeShareLink(pose({ version: 1 })))).toBe('link format 1 cannot carry keys');
  });

  it('opens a format 1 link made before keys existed (tests/fixtures/links)', async () => {
    const man = parseObj('man_cage320.obj', readFileSync(fixturePath('man_cage320.obj'))).positions;
    const link = readFileSync(fixturePath('links/v1_man_limb_stretch.txt'), 'utf8').trim();
    expect(link.startsWith('v1.')).toBe(true);
    const decoded = await decodeShareLink(link);
    expect(decoded).toMatchObject({ version: 1, mesh: { kind: 'sample', id: 'man' }, cage: { kind: 'sample', id: 'man' }, stretch: [1.25, 1, 1] });
    expect(decoded.animation).toBeUndefined();
    expect(decoded.camera.fov).toBe(40);
    const moved = applyDisplacement(man, decoded.displacement);
    expect(maxDifference(moved, rotateBeyond(man, 0.75, 30))).toBeLessThanOrEqual(quantizationStep(man) / 2 * (1 + 1e-9));
  });

  it('refuses keys that are not valid, when encoding and when decoding, with a message', async () => {
    const bad = (k: Partial<KeyData>, i = 1) => pose({ animation: { settings, playhead: 0, keys: keys.map((key, j) => (j === i ? { ...key, ...k } : key)) } });
    expect(await reason(encodeShareLink(bad({ time: 0 })))).toContain('key 2 is at 0 s, not after the previous key');
    expect(await reason(encodeShareLink(bad({ time: 7 })))).toContain('outside the clip (0 to 3 s)');
    expect(await reason(encodeShareLink(bad({ stretch: [1, 0, 1] })))).toContain('stretch factors');
    expect(await reason(encodeShareLink(bad({ pose: rest.subarray(3) })))).toContain('does not hold 252 cage vertices');
    expect(await reason(encodeShareLink(pose({ animation: { settings: { ...settings, fps: 0 }, playhead: 0, keys } })))).toContain('frame rate 0');
    expect(await reason(encodeShareLink(pose({ animation: { settings, playhead: 5, keys } })))).toContain('the playhead 5 s is outside the clip');

    // Edit the bytes of a good link: key 3's time (1.5 s, the first f64 of that value after the
    // playhead) becomes 9 s; the flags byte gets an unknown bit; the 'A' section lands in a v1 link.
    const payload = await openPayload(await encodeShareLink(pose({ animation: { settings, playhead: 0.25, keys } })));
    const f64 = (x: number) => { const b = new Uint8Array(8); new DataView(b.buffer).setFloat64(0, x, true); return b; };
    const find = (needle: Uint8Array, from = 0): number => {
      for (let i = from; i + needle.length <= payload.length; i++) if (needle.every((b, k) => payload[i + k] === b)) return i;
      throw new Error('not found');
    };
    const at = find(f64(1.5));
    const retimed = payload.slice(); retimed.set(f64(9), at);
    expect(await reason(decodeShareLink(await sealPayload(retimed, 2)))).toContain('the animation in the link is not valid: key 3 is at 9 s, outside the clip');
    const flagsAt = find(f64(3)) - 1;
    const flagged = payload.slice(); flagged[flagsAt] = 0x80;
    expect(await reason(decodeShareLink(await sealPayload(flagged, 2)))).toContain('unknown animation options');
    expect(await reason(decodeShareLink(await sealPayload(payload, 1)))).toContain('unexpected data at the end');
    expect(await reason(decodeShareLink(await sealPayload(payload.subarray(0, payload.length - 3), 2)))).toContain('the data ends early');
    // Keys made for another cage are refused when applied.
    const decoded = await decodeShareLink(await sealPayload(payload, 2));
    expect(await reason(() => applyKeys(rest.subarray(3), decoded.animation!))).toContain('the link moves a cage of 252 vertices, but this cage has 251');
  });
});
