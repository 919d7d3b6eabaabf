#include "io/progress.hpp"

#include <unistd.h>

#include <condition_variable>
#include <cstdio>
#include <mutex>

#include "core/number_format.hpp"
#include "io/text_wrap.hpp"

namespace vac::io {

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() {
  if (shown_ && terminal_) std::fprintf(stderr, "\r%*s\r", static_cast<int>(terminal_width - 1), "");
}

void Progress::update(double done, const std::string& detail) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 2.0) return;
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (terminal_ ? 0.2 : 10.0)) return;
  last_ = now;
  std::string line = label_ + ": ";
  if (done >= 0)
    line += significant(100 * done, 3) + " %" +
            (done > 0 && done < 1 ? ", about " + significant(elapsed * (1 - done) / done, 2) + " s left" : "") + " ";
  // Appended piece by piece: GCC 12 warns of an overlapping copy (-Wrestrict, a false positive) in
  // "(" + std::string once this file shares a unity translation unit with others.
  line += '(';
  line += significant(elapsed, 3);
  line += " s)";
  if (!detail.empty()) line += "; " + detail;
  if (display_width(line) > terminal_width - 1) line = wrap(line, terminal_width - 4, "", 1)[0] + "...";
  if (terminal_)
    std::fprintf(stderr, "\r%-*s", static_cast<int>(terminal_width - 1), line.c_str());
  else
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
  shown_ = true;
}

struct PhaseProgress::Shared {
  std::mutex mutex;
  std::condition_variable wake;
  bool stop = false;
  std::string what;
};

PhaseProgress::PhaseProgress(std::string label, bool quiet) : shared_(std::make_unique<Shared>()) {
  if (quiet) return;
  thread_ = std::thread([label = std::move(label), s = shared_.get()] {
    Progress progress(label, false);
    std::unique_lock lock(s->mutex);
    while (!s->stop) {
      s->wake.wait_for(lock, std::chrono::milliseconds(200));
      if (!s->stop) progress.update(-1, "set-up: " + s->what);
    }
  });
}

PhaseProgress::~PhaseProgress() {
  {
    const std::lock_guard lock(shared_->mutex);
    shared_->stop = true;
  }
  shared_->wake.notify_one();
  if (thread_.joinable()) thread_.join();
}

void PhaseProgress::phase(std::string what) {
  const std::lock_guard lock(shared_->mutex);
  shared_->what = std::move(what);
}

}  // namespace vac::io
