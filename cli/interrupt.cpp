#include "cli/interrupt.hpp"

namespace vac::cli {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void record_signal(int signo) { received = signo; }

}  // namespace

InterruptGuard::InterruptGuard() {
  received = 0;
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

bool InterruptGuard::requested() const { return received != 0; }
int InterruptGuard::signal() const { return received; }
const char* InterruptGuard::name() const { return received == SIGINT ? "SIGINT" : received == SIGTERM ? "SIGTERM" : "no signal"; }

}  // namespace vac::cli
