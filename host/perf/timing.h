// Timing helpers: one stopwatch and one median-of-repeats loop for every command, benchmark
// and the demo (performance is measured by benchmarks, never by timed tests).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace hs {

class Stopwatch {
 public:
  Stopwatch() : t0_(std::chrono::steady_clock::now()) {}
  void restart() { t0_ = std::chrono::steady_clock::now(); }
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  double ms() const { return 1e3 * seconds(); }

 private:
  std::chrono::steady_clock::time_point t0_;
};

struct Timing {
  double median_ms = 0.0, min_ms = 0.0, max_ms = 0.0;
  int repeat = 0;
};

// Runs f() `repeat` times (at least once) and returns the median, minimum and maximum
// milliseconds (the upper median for an even count).
template <class F>
Timing time_repeated(int repeat, F&& f) {
  std::vector<double> ms;
  for (int r = 0; r < std::max(1, repeat); ++r) {
    Stopwatch w;
    f();
    ms.push_back(w.ms());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front(), ms.back(), static_cast<int>(ms.size())};
}

}  // namespace hs
