// Status codes returned across the C ABI, in the order of wasm/src/common/status.h.
const messages: readonly string[] = [
  'ok',
  'invalid argument (a null pointer, a negative count or an index out of range)',
  'the input has NaN or infinite coordinates',
  'the mesh has no vertices or no triangles',
  'the cage is not closed (it has boundary edges)',
  'the cage is not manifold or not consistently oriented',
  'out of memory',
  'cancelled',
  'internal error',
];

export function statusMessage(status: number): string {
  return messages[status] ?? 'unknown status ' + status;
}

/** An error reported by the wasm core, with the step that failed. */
export class CoreError extends Error {
  constructor(
    readonly status: number,
    readonly context: string,
  ) {
    super(context + ': ' + statusMessage(status));
    this.name = 'CoreError';
  }
}
