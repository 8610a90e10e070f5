// on_threads (common/threads.hpp): every index runs once, index 0 on the caller's thread, each
// other on a thread of its own, and a worker's exception reaches the caller after all joined.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "strider/common/threads.hpp"

namespace strider {
namespace {

TEST(OnThreads, RunsEveryIndexOnceOnItsOwnThread) {
  constexpr std::size_t kThreads = 4;
  std::vector<int> runs(kThreads, 0);
  std::vector<std::thread::id> ids(kThreads);
  on_threads(kThreads, [&](std::size_t t) {
    ++runs[t];
    ids[t] = std::this_thread::get_id();
  });
  for (std::size_t t = 0; t < kThreads; ++t) EXPECT_EQ(runs[t], 1) << "index " << t;
  EXPECT_EQ(ids[0], std::this_thread::get_id());
  EXPECT_EQ(std::set<std::thread::id>(ids.begin(), ids.end()).size(), kThreads);
}

TEST(OnThreads, ZeroOrOneThreadRunsIndexZeroHere) {
  for (std::size_t threads : {0u, 1u}) {
    std::vector<std::size_t> seen;
    std::thread::id ran_on;
    on_threads(threads, [&](std::size_t t) {
      seen.push_back(t);
      ran_on = std::this_thread::get_id();
    });
    EXPECT_EQ(ran_on, std::this_thread::get_id());
    EXPECT_EQ(seen, std::vector<std::size_t>{0}) << threads << " threads";
  }
}

TEST(OnThreads, AWorkersExceptionReachesTheCallerAfterEveryThreadFinished) {
  std::atomic<int> finished{0};
  EXPECT_THROW(on_threads(3,
                          [&](std::size_t t) {
                            if (t == 2) throw std::runtime_error("worker 2");
                            std::this_thread::sleep_for(std::chrono::milliseconds(20));
                            ++finished;
                          }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 2);
}

}  // namespace
}  // namespace strider
