#pragma once
// SIGINT and SIGTERM. The program installs one handler for both at start (install_signal_handlers).
// While an InterruptGuard lives (a run that can stop at the end of a step and keep what it has), the
// first signal is only recorded: the run stops, writes its summary (marked interrupted) and restart
// state, and the program exits 128 + the signal (130, 143). A second signal, or the first where no guard
// lives, ends the process at once, whatever it is doing: the file being written and the output
// directory's lock are removed (io/exit_cleanup.hpp), every file already written is kept, and the
// process ends by the signal's default action (a shell reports 130 or 143).
#include <csignal>

namespace vac::cli {

void install_signal_handlers();

// What the program is setting up (a string literal, or nullptr once it runs): a signal during set-up, when
// nothing stops gracefully, says what it stopped.
void set_phase(const char* phase);
const char* current_phase();

class InterruptGuard {
public:
  InterruptGuard();   // the first signal from now on asks for a graceful stop
  ~InterruptGuard();  // and from here on ends the process again
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  bool requested() const;
  int signal() const;  // 0 if none
  int exit_code() const { return 128 + signal(); }
  const char* name() const;
};

}  // namespace vac::cli
