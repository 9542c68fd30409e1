#include "common/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
#define CAGEDEFORM_NO_THREADS 1
#endif

namespace cagedeform {

#if defined(CAGEDEFORM_NO_THREADS)

int setThreadCount(int) { return 1; }
int threadCount() { return 1; }
namespace detail {
void parallelUnits(int units, UnitBody body, const void* context) {
  for (int u = 0; u < units; ++u) body(context, u);
}
}  // namespace detail

#else

namespace {

// One call's work. `next` packs the call's generation (high 32 bits) with the next unclaimed
// unit (low 32 bits), so a worker that wakes after its call ended claims nothing of the next one.
struct Pool {
  std::mutex mutex;
  std::condition_variable wake;
  std::vector<std::thread> workers;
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

  void workerLoop() {
    uint32_t seenGeneration = 0;
    for (;;) {
      detail::UnitBody run;
      const void* with;
      int count;
      uint32_t call;
      {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [&] { return stopping || generation != seenGeneration; });
        if (stopping) return;
        seenGeneration = call = generation;
        run = body, with = context, count = units;
      }
      work(call, run, with, count);
    }
  }

  void stopWorkers() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
    }
    wake.notify_all();
    for (auto& w : workers) w.join();
    workers.clear();
    stopping = false;
  }
};

Pool& pool() {
  static Pool instance;  // never destroyed: workers may outlive static destruction order otherwise
  return instance;
}

}  // namespace

int setThreadCount(int n) {
  Pool& p = pool();
  const int wanted = std::clamp(n, 1, kMaxThreads);
  if (wanted == threadCount()) return wanted;
  p.stopWorkers();
  p.workers.reserve(wanted - 1);
  for (int i = 0; i + 1 < wanted; ++i) p.workers.emplace_back([&p] { p.workerLoop(); });
  return threadCount();
}

int threadCount() { return 1 + static_cast<int>(pool().workers.size()); }

namespace detail {

void parallelUnits(int units, UnitBody body, const void* context) {
  Pool& p = pool();
  uint32_t call;
  {
    std::lock_guard<std::mutex> lock(p.mutex);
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
