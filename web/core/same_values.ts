// Whether two arrays hold the same numbers in the same order (=== per element: a cage compared
// with the one a result was computed for). Allocates nothing: it runs on pointer events.
export function sameValues(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
