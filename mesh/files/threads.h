// Work shared out to threads: work(k) for k = 0 .. threads - 1, work(0) on the calling thread,
// all joined before the return. `work` must not throw (record a failure and report it after).
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace hs {

// Every hardware thread (at least one).
inline unsigned hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

template <class Work>
void on_threads(unsigned threads, Work&& work) {
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back([&work, k] { work(k); });
  work(0u);
  for (std::thread& t : pool) t.join();
}

}  // namespace hs
