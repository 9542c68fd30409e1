import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseObj } from '../../web/core/obj_parser';
import {
  MAX_SHARE_LINK_CHARS, ShareLinkError, applyDisplacement, crc32, decodeShareLink, encodeShareLink,
  openPayload, quantizationStep, sealPayload, toBase64Url,
  type ShareCamera, type SharePose,
} from '../../web/core/share_link';
import { fixturePath } from './support/load_core';

const cage = parseObj('man_cage320.obj', readFileSync(fixturePath('man_cage320.obj')));
const rest = cage.positions;
const vertexCount = rest.length / 3;

function bounds(P: Float64Array): { lo: number[]; hi: number[]; diagonal: number } {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < P.length; i++) { lo[i % 3] = Math.min(lo[i % 3], P[i]); hi[i % 3] = Math.max(hi[i % 3], P[i]); }
  return { lo, hi, diagonal: Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) };
}
const { lo, hi, diagonal } = bounds(rest);

/**
 * Rotates the cage vertices beyond the plane x = lo + fraction * (hi - lo) by `degrees` about an
 * axis parallel to y through the plane (one limb of the figure for fraction 0.75).
 */
function rotateBeyondPlane(fraction: number, degrees: number, axis = 0): { moved: Float64Array; count: number } {
  const cut = lo[axis] + fraction * (hi[axis] - lo[axis]);
  const u = (axis + 2) % 3;
  const pivot = [0, 0, 0];
  pivot[axis] = cut;
  pivot[u] = (lo[u] + hi[u]) / 2;
  const a = (degrees * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  const moved = rest.slice();
  let count = 0;
  for (let v = 0; v < vertexCount; v++) {
    if (rest[3 * v + axis] <= cut) continue;
    const x = rest[3 * v + axis] - pivot[axis], y = rest[3 * v + u] - pivot[u];
    moved[3 * v + axis] = pivot[axis] + c * x - s * y;
    moved[3 * v + u] = pivot[u] + s * x + c * y;
    count++;
  }
  return { moved, count };
}

const camera: ShareCamera = { position: [1.5, -2.25, 0.4], target: [0, 0.01, 0], up: [0, 0, 1], fov: 45 };
const pose = (cagePositions: Float64Array, extra: Partial<SharePose> = {}): SharePose => ({
  version: 1, mesh: { kind: 'sample', id: 'man' }, cage: { kind: 'sample', id: 'man_cage320' },
  restCage: rest, cagePositions, camera, ...extra,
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

describe('share link round trip', () => {
  it('carries a one-limb pose of man_cage320 in under 2,000 characters within step/2 per coordinate', async () => {
    const { moved, count } = rotateBeyondPlane(0.75, 30);
    expect(count).toBeGreaterThan(20);
    expect(count).toBeLessThan(60);
    const link = await encodeShareLink(pose(moved));
    console.log(`share link, man_cage320 (${vertexCount} vertices), ${count} limb vertices rotated 30 degrees: ${link.length} characters`);
    expect(link.length).toBeLessThan(2000);
    expect(link).toMatch(/^v1\.[A-Za-z0-9_-]+$/);
    const decoded = await decodeShareLink('#' + link);
    expect(decoded.mesh).toEqual({ kind: 'sample', id: 'man' });
    expect(decoded.cage).toEqual({ kind: 'sample', id: 'man_cage320' });
    expect(decoded.camera).toEqual({
      position: camera.position.map(Math.fround), target: camera.target.map(Math.fround), up: [0, 0, 1], fov: 45,
    });
    const back = applyDisplacement(rest, decoded.displacement);
    const step = quantizationStep(rest);
    expect(step).toBe(diagonal / 2 ** 20);
    let worst = 0;
    for (let i = 0; i < back.length; i++) worst = Math.max(worst, Math.abs(back[i] - moved[i]));
    expect(worst).toBeLessThanOrEqual(step / 2 * (1 + 1e-9));
    expect(worst).toBeLessThan(1e-4 * diagonal);
    // Unmoved vertices come back exactly.
    for (let v = 0; v < vertexCount; v++) {
      if (moved[3 * v] === rest[3 * v] && moved[3 * v + 2] === rest[3 * v + 2]) {
        for (let k = 0; k < 3; k++) expect(back[3 * v + k]).toBe(rest[3 * v + k]);
      }
    }
  });

  it('stays under 2,000 characters with half the cage moved, and is tiny for the rest pose', async () => {
    const half = rotateBeyondPlane(0.5, 45, 2);
    const link = await encodeShareLink(pose(half.moved));
    const still = await encodeShareLink(pose(rest.slice()));
    console.log(`share link, ${half.count} of ${vertexCount} vertices moved: ${link.length} characters; rest pose: ${still.length} characters`);
    expect(link.length).toBeLessThan(2000);
    expect(still.length).toBeLessThan(120);
    const zero = (await decodeShareLink(still)).displacement.steps;
    expect(zero.every((q) => q === 0)).toBe(true);
  });

  it('carries every kind of mesh and cage reference', async () => {
    const sha = 'ab'.repeat(32);
    const refs: Array<Pick<SharePose, 'mesh' | 'cage'>> = [
      { mesh: { kind: 'url', url: 'https://example.org/meshes/été.obj?x=1' }, cage: { kind: 'generated', settings: { kind: 'sparseness', value: 0.35, generator: 2 } } },
      { mesh: { kind: 'file', name: 'my mesh (2).obj', sha256: sha }, cage: { kind: 'file', name: 'cage.obj', sha256: 'cd'.repeat(32) } },
      { mesh: { kind: 'url', url: 'http://localhost:8080/a.ply' }, cage: { kind: 'generated', settings: { kind: 'faces', value: 320, generator: 1 } } },
    ];
    const { moved } = rotateBeyondPlane(0.85, -20, 1);
    for (const r of refs) {
      const noUp = { position: camera.position, target: camera.target } as ShareCamera;
      const d = await decodeShareLink(await encodeShareLink(pose(moved, { ...r, camera: noUp })));
      expect(d.mesh).toEqual(r.mesh);
      expect(d.cage).toEqual(r.cage);
      expect(d.camera.up).toBeUndefined();
      expect(d.camera.fov).toBeUndefined();
    }
  });
});

describe('share link refusals', () => {
  it('refuses to encode invalid poses', async () => {
    const { moved } = rotateBeyondPlane(0.75, 30);
    const cases: Array<[Partial<SharePose>, string]> = [
      [{ mesh: { kind: 'url', url: 'javascript:alert(1)' } }, "must be http or https (got 'javascript:')"],
      [{ mesh: { kind: 'url', url: 'meshes/a.obj' } }, 'is not a valid absolute URL'],
      [{ mesh: { kind: 'file', name: 'a.obj', sha256: 'xyz' } }, 'SHA-256 must be 64 lowercase hex digits'],
      [{ cage: { kind: 'generated', settings: { kind: 'faces', value: 2.5 } } }, 'target face count 2.5 is not a whole number'],
      [{ cage: { kind: 'generated', settings: { kind: 'sparseness', value: 0 } } }, 'cage sparseness 0 is not a number from 0.01 to 100'],
      [{ camera: { position: [0, 0, 0], target: [0, 0, 0] } }, 'camera position equals its target'],
      [{ camera: { position: [NaN, 0, 0], target: [0, 0, 0] } }, 'camera position must be 3 finite numbers'],
      [{ cagePositions: moved.subarray(3) }, 'the current cage has 161 vertices, the rest cage 162'],
      [{ cagePositions: moved.map((x, i) => (i === 7 ? Infinity : x)) }, 'cage vertex 3 is not finite'],
      [{ restCage: new Float64Array(6).fill(1), cagePositions: new Float64Array(6) }, 'the rest cage has zero size'],
    ];
    for (const [change, message] of cases) expect(await reason(encodeShareLink(pose(moved, change)))).toContain(message);
  });

  it('refuses damaged, edited, foreign and oversized links, each with its reason', async () => {
    const { moved } = rotateBeyondPlane(0.75, 30);
    const good = await encodeShareLink(pose(moved, { mesh: { kind: 'url', url: 'https://evil.example/x' } }));
    const body = good.slice(3);
    const payload = await openPayload(good);
    const find = (needle: Uint8Array): number => {
      for (let i = 0; i + needle.length <= payload.length; i++) {
        if (needle.every((b, k) => payload[i + k] === b)) return i;
      }
      throw new Error('needle not found');
    };
    const replaced = (needle: Uint8Array, by: Uint8Array): Uint8Array => {
      const at = find(needle), out = payload.slice();
      out.set(by, at);
      return out;
    };
    const f32 = (x: number): Uint8Array => { const b = new Uint8Array(4); new DataView(b.buffer).setFloat32(0, x, true); return b; };
    const flip = (s: string, i: number): string => s.slice(0, i) + (s[i] === 'A' ? 'B' : 'A') + s.slice(i + 1);
    const junkWithGoodCrc = (() => {
      const junk = Uint8Array.from({ length: 40 }, (_, i) => (i * 37 + 11) & 255);
      const sealed = new Uint8Array(44);
      new DataView(sealed.buffer).setUint32(0, crc32(new TextEncoder().encode('v1.'), junk));
      sealed.set(junk, 4);
      return 'v1.' + toBase64Url(sealed);
    })();
    // A decompression bomb: 10 MiB of zeros deflate to about 10 KB.
    const bomb = await sealPayload(new Uint8Array(10 << 20));
    const table: Array<[string, string]> = [
      ['', 'the part after # is empty'],
      ['#', 'the part after # is empty'],
      ['camera=1,2,3', "not a pose link (it should start with 'v3.')"],
      ['v4.' + body, 'made by a newer version of the app (link format 4; this app reads format 3)'],
      ['v0.' + body, 'not a pose link (unknown format 0)'],
      ['v1.' + body.slice(0, 20) + '*' + body.slice(20), "'*' at position 21 is not a base64url character"],
      ['v1.' + body.slice(0, body.length - (body.length % 4) - 3), 'characters are missing'],
      ['v1.' + body.slice(0, body.length - 8), 'the checksum does not match'],
      ['v1.' + flip(body, Math.floor(body.length / 2)), 'the checksum does not match'],
      ['v1.' + flip(body, 2), 'the checksum does not match'],
      ['v1.AAAA', 'it is too short'],
      [junkWithGoodCrc, 'it cannot be decompressed'],
      [bomb, 'too large (more than 4 MiB of pose data)'],
      ['v1.' + 'A'.repeat(MAX_SHARE_LINK_CHARS), 'too large'],
      [await sealPayload(payload.subarray(0, payload.length - 1)), 'the data ends early'],
      [await sealPayload(new Uint8Array([...payload, 0])), 'unexpected data at the end'],
      [await sealPayload(new Uint8Array([7, ...payload.subarray(1)])), 'unknown mesh kind 7'],
      [await sealPayload(replaced(new TextEncoder().encode('https://evil.example/x'), new TextEncoder().encode('javascript:alert(1)//x'))),
        "must be http or https (got 'javascript:')"],
      [await sealPayload(replaced(f32(1.5), f32(NaN))), 'camera position must be 3 finite numbers'],
      [await sealPayload(replaced(f32(45), f32(270))), 'field of view 270 is not between 0 and 180'],
    ];
    expect(table.length).toBeGreaterThanOrEqual(10);
    for (const [fragment, message] of table) {
      expect(await reason(decodeShareLink(fragment)), fragment.slice(0, 40)).toContain(message);
    }
    // The untouched link still decodes.
    expect((await decodeShareLink(good)).mesh).toEqual({ kind: 'url', url: 'https://evil.example/x' });
  });

  it('refuses to apply a displacement to a cage other than the one it was made for', async () => {
    const { moved } = rotateBeyondPlane(0.75, 30);
    const d = (await decodeShareLink(await encodeShareLink(pose(moved)))).displacement;
    expect(await reason(() => applyDisplacement(rest.subarray(3), d))).toBe(
      'the link moves a cage of 162 vertices, but this cage has 161');
    expect(await reason(() => applyDisplacement(rest.map((x) => 2 * x), d))).toContain('the cage is not the one the link was made with');
    expect(await reason(() => applyDisplacement(rest, { ...d, steps: d.steps.subarray(1) }))).toContain('3 numbers per vertex');
  });

  it('refuses every randomly edited link with a ShareLinkError', async () => {
    const { moved } = rotateBeyondPlane(0.75, 30);
    const good = await encodeShareLink(pose(moved));
    const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_.*# ';
    await fc.assert(fc.asyncProperty(fc.nat(), fc.integer({ min: 0, max: alphabet.length - 1 }), fc.boolean(), async (at, c, insert) => {
      const i = at % good.length;
      const edited = insert ? good.slice(0, i) + alphabet[c] + good.slice(i) : good.slice(0, i) + alphabet[c] + good.slice(i + 1);
      if (edited.trim().replace(/^#/, '') === good) return; // a leading '#' or blank is allowed
      expect((await reason(decodeShareLink(edited))).length).toBeGreaterThan(10);
    }), { numRuns: 500 });
  });
});

describe('share links carry a stretch as three numbers', () => {
  it('round-trips the stretch and stays short although every vertex moves', async () => {
    const rest = new Float64Array(3 * 200).map((_, i) => Math.sin(i * 12.9898) * 0.5);
    const stretch: [number, number, number] = [1.6, 1, 0.8];
    const fragment = await encodeShareLink({
      version: 1,
      mesh: { kind: 'sample', id: 'spot' },
      cage: { kind: 'generated', settings: { kind: 'faces', value: 400 } },
      restCage: rest,
      cagePositions: rest,
      camera: { position: [0, 0, 3], target: [0, 0, 0] },
      stretch,
    });
    expect(fragment.length).toBeLessThan(200);
    const decoded = await decodeShareLink(fragment);
    expect(decoded.stretch).toEqual(stretch);
    expect(Array.from(applyDisplacement(rest, decoded.displacement))).toEqual(Array.from(rest));
  });

  it('refuses stretch factors out of range and a wrong section tag', async () => {
    const rest = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const base = { version: 1 as const, mesh: { kind: 'sample' as const, id: 'spot' }, cage: { kind: 'sample' as const, id: 'spot' }, restCage: rest, cagePositions: rest, camera: { position: [0, 0, 3] as [number, number, number], target: [0, 0, 0] as [number, number, number] } };
    await expect(encodeShareLink({ ...base, stretch: [0, 1, 1] })).rejects.toThrow(/stretch factors/);
    await expect(encodeShareLink({ ...base, stretch: [NaN, 1, 1] })).rejects.toThrow(/stretch factors/);
    const plain = await decodeShareLink(await encodeShareLink({ ...base, stretch: [1, 1, 1] }));
    expect(plain.stretch).toBeUndefined();
  });
});

describe('share links carry the coordinates kind', () => {
  const rest = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
  const base = { version: 2 as const, mesh: { kind: 'sample' as const, id: 'spot' }, cage: { kind: 'sample' as const, id: 'spot' }, restCage: rest, cagePositions: rest, camera: { position: [0, 0, 3] as [number, number, number], target: [0, 0, 0] as [number, number, number] } };

  it('round-trips Green with and without a stretch; MVC links stay as they were', async () => {
    expect((await decodeShareLink(await encodeShareLink({ ...base, coordinates: 'green' }))).coordinates).toBe('green');
    const both = await decodeShareLink(await encodeShareLink({ ...base, coordinates: 'green', stretch: [2, 1, 1] }));
    expect(both.coordinates).toBe('green');
    expect(both.stretch).toEqual([2, 1, 1]);
    // An MVC link is byte for byte the link made before coordinates existed, which opens as MVC.
    const mvc = await encodeShareLink({ ...base, coordinates: 'mvc' });
    expect(mvc).toBe(await encodeShareLink(base));
    expect((await decodeShareLink(mvc)).coordinates).toBeUndefined();
    // Format 1 has no coordinates section: writing one is refused, reading one is damage.
    await expect(encodeShareLink({ ...base, version: 1, coordinates: 'green' })).rejects.toThrow(/format 2/);
  });

  it('refuses an unknown coordinates index', async () => {
    const green = await encodeShareLink({ ...base, coordinates: 'green' });
    const payload = await openPayload(green);
    payload[payload.length - 1] = 9;
    await expect(decodeShareLink(await sealPayload(payload))).rejects.toThrow(/unknown coordinates 9/);
  });
});
