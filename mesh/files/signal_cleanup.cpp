#include "files/signal_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace hs {

namespace {

// A fixed table the handler can walk without allocating: room for the frames of the longest
// sweep (100,000) and more; past it a path is simply not registered. A cursor that goes round
// finds a free slot at once when paths are released in about the order they came.
constexpr int kSlots = 1 << 17;
std::atomic<int> g_cursor{0};
struct Slot {
  std::atomic<char*> path{nullptr};
  bool folder = false;
};
Slot g_slots[kSlots];
// Set by the handler before it walks the table: a path registered on another thread while
// the handler runs removes itself (the constructor checks), so none is missed.
std::atomic<bool> g_stopping{false};

void remove_all(int sig) {
  g_stopping.store(true, std::memory_order_seq_cst);
  for (int pass = 0; pass < 2; ++pass)
    for (Slot& s : g_slots) {
      const char* p = s.path.load(std::memory_order_acquire);
      if (!p || s.folder != (pass == 1)) continue;
      if (pass == 0) ::unlink(p);
      else ::rmdir(p);
    }
  // End by the same signal, as if it had not been caught.
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

void remove_registered_on_signals() {
  struct sigaction sa {};
  sa.sa_handler = remove_all;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, sig);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

RemoveOnSignal::RemoveOnSignal(const std::string& path, bool folder) {
  char* copy = ::strdup(path.c_str());
  if (!copy) return;
  const int start = g_cursor.load(std::memory_order_relaxed);
  for (int i = 0; i < kSlots; ++i) {
    const int k = (start + i) % kSlots;
    if (g_slots[k].path.load(std::memory_order_relaxed)) continue;
    g_slots[k].folder = folder;
    char* expected = nullptr;
    if (g_slots[k].path.compare_exchange_strong(expected, copy, std::memory_order_seq_cst)) {
      slot_ = k;
      g_cursor.store((k + 1) % kSlots, std::memory_order_relaxed);
      if (g_stopping.load(std::memory_order_seq_cst)) folder ? ::rmdir(copy) : ::unlink(copy);
      return;
    }
  }
  std::free(copy);
}

RemoveOnSignal& RemoveOnSignal::operator=(RemoveOnSignal&& o) noexcept {
  if (this != &o) {
    release();
    slot_ = o.slot_;
    o.slot_ = -1;
  }
  return *this;
}

SignalsHeld::SignalsHeld() {
  sigset_t block;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
  ::pthread_sigmask(SIG_BLOCK, &block, &old_);
}

SignalsHeld::~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

void RemoveOnSignal::release() {
  if (slot_ < 0) return;
  // Blocks the signals while the slot is emptied, so the handler never reads a freed path.
  sigset_t block, old;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
  ::pthread_sigmask(SIG_BLOCK, &block, &old);
  char* p = g_slots[slot_].path.exchange(nullptr, std::memory_order_acq_rel);
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  std::free(p);
  slot_ = -1;
}

}  // namespace hs
