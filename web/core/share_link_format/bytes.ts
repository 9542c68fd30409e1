// The payload's byte encoding: little-endian floats, LEB128 varints, zigzag integers,
// length-prefixed UTF-8, raw SHA-256 digests as hex.
import { damaged, fail, ShareLinkError } from './errors';

export class ByteWriter {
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

export class ByteReader {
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

export const toHex = (b: Uint8Array): string => Array.from(b, (x) => x.toString(16).padStart(2, '0')).join('');
export const fromHex = (s: string): Uint8Array => Uint8Array.from({ length: 32 }, (_, i) => parseInt(s.slice(2 * i, 2 * i + 2), 16));
