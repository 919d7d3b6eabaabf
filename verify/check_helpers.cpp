#include "verify/check_helpers.hpp"

#include <cstdio>

namespace vac::verify {

std::vector<KnownDiscrepancy> known_discrepancies(const Scenario& s) {
  std::vector<KnownDiscrepancy> known;
  if (const toml::array* list = s.document["known_discrepancy"].as_array()) {
    for (const toml::node& n : *list) {
      const toml::table* k = n.as_table();
      if (!k) s.fail(n, "known_discrepancy", "must be an array of tables");
      known.push_back({s.string(*k, "quantity", "known_discrepancy.quantity"),
                       s.number(*k, "R_s_mm", "known_discrepancy.R_s_mm"),
                       s.string(*k, "cause", "known_discrepancy.cause")});
    }
  }
  return known;
}

void judge(CheckResult& r, const KnownDiscrepancy* declared) {
  const bool within = std::fabs(r.deviation()) <= r.tolerance;
  if (within) {
    r.outcome = declared ? Outcome::fail : Outcome::pass;
    if (declared) r.note = "declared a known discrepancy, but it matches: remove the declaration";
  } else {
    r.outcome = declared ? Outcome::known_discrepancy : Outcome::fail;
    if (declared) r.note = declared->cause;
  }
}

std::string fmt(double v, int digits) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace vac::verify
