// The byte-level text reading the OBJ, OFF and ASCII PLY readers share: the checks that refuse
// what cannot be a text mesh (too big, empty, UTF-16, binary), name decoding, and TextScanner, a
// hand-rolled line-aware cursor over the file's bytes (no regular expressions, no per-line
// strings), so a 4 MB mesh reads in a few tens of milliseconds. Numbers: an optional sign,
// digits with an optional point (`2.`, `.5`), an optional exponent (`1e-3`, `1E+2`); refusals are
// MeshFormatErrors naming the file and the line.
import { MAX_MESH_FILE_BYTES, MeshFormatError } from './mesh_types';

export const TAB = 9, LF = 10, VT = 11, FF = 12, CR = 13, SPACE = 32, HASH = 35, PLUS = 43, MINUS = 45;
export const DOT = 46, SLASH = 47, ZERO = 48, NINE = 57, BACKSLASH = 92;

// 10^0 .. 10^22 are exact doubles: m * 10^e and m / 10^e then round once (correctly) for m < 2^53.
const POW10 = Array.from({ length: 23 }, (_, i) => Number('1e' + i));

/** Bytes of the file; strings are encoded as UTF-8. */
export function toBytes(input: string | Uint8Array): Uint8Array {
  return typeof input === 'string' ? new TextEncoder().encode(input) : input;
}

/** Formats a byte count for messages: `300.0 MiB`. */
function mib(bytes: number): string {
  return (bytes / (1024 * 1024)).toFixed(1) + ' MiB';
}

/**
 * Refuses files that cannot be text meshes: too big, empty, UTF-16/32, binary. Returns the offset
 * of the first character (after a UTF-8 byte order mark).
 * @param[in] name   file name for messages
 * @param[in] bytes  the whole file
 */
export function checkTextBytes(name: string, bytes: Uint8Array): number {
  if (bytes.length > MAX_MESH_FILE_BYTES) {
    throw new MeshFormatError(name, `the file is ${mib(bytes.length)}, more than the ${mib(MAX_MESH_FILE_BYTES)} limit`);
  }
  if (bytes.length === 0) throw new MeshFormatError(name, 'the file is empty (0 bytes)');
  const b0 = bytes[0], b1 = bytes[1];
  if ((b0 === 0xfe && b1 === 0xff) || (b0 === 0xff && b1 === 0xfe)) {
    throw new MeshFormatError(name, 'the file is UTF-16 text (it starts with a byte order mark); save it as UTF-8 or ASCII');
  }
  const probe = Math.min(bytes.length, 4096);
  let evenNul = 0, oddNul = 0, firstNul = -1;
  for (let i = 0; i < probe; i++) {
    if (bytes[i] === 0) {
      if (firstNul < 0) firstNul = i;
      if (i & 1) oddNul++; else evenNul++;
    }
  }
  if (firstNul >= 0) {
    if (Math.max(evenNul, oddNul) > probe / 4 && Math.min(evenNul, oddNul) < probe / 64) {
      throw new MeshFormatError(name, 'the file looks like UTF-16 text (every other byte is zero); save it as UTF-8 or ASCII');
    }
    throw new MeshFormatError(name, `the file contains binary data (a zero byte at offset ${firstNul}), not text`);
  }
  return b0 === 0xef && b1 === 0xbb && bytes[2] === 0xbf ? 3 : 0;
}

/** Decodes a name or statement: UTF-8 when valid, else Latin-1 (old exporters). */
export function decodeText(bytes: Uint8Array): string {
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    let s = '';
    for (let i = 0; i < bytes.length; i++) s += String.fromCharCode(bytes[i]);
    return s;
  }
}

function isBlank(c: number): boolean {
  return c === SPACE || c === TAB || c === VT || c === FF;
}

/**
 * A line-aware cursor over text bytes, shared by the OBJ, OFF and ASCII PLY readers. Blanks are
 * spaces, tabs, VT and FF; `\` before a line end continues the line; `#` starts a comment that
 * runs to the end of the line; CRLF, LF and lone CR end lines.
 */
export class TextScanner {
  pos: number;
  line = 1;
  private text?: string;
  constructor(
    readonly name: string,
    readonly b: Uint8Array,
    start: number,
  ) {
    this.pos = start;
  }

  fail(message: string, line: number = this.line): never {
    throw new MeshFormatError(this.name, message, line);
  }

  eof(): boolean {
    return this.pos >= this.b.length;
  }

  /** Skips blanks, line continuations and a trailing comment; stops at a token or a line end. */
  skipBlanks(): void {
    const b = this.b, n = b.length;
    let p = this.pos;
    for (;;) {
      const c = b[p];
      if (isBlank(c)) p++;
      else if (c === BACKSLASH && (b[p + 1] === LF || b[p + 1] === CR)) {
        p += b[p + 1] === CR && b[p + 2] === LF ? 3 : 2;
        this.line++;
      } else if (c === HASH) {
        while (p < n && b[p] !== LF && b[p] !== CR) {
          if (b[p] === 0) { this.pos = p; this.fail('the file contains binary data (a zero byte), not text'); }
          p++;
        }
        break;
      } else break;
    }
    this.pos = p;
  }

  /** True at a line end or at the end of the file. */
  atLineEnd(): boolean {
    const c = this.b[this.pos];
    return c === LF || c === CR || this.pos >= this.b.length;
  }

  /** Moves past the current line end (call when atLineEnd()). */
  endLine(): void {
    const b = this.b;
    if (b[this.pos] === CR) this.pos += b[this.pos + 1] === LF ? 2 : 1;
    else if (b[this.pos] === LF) this.pos++;
    else return;
    this.line++;
  }

  /** Skips the rest of the line, refusing control bytes when `strict`. */
  skipLine(strict: boolean): void {
    const b = this.b, n = b.length;
    let p = this.pos;
    while (p < n) {
      const c = b[p];
      if (c === LF || c === CR) {
        if (p > this.pos && b[p - 1] === BACKSLASH) { // continuation
          p += c === CR && b[p + 1] === LF ? 2 : 1;
          this.line++;
          continue;
        }
        break;
      }
      if (c < SPACE && c !== TAB && c !== VT && c !== FF && (strict || c === 0)) {
        this.pos = p;
        this.fail(`the file contains binary data (byte 0x${c.toString(16).padStart(2, '0')}), not text`);
      }
      p++;
    }
    this.pos = p;
    this.endLine();
  }

  /** End of the token starting at pos (the next blank, line end or end of file). */
  tokenEnd(): number {
    const b = this.b, n = b.length;
    let p = this.pos;
    while (p < n) {
      const c = b[p];
      if (c === SPACE || c === TAB || c === LF || c === CR || c === VT || c === FF) break;
      p++;
    }
    return p;
  }

  /** The token at pos as text, for messages (at most 40 characters). */
  tokenText(): string {
    const end = Math.min(this.tokenEnd(), this.pos + 40);
    let s = '';
    for (let p = this.pos; p < end; p++) {
      const c = this.b[p];
      s += c < SPACE || c > 126 ? '\\x' + c.toString(16).padStart(2, '0') : String.fromCharCode(c);
    }
    return s;
  }

  /** Rest of the line as text (continuations joined by a space), trailing blanks removed. */
  restOfLine(): string {
    const b = this.b, n = b.length;
    const parts: Uint8Array[] = [];
    let from = this.pos, p = this.pos;
    while (p < n) {
      const c = b[p];
      if (c === LF || c === CR) {
        if (p > from && b[p - 1] === BACKSLASH) {
          parts.push(b.subarray(from, p - 1));
          p += c === CR && b[p + 1] === LF ? 2 : 1;
          this.line++;
          from = p;
          continue;
        }
        break;
      }
      if (c === 0) { this.pos = p; this.fail('the file contains binary data (a zero byte), not text'); }
      p++;
    }
    parts.push(b.subarray(from, p));
    this.pos = p;
    return parts.map(decodeText).join(' ').replace(/[ \t\v\f]+$/, '');
  }

  private isTokenEnd(p: number): boolean {
    const c = this.b[p];
    return p >= this.b.length || c === SPACE || c === TAB || c === LF || c === CR || c === VT || c === FF;
  }

  /**
   * Reads a finite number token and moves past it; refuses anything else with a clear message.
   * @param[in] what  what the number is, for messages ("coordinate", "vertex count", ...)
   */
  readNumber(what: string): number {
    const b = this.b;
    const start = this.pos;
    let p = start;
    let c = b[p];
    let negative = false;
    if (c === MINUS || c === PLUS) { negative = c === MINUS; c = b[++p]; }
    let mantissa = 0, digits = 0, significant = 0, exponent = 0;
    while (c >= ZERO && c <= NINE) {
      if (significant > 0 || c !== ZERO) {
        if (significant < 15) mantissa = mantissa * 10 + (c - ZERO);
        else exponent++;
        significant++;
      }
      digits++;
      c = b[++p];
    }
    if (c === DOT) {
      c = b[++p];
      while (c >= ZERO && c <= NINE) {
        if (significant > 0 || c !== ZERO) {
          if (significant < 15) { mantissa = mantissa * 10 + (c - ZERO); exponent--; }
          significant++;
        } else exponent--;
        digits++;
        c = b[++p];
      }
    }
    if (digits === 0) return this.badNumber(what);
    if (c === 101 || c === 69) { // e, E
      c = b[++p];
      let expNegative = false;
      if (c === MINUS || c === PLUS) { expNegative = c === MINUS; c = b[++p]; }
      if (!(c >= ZERO && c <= NINE)) return this.badNumber(what);
      let e = 0;
      while (c >= ZERO && c <= NINE) {
        if (e < 100000) e = e * 10 + (c - ZERO);
        c = b[++p];
      }
      exponent += expNegative ? -e : e;
    }
    if (!this.isTokenEnd(p)) return this.badNumber(what);
    let value: number;
    if (significant <= 15 && exponent >= -22 && exponent <= 22) {
      value = exponent < 0 ? mantissa / POW10[-exponent] : mantissa * POW10[exponent];
    } else {
      // Long mantissas or big exponents: let the engine round correctly, reading the token from
      // a one-byte-per-character copy of the file made on first need (digits are ASCII).
      this.text ??= new TextDecoder('latin1').decode(b);
      value = Math.abs(Number(this.text.slice(start, p)));
    }
    if (!Number.isFinite(value)) return this.fail(`the ${what} '${this.tokenText()}' is too large (not a finite number)`);
    this.pos = p;
    return negative ? -value : value;
  }

  private badNumber(what: string): never {
    const text = this.tokenText();
    if (/^[+-]?(nan|inf|infinity|1\.#inf|1\.#ind|1\.#qnan)$/i.test(text)) {
      this.fail(`the ${what} '${text}' is not a finite number`);
    }
    if (/\\x[01]/.test(text)) this.fail('the file contains binary data, not text');
    this.fail(`cannot read the ${what} '${text}' (not a number)`);
  }

  /**
   * Reads a signed integer at pos (no token-end check: OBJ corners continue with '/').
   * Returns NaN when there are no digits or more than 10.
   */
  readInteger(): number {
    const b = this.b;
    let p = this.pos;
    let c = b[p];
    let negative = false;
    if (c === MINUS || c === PLUS) { negative = c === MINUS; c = b[++p]; }
    let value = 0, digits = 0;
    while (c >= ZERO && c <= NINE) {
      value = value * 10 + (c - ZERO);
      digits++;
      c = b[++p];
    }
    if (digits === 0 || digits > 10) return NaN;
    this.pos = p;
    return negative ? -value : value;
  }

  /** True at a token end (blank, line end or end of file). */
  atTokenEnd(): boolean {
    return this.isTokenEnd(this.pos);
  }
}
