#pragma once
// Fork-join over a fixed number of threads, for the batches that run one world per thread
// (scenario episodes, fitness evaluations, the trainer's rollouts and evaluations).

#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace strider {

// Runs work(t) for every t in [0, threads) (at least t = 0): t = 0 on the calling thread, each
// other t on a thread of its own, and returns once all have returned. The first exception any of
// them threw is rethrown here, after every thread has finished.
template <typename Work>
void on_threads(std::size_t threads, Work&& work) {
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto run = [&](std::size_t t) {
    try {
      work(t);
    } catch (...) {
      const std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  {
    std::vector<std::jthread> pool;  // joined when it goes, also if a thread cannot be started
    pool.reserve(threads > 1 ? threads - 1 : 0);
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(run, t);
    run(0);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace strider
