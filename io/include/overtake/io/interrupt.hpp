// Ctrl-C and kill for long runs: while an InterruptGuard lives, SIGINT and SIGTERM set a flag
// that the run polls between steps, so it can stop cleanly (write what it has, keep its last
// checkpoint) instead of dying mid-write. The flag is the one piece of process-wide state a
// signal handler can touch (a volatile sig_atomic_t); the guard restores the previous handlers.
#pragma once

namespace overtake::io {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// True once SIGINT or SIGTERM arrived while this guard was installed.
  bool requested() const;
};

}  // namespace overtake::io
