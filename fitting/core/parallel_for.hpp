// One function over the indices of a batch of independent items (sessions to decompose or to
// analyse), on every core: each index once, taken by whichever thread is free.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace chaserig {

// Calls f(i) once for every i < n on up to `threads` threads (0 = every core), the calling thread
// among them, and returns when all are done. f runs concurrently with itself, so it must be
// thread-safe, and it must not throw: a batch catches each item's error and stores it by index.
template <class F>
void parallel_for(std::size_t n, unsigned threads, F&& f) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, n)));
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) f(i);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

}  // namespace chaserig
