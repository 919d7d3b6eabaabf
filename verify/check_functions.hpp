#pragma once
// The named checks, one function each; checks.cpp puts them in the registry.
#include "verify/checks.hpp"

namespace vac::verify {

std::vector<CheckResult> table_row_fits(const Scenario&, const toml::table&, ReportExtras&);
std::vector<CheckResult> membrane_fit_uniform(const Scenario&, const toml::table&, ReportExtras&);
std::vector<CheckResult> dem_matches_closed_form(const Scenario&, const toml::table&, ReportExtras&);
std::vector<CheckResult> dem_speed_accuracy_trade(const Scenario&, const toml::table&, ReportExtras&);
std::vector<CheckResult> beam_linear_small_loads(const Scenario&, const toml::table&, ReportExtras&);
std::vector<CheckResult> beam_opening_tensile_midspan(const Scenario&, const toml::table&, ReportExtras&);
std::vector<CheckResult> beam_skin_modes(const Scenario&, const toml::table&, ReportExtras&);
std::vector<CheckResult> beam_sweep(const Scenario&, const toml::table&, ReportExtras&);

}  // namespace vac::verify
