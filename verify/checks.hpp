#pragma once
// The registry of named checks. A scenario lists checks by name under [[checks]]; the driver looks
// each one up here, so adding a check is adding one function and one registry line.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "io/svg_plot.hpp"
#include "verify/check_result.hpp"
#include "verify/scenario.hpp"

namespace vac::verify {

// What a check adds to the report besides its results: figures (data, rendered as SVG and kept in
// the JSON) and Markdown sections (tables, fit reports).
struct ReportExtras {
  std::vector<io::PlotFigure> figures;
  std::vector<std::string> markdown;
  bool fast = false;  // --fast: the check runs its cheapest settings only
};

using CheckFunction =
    std::function<std::vector<CheckResult>(const Scenario&, const toml::table& check_spec, ReportExtras& extras)>;

const std::map<std::string, CheckFunction>& check_registry();

}  // namespace vac::verify
