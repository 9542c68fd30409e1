// CPU time of the browser's page threads, for browser benches on a loaded machine (Linux /proc).
import { readdirSync, readFileSync } from 'node:fs';

/**
 * CPU seconds used so far by the page's workers and by its main thread: the DedicatedWorker and
 * main threads of the renderer processes this bench started (Linux /proc; null elsewhere). Under
 * load from other processes the wall-clock ratio says little; this says what the workers spent.
 */
export function pageCpuSeconds(): { workers: number; main: number } | null {
  try {
    const tick = 0.01; // USER_HZ
    const children = new Map<number, number[]>();
    const cmd = new Map<number, string>();
    for (const d of readdirSync('/proc')) {
      if (!/^\d+$/.test(d)) continue;
      try {
        const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
        const ppid = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
        children.set(ppid, [...(children.get(ppid) ?? []), Number(d)]);
        cmd.set(Number(d), readFileSync(`/proc/${d}/cmdline`, 'utf8'));
      } catch {
        // gone
      }
    }
    const mine: number[] = [];
    const walk = (pid: number) => (children.get(pid) ?? []).forEach((c) => (mine.push(c), walk(c)));
    walk(process.pid);
    let workers = 0, main = 0;
    for (const pid of mine.filter((p) => cmd.get(p)?.includes('--type=renderer'))) {
      for (const tid of readdirSync(`/proc/${pid}/task`)) {
        try {
          const stat = readFileSync(`/proc/${pid}/task/${tid}/stat`, 'utf8');
          const comm = stat.slice(stat.indexOf('(') + 1, stat.lastIndexOf(')'));
          const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
          // schedstat's first field is the thread's time on a CPU in ns (stat's is in 10 ms ticks).
          const schedstat = Number(readFileSync(`/proc/${pid}/task/${tid}/schedstat`, 'utf8').split(' ')[0]);
          const seconds = Number.isFinite(schedstat) ? schedstat * 1e-9 : (Number(f[11]) + Number(f[12])) * tick;
          if (comm.startsWith('DedicatedWorker')) workers += seconds;
          else if (tid === String(pid)) main += seconds;
        } catch {
          // gone
        }
      }
    }
    return { workers, main };
  } catch {
    return null;
  }
}

