#pragma once
// SIGINT and SIGTERM, caught while a run is going: the run stops at the end of its step, writes what it
// has (summary marked interrupted, restart state), and the program exits 128 + the signal (130, 143).
// The handlers only record the signal; everything else happens in the run's own thread.
#include <csignal>

namespace vac::cli {

class InterruptGuard {
public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  bool requested() const;
  int signal() const;  // 0 if none
  int exit_code() const { return 128 + signal(); }
  const char* name() const;

private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

}  // namespace vac::cli
