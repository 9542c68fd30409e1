// A process-wide pool of persistent worker threads and the one loop that uses it:
//
//     parallelFor(count, body)  runs body(begin, end) over [0, count) in chunks of one unit each
//
// on the calling thread and every worker. Each unit is claimed once (an atomic counter), so
// every index in [0, count) is passed to body exactly once, whatever the thread count; a body
// whose units write disjoint outputs (the per-frame passes: point blocks, vertex ranges) gives
// the same bits on any number of threads. The caller returns when every unit has finished.
//
// Workers wait on a condition variable between calls and end after a quarter second without
// one (the next call starts them again); the calling thread never blocks on one: it takes units like a worker, then spins until the last unit claimed by a worker ends
// (a browser's main thread may not wait on a futex, and the wait is one unit long). A call
// allocates nothing (body is a reference to the caller's callable). Calls are not re-entrant:
// one thread at a time calls parallelFor (the page's main thread), and body must not call it.
//
// Builds without threads (emcc without -pthread) keep one thread: setThreadCount is a no-op.
#pragma once

#include <cstdint>

namespace cagedeform {

// Threads used by parallelFor, the caller included: n − 1 workers are started (or stopped) now.
// n is clamped to [1, kMaxThreads]; returns the count in use (1 where threads are unavailable).
int setThreadCount(int n);
int threadCount();
constexpr int kMaxThreads = 16;
// Workers running now (idle ones end on their own); for tests.
int runningWorkers();

namespace detail {
using UnitBody = void (*)(const void* context, int unit);
void parallelUnits(int units, UnitBody body, const void* context);
}  // namespace detail

// body(unit) for every unit in [0, units), each exactly once, across the pool.
template <class Body>
void parallelFor(int units, const Body& body) {
  if (units <= 0) return;
  if (units == 1 || threadCount() == 1) {
    for (int u = 0; u < units; ++u) body(u);
    return;
  }
  detail::parallelUnits(units, [](const void* context, int unit) { (*static_cast<const Body*>(context))(unit); }, &body);
}

}  // namespace cagedeform
