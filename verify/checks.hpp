#pragma once
// The registry of named checks. A scenario lists checks by name under [[checks]]; the driver looks
// each one up here, so adding a check is adding one function and one registry line.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "verify/check_result.hpp"
#include "verify/scenario.hpp"

namespace vac::verify {

using CheckFunction = std::function<std::vector<CheckResult>(const Scenario&, const toml::table& check_spec)>;

const std::map<std::string, CheckFunction>& check_registry();

}  // namespace vac::verify
