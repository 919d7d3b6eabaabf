#pragma once
// The registry of named checks. A scenario lists checks by name under [[checks]]; the driver looks each
// one up here, validates the scenario's keys against what the checks declare, runs them and judges
// every result. Adding a check is one function and one registry line; each result carries its check's
// registry name.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "io/svg_plot.hpp"
#include "verify/check_result.hpp"
#include "verify/run_cache.hpp"
#include "verify/scenario.hpp"

namespace vac::verify {

// What a check adds to the report besides its results: figures (data, rendered as SVG and kept in
// the JSON) and Markdown sections (tables, fit reports).
struct ReportExtras {
  std::vector<io::PlotFigure> figures;
  std::vector<std::string> markdown;
};

struct CheckContext {
  const Scenario& scenario;
  const io::TomlTable& spec;  // this check's [[checks]] entry
  const std::string& check;   // its registry name
  ReportExtras& extras;
  RunCache& cache;
  bool fast = false;  // --fast: the check runs its cheapest settings only

  // A result of this scenario and check, to be judged by the driver.
  CheckResult result(const std::string& item, double expected, double got, double tolerance, const std::string& unit,
                     const std::string& note) const;
};

using CheckFunction = std::function<std::vector<CheckResult>(const CheckContext&)>;

struct CheckType {
  CheckFunction run;
  std::vector<std::string_view> check_keys;     // keys of its [[checks]] entry besides `name`
  std::vector<std::string_view> case_keys;      // keys it reads from [case]
  std::vector<std::string_view> table_keys;     // ... from [table]
  std::vector<std::string_view> settings_keys;  // ... from [settings]
};

const std::map<std::string, CheckType>& check_registry();

}  // namespace vac::verify
