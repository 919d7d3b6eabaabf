#include "cli/interrupt.hpp"

#include <unistd.h>

#include <atomic>

#include "io/exit_cleanup.hpp"

namespace vac::cli {
namespace {

volatile std::sig_atomic_t received = 0;        // the first signal a guard recorded
std::atomic<const char*> setup_phase{nullptr};  // set-up under way (a string literal), for the message
volatile std::sig_atomic_t graceful_stop = 0;   // a guard lives

void say(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0' && n < 512) ++n;
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, text, n);
}

// Only async-signal-safe calls: write, unlink (remove_registered_paths), signal, sigprocmask, raise, and
// lock-free atomic loads.
extern "C" void on_signal(int signo) {
  if (graceful_stop && received == 0) {
    received = signo;
    return;
  }
  io::remove_registered_paths();
  if (const char* p = setup_phase.load(); p != nullptr && received == 0) {
    say("\nvacuumatics: interrupted during set-up (");
    say(p);
    say("): stopped there; no output was written\n");
  } else {
    say(received != 0 ? "\nvacuumatics: a second signal: ended at once (the files already written are kept)\n"
                      : "\nvacuumatics: interrupted: ended at once (the files already written are kept)\n");
  }
  std::signal(signo, SIG_DFL);
  sigset_t just_this;
  sigemptyset(&just_this);
  sigaddset(&just_this, signo);
  sigprocmask(SIG_UNBLOCK, &just_this, nullptr);
  std::raise(signo);   // delivered here, with the default action: the process ends
  _exit(128 + signo);  // (not reached)
}

}  // namespace

void set_phase(const char* p) { setup_phase.store(p); }
const char* current_phase() { return setup_phase.load(); }

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);  // one handler at a time for the pair
  sigaddset(&action.sa_mask, SIGTERM);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

InterruptGuard::InterruptGuard() {
  received = 0;
  graceful_stop = 1;
}

InterruptGuard::~InterruptGuard() { graceful_stop = 0; }

bool InterruptGuard::requested() const { return received != 0; }
int InterruptGuard::signal() const { return received; }
const char* InterruptGuard::name() const {
  return received == SIGINT ? "SIGINT" : received == SIGTERM ? "SIGTERM" : "no signal";
}

}  // namespace vac::cli
