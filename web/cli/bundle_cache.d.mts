// Types of bundle_cache.mjs (plain JavaScript, shared with the launcher).
export function bundlePaths(name: string): { bundle: string; manifest: string };
export function currentBundle(name: string): string | null;
export function rebuildBundle(name: string, entry: string, options?: Record<string, unknown>): Promise<string>;
