// Status codes returned across the C ABI (wasm/src/common/status.h), with readable messages.
// The wasm exports the codes' names (cd_status_name); tests check that STATUS_MESSAGES has the
// same names in the same order, so a code added on one side only fails the tests.
export const STATUS_MESSAGES = {
  ok: 'ok',
  invalidArgument: 'invalid argument (a null pointer, a negative count or an index out of range)',
  nonFiniteInput: 'the input has NaN or infinite coordinates',
  emptyMesh: 'the mesh has no vertices or no triangles',
  openCage: 'the cage is not closed (it has boundary edges)',
  nonManifoldCage: 'the cage is not manifold or not consistently oriented',
  outOfMemory: 'out of memory',
  cancelled: 'cancelled',
  internalError: 'internal error',
} as const;

export type StatusName = keyof typeof STATUS_MESSAGES;

/** The codes by name (STATUS.outOfMemory is 6), in STATUS_MESSAGES's order: the C ABI's numbering. */
export const STATUS = Object.fromEntries(Object.keys(STATUS_MESSAGES).map((name, code) => [name, code])) as Readonly<Record<StatusName, number>>;

const messages: readonly string[] = Object.values(STATUS_MESSAGES);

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
