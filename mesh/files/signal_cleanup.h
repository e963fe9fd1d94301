// What a stopped run must not leave behind: the staged temporaries of its outputs
// (atomic_file.h) and its scratch folders. Each is registered while it exists; on SIGINT,
// SIGTERM or SIGHUP the handler removes every file registered, then every folder, and the
// process ends by the same signal (its exit status still says how it ended).
#pragma once

#include <signal.h>

#include <string>

namespace hs {

// Installs the handler for SIGINT, SIGTERM and SIGHUP (the hyperslice program calls it once, at
// start). Without it nothing is removed on a signal; the registrations cost nothing.
void remove_registered_on_signals();

// One path removed should a signal stop the process, until this object is destroyed or
// release()d. A folder is removed with rmdir (empty, its files registered themselves).
class RemoveOnSignal {
 public:
  RemoveOnSignal() = default;
  RemoveOnSignal(const std::string& path, bool folder);
  ~RemoveOnSignal() { release(); }
  RemoveOnSignal(RemoveOnSignal&& o) noexcept : slot_(o.slot_) { o.slot_ = -1; }
  RemoveOnSignal& operator=(RemoveOnSignal&& o) noexcept;
  RemoveOnSignal(const RemoveOnSignal&) = delete;
  RemoveOnSignal& operator=(const RemoveOnSignal&) = delete;
  // The path is no longer removed on a signal (it was renamed into place, or removed).
  void release();

 private:
  int slot_ = -1;
};

// SIGINT, SIGTERM and SIGHUP held back on this thread while it lives (delivered when it
// ends): around making a file and registering it, so that a signal between the two cannot
// leave the file unregistered.
class SignalsHeld {
 public:
  SignalsHeld();
  ~SignalsHeld();
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_;
};

}  // namespace hs
