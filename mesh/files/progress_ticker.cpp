#include "files/progress_ticker.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

namespace hs {

struct ProgressTicker::State {
  std::mutex mutex;
  std::condition_variable done;
  bool stop = false;
  std::thread thread;
};

ProgressTicker::ProgressTicker(const std::function<void(const std::string&)>& progress, std::string name, double estimate_s) {
  if (!progress) return;
  state_ = std::make_unique<State>();
  State* st = state_.get();
  st->thread = std::thread([st, progress, name = std::move(name), estimate_s] {
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(st->mutex);
    while (!st->done.wait_for(lock, std::chrono::seconds(1), [st] { return st->stop; })) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char line[160];
      std::snprintf(line, sizeof line, "\r%s: %.0f s of about %.0f s", name.c_str(), s, std::max(estimate_s, s));
      progress(line);
    }
  });
}

ProgressTicker::~ProgressTicker() {
  if (!state_) return;
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->stop = true;
  }
  state_->done.notify_all();
  state_->thread.join();
}

}  // namespace hs
