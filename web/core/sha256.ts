// SHA-256 of file bytes as lowercase hex (Web Crypto: browsers in secure contexts and Node 20).
export async function sha256Hex(bytes: ArrayBuffer | Uint8Array): Promise<string> {
  if (!globalThis.crypto?.subtle) throw new Error('this page is not in a secure context (https or localhost), so files cannot be fingerprinted');
  const digest = await crypto.subtle.digest('SHA-256', bytes instanceof Uint8Array ? bytes.slice().buffer : bytes);
  return Array.from(new Uint8Array(digest), (b) => b.toString(16).padStart(2, '0')).join('');
}
