// The timed steps of the page's status line, "name: … in 1.23 s · cage generated: … in 350 ms
// · bound … in … · ready in …", as [label, seconds] in order (steps without a time are left
// out). Used by the browser tests that print step times and by the page benches.
export function statusSteps(status: string): [string, number][] {
  return status
    .split(/ · |\n/)
    .map((part) => /^(.*?) in ([\d.]+) (ms|s)$/.exec(part.trim()))
    .filter((m): m is RegExpExecArray => m !== null)
    .map((m) => [m[1], Number(m[2]) / (m[3] === 'ms' ? 1000 : 1)]);
}
