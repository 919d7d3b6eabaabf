#pragma once
// The outcome of one named check on one item (a table cell, a contact, a fit), with every figure a
// report needs. A check fills in the figures and what bears on the verdict; the driver then judges
// every result in one place (judge, verify/check_helpers.hpp).
#include <optional>
#include <string>

namespace vac::verify {

enum class Outcome {
  pass,               // within tolerance
  fail,               // outside tolerance, and it must hold: the run exits 1
  known_discrepancy,  // outside tolerance, declared in the scenario or explained by the check: reported, not failing
};

struct CheckResult {
  std::string scenario;
  std::string check;                // the registry name
  std::string item;                 // what was compared, e.g. "F_n @ R_s = 50 mm"
  Outcome outcome = Outcome::fail;  // set by judge()
  double expected = 0;              // the reference (the printed value, the closed form, ...)
  double got = 0;                   // the computed value
  double tolerance = 0;             // allowed |got - expected|
  bool above = false;               // a one-sided check instead: it holds when got > expected
  std::string unit;
  std::string expected_text;  // the reference as printed, when it was printed
  std::string note;           // the tolerance's reason, or the discrepancy's likely cause
  double seconds = 0;         // wall time of the computation behind it
  bool timing = false;        // the figure is chosen by wall times (the cheapest setting): a baseline reports it only

  // What the verdict weighs besides the figures.
  std::optional<std::string> declared_cause;       // the scenario declares this item a known discrepancy
  std::optional<std::string> explanation;          // the check explains a deviation (e.g. by an independent solve)
  std::optional<std::string> failed_precondition;  // the figure cannot count (e.g. the run did not relax)

  double deviation() const { return got - expected; }
};

}  // namespace vac::verify
