#pragma once
// Small pieces the check functions share.
#include <cmath>
#include <string>
#include <vector>

#include "verify/check_result.hpp"
#include "verify/scenario.hpp"

namespace vac::verify {

// A declared known discrepancy: [[known_discrepancy]] quantity, R_s_mm, cause.
struct KnownDiscrepancy {
  std::string quantity;
  double skin_radius_mm = 0;
  std::string cause;
};
std::vector<KnownDiscrepancy> known_discrepancies(const Scenario& s);

// Sets the outcome of a comparison: pass within tolerance; outside it, a declared discrepancy is
// reported (with its cause), anything else fails. A declared discrepancy that now matches fails too,
// so stale declarations are noticed.
void judge(CheckResult& r, const KnownDiscrepancy* declared);

inline CheckResult make_result(const std::string& scenario, const std::string& check, const std::string& item,
                               double expected, double got, double tolerance, const std::string& unit,
                               const std::string& note) {
  CheckResult r;
  r.scenario = scenario;
  r.check = check;
  r.item = item;
  r.expected = expected;
  r.got = got;
  r.tolerance = tolerance;
  r.unit = unit;
  r.note = note;
  r.outcome = std::fabs(got - expected) <= tolerance ? Outcome::pass : Outcome::fail;
  return r;
}

std::string fmt(double v, int digits = 6);

}  // namespace vac::verify
