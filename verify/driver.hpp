#pragma once
// The one driver: loads every scenario in a data directory, validates its keys against what its checks
// declare, runs each named check from the registry, judges every result, and collects them. A broken
// scenario is recorded as an input error; the others still run.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/svg_plot.hpp"
#include "verify/check_result.hpp"
#include "verify/run_cache.hpp"

namespace vac::verify {

struct VerifyOptions {
  std::filesystem::path data_dir = "data";
  std::string only;        // run only the scenario of this name (empty: all)
  bool fast = false;       // skip the expensive settings of DEM studies
  bool long_tier = false;  // the long tier: every scenario's [long] settings over its defaults
  int jobs = 0;            // scenarios run at once (0: one per core); the report is the same for any number
};

struct ScenarioInputError {
  std::filesystem::path file;
  std::string message;  // names the file, the line and the key
};

struct ScenarioSummary {
  std::string name, title, source;
  std::filesystem::path file;
  double seconds = 0;
  std::size_t first_figure = 0, figure_count = 0;      // its figures in VerificationRun::figures
  std::size_t first_markdown = 0, markdown_count = 0;  // its sections in VerificationRun::markdown
};

// One check of one scenario: its wall time on its worker, and the runs it made and reused (RunCache).
struct CheckTiming {
  std::string scenario, check;
  double seconds = 0;
  std::size_t runs_made = 0, runs_reused = 0;
  double made_seconds = 0, reused_seconds = 0;
};

struct VerificationRun {
  std::vector<CheckResult> results;
  std::vector<io::PlotFigure> figures;
  std::vector<std::string> markdown;
  std::vector<ScenarioInputError> input_errors;
  std::vector<ScenarioSummary> scenarios;  // those that ran, in order
  std::vector<CheckTiming> check_timings;  // in scenario and check order
  std::vector<RunRecord> runs;             // every run the cache made
  double seconds = 0;                      // wall time of the whole verification
  int scenarios_run = 0, jobs = 1;         // jobs: the workers it ran on
  double scenario_seconds() const;         // the scenarios' own times, summed (more than `seconds` on several workers)

  bool all_must_hold_pass() const;
  int exit_code() const;  // 2 on any input error, else 1 on any failed check, else 0
};

class Scenario;
// Every key of the scenario is one its checks read, every check is registered: InputError (file:line:
// key) otherwise. The driver calls it before any check runs.
void validate_scenario(const Scenario& scenario);

// `on_progress` (may be empty) is told the fraction of the scenario files done and what runs now.
VerificationRun run_verification(const VerifyOptions& options,
                                 const std::function<void(double done, const std::string& what)>& on_progress = {});

}  // namespace vac::verify
