#pragma once
// Runs independent jobs on a few threads (episodes, each its own processes): job k's result goes
// to slot k, so the output does not depend on the thread count or on which job ends first.

#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace pe::experiment {

// Calls job(k) for every k in [0, n) on `threads` threads; no new job starts once *stop is set.
inline void ParallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& job,
                        const std::atomic<bool>* stop = nullptr) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    while (!(stop && *stop)) {
      const std::size_t k = next++;
      if (k >= n) return;
      job(k);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

}  // namespace pe::experiment
