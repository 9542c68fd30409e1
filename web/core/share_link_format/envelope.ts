// The envelope around the payload: `v<version>.` + base64url( CRC-32 (4 bytes, big endian) +
// deflate-raw(payload) ). The CRC-32 covers the version text and the compressed bytes.
import { damaged, fail } from './errors';
import { deflate, inflateBounded } from './compression';
import { MAX_SHARE_LINK_CHARS, MAX_SHARE_PAYLOAD_BYTES, SHARE_LINK_VERSION, readableVersion, type ShareLinkVersion } from './formats';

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

export async function openVersionedPayload(fragment: string): Promise<{ version: ShareLinkVersion; payload: Uint8Array }> {
  const trimmed = fragment.trim();
  const text = trimmed.startsWith('#') ? trimmed.slice(1) : trimmed;
  if (text.trim() === '') fail('the link has no pose in it (the part after # is empty)');
  if (text.length > MAX_SHARE_LINK_CHARS) fail(`the link is too large (${text.length} characters)`);
  const head = /^v(\d{1,9})\./.exec(text);
  if (!head) fail(`this is not a pose link (it should start with 'v${SHARE_LINK_VERSION}.')`);
  const version = readableVersion(Number(head![1]));
  const sealed = fromBase64Url(text.slice(head![0].length));
  if (sealed.length < 5) damaged('it is too short');
  const compressed = sealed.subarray(4);
  const crc = new DataView(sealed.buffer, sealed.byteOffset).getUint32(0);
  if (crc !== crc32(new TextEncoder().encode(head![0]), compressed)) damaged('the checksum does not match');
  return { version, payload: await inflateBounded(compressed, MAX_SHARE_PAYLOAD_BYTES) };
}
