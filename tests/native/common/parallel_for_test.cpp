// parallelFor (common/parallel_for.h): every unit runs exactly once, on any thread count,
// call after call (workers reused, counts changed between calls), and a body's writes are all
// visible to the caller when parallelFor returns.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>
#include <vector>

#include "common/parallel_for.h"

namespace cagedeform {
namespace {

class ParallelFor : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override { ASSERT_EQ(setThreadCount(GetParam()), GetParam()); }
  void TearDown() override { setThreadCount(1); }
};

TEST_P(ParallelFor, RunsEveryUnitExactlyOnce) {
  for (int units : {0, 1, 2, 3, 17, 1000, 4099}) {
    std::vector<std::atomic<int>> runs(units);
    for (auto& r : runs) r.store(0);
    parallelFor(units, [&](int u) {
      ASSERT_GE(u, 0);
      ASSERT_LT(u, units);
      runs[u].fetch_add(1);
    });
    for (int u = 0; u < units; ++u) ASSERT_EQ(runs[u].load(), 1) << "unit " << u << " of " << units;
  }
}

TEST_P(ParallelFor, WritesAreVisibleOnReturnOverManyCalls) {
  std::vector<int> out(5000);
  for (int call = 1; call <= 200; ++call) {
    const int units = 1 + call * 37 % 5000;
    parallelFor(units, [&](int u) { out[u] = call * 100000 + u; });  // plain writes, disjoint units
    for (int u = 0; u < units; ++u) ASSERT_EQ(out[u], call * 100000 + u) << "call " << call;
  }
}

TEST_P(ParallelFor, UsesTheWorkersWhenUnitsWait) {
  // Units that take a while: with n threads, at least two threads take part (unless n == 1).
  std::mutex mutex;
  std::set<std::thread::id> seen;
  parallelFor(64, [&](int) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::lock_guard<std::mutex> lock(mutex);
    seen.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(seen.count(std::this_thread::get_id()), 1u);  // the caller works too
  if (GetParam() > 1) EXPECT_GE(seen.size(), 2u);
  else EXPECT_EQ(seen.size(), 1u);
  EXPECT_LE(static_cast<int>(seen.size()), GetParam());
}

TEST_P(ParallelFor, IdleWorkersEndAndTheNextCallStartsThemAgain) {
  parallelFor(8, [](int) {});
  EXPECT_LE(runningWorkers(), GetParam() - 1);
  for (int waited = 0; runningWorkers() > 0 && waited < 100; ++waited) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(runningWorkers(), 0);  // idle for 250 ms: ended
  std::vector<std::atomic<int>> runs(500);
  for (auto& r : runs) r.store(0);
  parallelFor(500, [&](int u) { runs[u].fetch_add(1); });
  EXPECT_EQ(runningWorkers(), GetParam() - 1);  // started again
  for (int u = 0; u < 500; ++u) ASSERT_EQ(runs[u].load(), 1) << u;
}

INSTANTIATE_TEST_SUITE_P(Threads, ParallelFor, ::testing::Values(1, 2, 3, 8));

TEST(ParallelForCount, IsClampedAndReported) {
  EXPECT_EQ(setThreadCount(0), 1);
  EXPECT_EQ(threadCount(), 1);
  EXPECT_EQ(setThreadCount(1000), kMaxThreads);
  EXPECT_EQ(threadCount(), kMaxThreads);
  EXPECT_EQ(setThreadCount(4), 4);
  EXPECT_EQ(setThreadCount(1), 1);
}

}  // namespace
}  // namespace cagedeform
