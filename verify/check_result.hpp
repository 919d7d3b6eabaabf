#pragma once
// The outcome of one named check on one item (a table cell, a contact, a fit), with every figure a
// report needs.
#include <string>

namespace vac::verify {

enum class Outcome {
  pass,                // within tolerance
  fail,                // outside tolerance, and it must hold: the run exits 1
  known_discrepancy,   // outside tolerance, declared in the scenario with its cause: reported, not failing
};

struct CheckResult {
  std::string scenario;
  std::string check;     // the registry name
  std::string item;      // what was compared, e.g. "F_n @ R_s = 50 mm"
  Outcome outcome = Outcome::pass;
  double expected = 0;   // the reference (the printed value, the closed form, ...)
  double got = 0;        // the computed value
  double tolerance = 0;  // allowed |got - expected|
  std::string unit;
  std::string expected_text;  // the reference as printed, when it was printed
  std::string note;           // the tolerance's reason, or the discrepancy's likely cause
  double seconds = 0;         // wall time of the computation behind it

  double deviation() const { return got - expected; }
};

}  // namespace vac::verify
