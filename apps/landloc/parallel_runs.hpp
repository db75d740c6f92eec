// SPDX-License-Identifier: MIT
// Independent missions on a few threads. Each mission owns its simulator and its seeded
// generator, so the results do not depend on the thread count or the order of completion.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace landloc::app {

// Calls work(k) for every k in [0, count), on `jobs` threads (at least one).
inline void run_parallel(size_t count, int jobs, const std::function<void(size_t)>& work) {
  std::atomic<size_t> next{0};
  const auto worker = [&] {
    for (size_t k = next++; k < count; k = next++) work(k);
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, jobs); ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace landloc::app
