#pragma once
// Small pieces the check functions share.
#include <string>
#include <vector>

#include "core/number_format.hpp"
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
const KnownDiscrepancy* find_declared(const std::vector<KnownDiscrepancy>& known, const std::string& quantity,
                                      double R_s_mm);

// The one verdict: a failed precondition fails; a declared discrepancy is reported with its cause while
// it lies outside the tolerance and fails once it matches (so stale declarations are noticed); within
// the tolerance passes; outside it, an explained deviation is reported and anything else fails.
void judge(CheckResult& r);

// Reports print figures to 6 significant digits unless they say otherwise.
using vac::significant;

}  // namespace vac::verify
