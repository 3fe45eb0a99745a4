#include "common/interrupt.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <string>

namespace amr {
namespace {

// Written by the handler, read by every worker thread: a lock-free atomic is safe for both.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");

extern "C" void recordSignal(int sig) {
  g_signal.store(sig, std::memory_order_relaxed);
  std::signal(SIGINT, SIG_DFL);  // the next signal of either kind takes the default action
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

Interrupted::Interrupted(int sig)
    : std::runtime_error(std::string("stopped by ") + (sig == SIGINT    ? "SIGINT"
                                                       : sig == SIGTERM ? "SIGTERM"
                                                                        : "a signal")),
      signal_(sig) {}

void installInterruptHandlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = recordSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction before;
    // A signal the caller ignores stays ignored (nohup, a shell's background job and SIGINT).
    if (sigaction(sig, nullptr, &before) == 0 && before.sa_handler == SIG_IGN) continue;
    sigaction(sig, &sa, nullptr);
  }
}

int pendingSignal() { return g_signal.load(std::memory_order_relaxed); }

void throwIfInterrupted() {
  if (const int sig = pendingSignal()) throw Interrupted(sig);
}

}  // namespace amr
