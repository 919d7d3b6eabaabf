#include "verify/check_helpers.hpp"

#include <cmath>

namespace vac::verify {

std::vector<KnownDiscrepancy> known_discrepancies(const Scenario& s) {
  std::vector<KnownDiscrepancy> known;
  for (const io::TomlTable& k : s.root.tables("known_discrepancy")) {
    k.only_keys({"quantity", "R_s_mm", "cause"});
    known.push_back({k.string("quantity"), k.number("R_s_mm"), k.string("cause")});
  }
  return known;
}

const KnownDiscrepancy* find_declared(const std::vector<KnownDiscrepancy>& known, const std::string& quantity,
                                      double R_s_mm) {
  for (const auto& k : known)
    if (k.quantity == quantity && k.skin_radius_mm == R_s_mm) return &k;
  return nullptr;
}

void judge(CheckResult& r) {
  const bool within = r.above ? r.got > r.expected : std::fabs(r.deviation()) <= r.tolerance;
  if (r.failed_precondition) {
    r.outcome = Outcome::fail;
    r.note = *r.failed_precondition;
  } else if (r.declared_cause) {
    r.outcome = within ? Outcome::fail : Outcome::known_discrepancy;
    r.note = within ? "declared a known discrepancy, but it matches: remove the declaration" : *r.declared_cause;
  } else if (within) {
    r.outcome = Outcome::pass;
  } else if (r.explanation) {
    r.outcome = Outcome::known_discrepancy;
    r.note = *r.explanation;
  } else {
    r.outcome = Outcome::fail;
  }
}

}  // namespace vac::verify
