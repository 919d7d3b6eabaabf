#include "verify/checks.hpp"

namespace vac::verify {

CheckResult CheckContext::result(const std::string& item, double expected, double got, double tolerance,
                                 const std::string& unit, const std::string& note) const {
  CheckResult r;
  r.scenario = scenario.name;
  r.check = check;
  r.item = item;
  r.expected = expected;
  r.got = got;
  r.tolerance = tolerance;
  r.unit = unit;
  r.note = note;
  return r;
}

}  // namespace vac::verify
