#pragma once
// Progress of a long run, on stderr. Nothing for the first 2 s (a short run stays silent). Then, on a
// terminal, one line rewritten at most five times a second, with the fraction done and an estimate of
// the time left; elsewhere (a CI log) a plain line every 10 s. A quiet Progress prints nothing.
#include <chrono>
#include <memory>
#include <string>
#include <thread>

namespace vac::io {

class Progress {
public:
  Progress(std::string label, bool quiet);
  ~Progress();  // clears a terminal line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` in [0, 1] of the work (an upper bound of the work is fine: the estimate is then an upper
  // bound too), or negative where it is not known; `detail` what a reader wants beside it ("step 2000,
  // residual 3e-5").
  void update(double done, const std::string& detail);

private:
  std::string label_;
  bool quiet_, terminal_, shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// Progress of work that reports no fraction and runs in calls that cannot report (a scene's set-up:
// generating its particles, the neighbour lists, the first skin trace): after 2 s, the current phase and
// the time so far, from a thread of its own, as often as Progress prints. A quiet one prints nothing.
class PhaseProgress {
public:
  PhaseProgress(std::string label, bool quiet);
  ~PhaseProgress();  // stops the thread and clears a terminal line
  PhaseProgress(const PhaseProgress&) = delete;
  PhaseProgress& operator=(const PhaseProgress&) = delete;
  void phase(std::string what);

private:
  struct Shared;
  std::unique_ptr<Shared> shared_;
  std::thread thread_;
};

}  // namespace vac::io
