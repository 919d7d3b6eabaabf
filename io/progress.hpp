#pragma once
// Progress of a long run, on stderr. Nothing for the first 2 s (a short run stays silent). Then, on a
// terminal, one line rewritten at most five times a second, with the fraction done and an estimate of
// the time left; elsewhere (a CI log) a plain line every 10 s. A quiet Progress prints nothing.
#include <chrono>
#include <string>

namespace vac::io {

class Progress {
public:
  Progress(std::string label, bool quiet);
  ~Progress();  // clears a terminal line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` in [0, 1] of the work (an upper bound of the work is fine: the estimate is then an upper
  // bound too), `detail` what a reader wants beside it ("step 2000, residual 3e-5").
  void update(double done, const std::string& detail);

private:
  std::string label_;
  bool quiet_, terminal_, shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace vac::io
