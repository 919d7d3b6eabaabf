#pragma once
// Regression against a baseline: the report.json of an earlier run. Every result is compared with the
// baseline's under that result's own tolerance (a computed value that moved by more than the check
// allows has drifted), and every figure's every point to a relative 1e-9 (figures carry no tolerance;
// 1e-9 is far above the round-off of a deterministic rerun, 0 here, and far below any change of a
// model). Results and figures that depend on wall times are reported, never counted as drift. A result
// the baseline has and this run has not is drift too (a check disappeared); a new one is listed.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "verify/driver.hpp"

namespace vac::verify {

struct Drift {
  std::string what;  // "scenario: item" or "figure name: series"
  double old_value = 0, new_value = 0, tolerance = 0;
  bool timing = false;  // reported only
  std::string remark;   // for what has no value to compare ("missing in this run", "new")
};

struct BaselineComparison {
  std::filesystem::path baseline;
  std::vector<Drift> drifts;  // every difference found, timing ones included
  std::size_t compared_results = 0, compared_points = 0;
  bool drifted() const;  // any difference that is not a timing one
};

// Throws InputError for a baseline that cannot be read or is not a report.json.
BaselineComparison compare_with_baseline(const VerificationRun& run, const std::filesystem::path& baseline_json);
void print_comparison(const BaselineComparison& c, std::ostream& out);

}  // namespace vac::verify
