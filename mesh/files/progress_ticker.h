// A line of progress every second for work that says nothing while it runs (TetGen's
// stage, Regina's simplification): "NAME: T s of about E s". Lines begin with '\r' so that a
// terminal printer can redraw them in place (host/cli: progress_line).
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace hs {

class ProgressTicker {
 public:
  // Ticks into `progress` (nothing at all when it is empty) until destroyed; E is the
  // caller's estimate of the whole work in seconds (shown as at least the time elapsed).
  ProgressTicker(const std::function<void(const std::string&)>& progress, std::string name, double estimate_s);
  ~ProgressTicker();
  ProgressTicker(const ProgressTicker&) = delete;
  ProgressTicker& operator=(const ProgressTicker&) = delete;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hs
