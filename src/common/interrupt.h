// Stopping a long run on SIGINT / SIGTERM: the signal handler only records the signal; the work
// loops (every backend's step loop, sweeps, pictures) call throwIfInterrupted(), and the exception
// unwinds through the output staging, which removes what it wrote. The earlier result is untouched.
#pragma once

#include <stdexcept>

namespace amr {

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }
  int exitStatus() const {
    return 128 + signal_;
  }  // the shell's convention: 130 SIGINT, 143 SIGTERM

 private:
  int signal_;
};

// Installs the handlers for SIGINT and SIGTERM. A second signal of either kind ends the process at
// once (the default action); the next run into the same destination removes the staging it left.
void installInterruptHandlers();
// The signal received so far, 0 if none.
int pendingSignal();
void throwIfInterrupted();

}  // namespace amr
