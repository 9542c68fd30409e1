// Fetches a mesh over http(s) only, refusing bodies over a byte limit while they stream in,
// with errors that say what went wrong.
export async function fetchLimited(url: string, maxBytes: number): Promise<Uint8Array> {
  let parsed: URL;
  try {
    parsed = new URL(url, location.href);
  } catch {
    throw new Error(`"${url.slice(0, 200)}" is not a valid URL`);
  }
  if (parsed.protocol !== 'http:' && parsed.protocol !== 'https:')
    throw new Error(`only http and https URLs are fetched (got ${parsed.protocol})`);
  let response: Response;
  try {
    response = await fetch(parsed.href, { mode: 'cors', credentials: 'omit', redirect: 'follow' });
  } catch (error) {
    throw new Error(`could not fetch ${parsed.href}: ${error instanceof Error ? error.message : String(error)} (is the server reachable, and does it allow cross-origin requests?)`);
  }
  if (!response.ok) throw new Error(`could not fetch ${parsed.href}: HTTP ${response.status}`);
  const declared = Number(response.headers.get('content-length') ?? NaN);
  if (declared > maxBytes) throw new Error(`${parsed.href} is ${declared} bytes, over the ${maxBytes}-byte limit`);
  if (!response.body) return new Uint8Array(await response.arrayBuffer());
  const reader = response.body.getReader();
  const parts: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.byteLength;
    if (total > maxBytes) {
      await reader.cancel();
      throw new Error(`${parsed.href} is over the ${maxBytes}-byte limit`);
    }
    parts.push(value);
  }
  const out = new Uint8Array(total);
  let offset = 0;
  for (const part of parts) {
    out.set(part, offset);
    offset += part.byteLength;
  }
  return out;
}
