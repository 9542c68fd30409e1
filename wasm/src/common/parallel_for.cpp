#include "common/parallel_for.h"

#include <algorithm>
#include <chrono>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
#define CAGEDEFORM_NO_THREADS 1
#endif

namespace cagedeform {

#if defined(CAGEDEFORM_NO_THREADS)

int setThreadCount(int) { return 1; }
int threadCount() { return 1; }
int runningWorkers() { return 0; }
namespace detail {
void parallelUnits(int units, UnitBody body, const void* context) {
  for (int u = 0; u < units; ++u) body(context, u);
}
}  // namespace detail

#else

namespace {

// A worker idle this long ends (parallelUnits starts it again when work comes): a thread parked
// in a futex wait keeps its browser Worker's event loop from running, and some browser
// machinery waits on every worker of the page (performance.measureUserAgentSpecificMemory never
// resolves while one is parked). Playback and drags call far more often than this.
constexpr auto kIdleExit = std::chrono::milliseconds(250);

// One call's work. `next` packs the call's generation (high 32 bits) with the next unclaimed
// unit (low 32 bits), so a worker that wakes after its call ended claims nothing of the next one.
struct Pool {
  std::mutex mutex;
  std::condition_variable wake;
  int wanted = 1;   // threads, the caller included (under mutex)
  int live = 0;     // workers running (under mutex); detached, each ends on its own
  bool stopping = false;
  uint32_t generation = 0;  // under mutex; the current call's
  detail::UnitBody body = nullptr;
  const void* context = nullptr;
  int units = 0;
  std::atomic<uint64_t> next{0};
  std::atomic<int> finished{0};

  // Claims and runs units of call `call` until none is left.
  void work(uint32_t call, detail::UnitBody run, const void* with, int count) {
    uint64_t seen = next.load(std::memory_order_relaxed);
    for (;;) {
      if (static_cast<uint32_t>(seen >> 32) != call || static_cast<int>(seen & 0xffffffffu) >= count) return;
      if (!next.compare_exchange_weak(seen, seen + 1, std::memory_order_acq_rel, std::memory_order_relaxed)) continue;
      run(with, static_cast<int>(seen & 0xffffffffu));
      finished.fetch_add(1, std::memory_order_release);
      seen = next.load(std::memory_order_relaxed);
    }
  }

  // A worker: joins every call published after it started (or the one current when it starts,
  // whose units may all be taken) and ends when stopped or idle for kIdleExit.
  void workerLoop() {
    uint32_t seenGeneration = 0;
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      const bool called = wake.wait_for(lock, kIdleExit, [&] { return stopping || generation != seenGeneration; });
      if (!called || stopping) {
        --live;
        return;
      }
      const uint32_t call = seenGeneration = generation;
      const detail::UnitBody run = body;
      const void* with = context;
      const int count = units;
      lock.unlock();
      work(call, run, with, count);
      lock.lock();
    }
  }

  // Under mutex: starts the workers that are missing.
  void startWorkers() {
    for (; live < wanted - 1; ++live) std::thread([this] { workerLoop(); }).detach();
  }
};

Pool& pool() {
  static Pool* instance = new Pool;  // never destroyed: detached workers may still use it at exit
  return *instance;
}

}  // namespace

int setThreadCount(int n) {
  Pool& p = pool();
  std::unique_lock<std::mutex> lock(p.mutex);
  p.wanted = std::clamp(n, 1, kMaxThreads);
  // Stop the running workers (the next call starts as many as wanted).
  p.stopping = true;
  p.wake.notify_all();
  while (p.live > 0) {
    lock.unlock();
    std::this_thread::yield();
    lock.lock();
  }
  p.stopping = false;
  p.startWorkers();
  return p.wanted;
}

int threadCount() {
  Pool& p = pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.wanted;
}

int runningWorkers() {
  Pool& p = pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.live;
}

namespace detail {

void parallelUnits(int units, UnitBody body, const void* context) {
  Pool& p = pool();
  uint32_t call;
  {
    std::lock_guard<std::mutex> lock(p.mutex);
    p.startWorkers();
    call = ++p.generation;
    p.body = body, p.context = context, p.units = units;
    p.finished.store(0, std::memory_order_relaxed);
    p.next.store(static_cast<uint64_t>(call) << 32, std::memory_order_release);
  }
  p.wake.notify_all();
  p.work(call, body, context, units);
  while (p.finished.load(std::memory_order_acquire) < units) std::this_thread::yield();
}

}  // namespace detail

#endif

}  // namespace cagedeform
