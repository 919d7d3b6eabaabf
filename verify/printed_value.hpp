#pragma once
// A number as a table prints it, with what the printing says about its precision.
#include <string>

namespace vac::verify {

struct PrintedValue {
  std::string text;       // exactly as printed, e.g. "46.9" or "π"
  double value = 0;       // what it denotes
  double half_unit = 0;   // half a unit of the last printed digit; 0 for an exact symbol
  bool symbolic = false;  // printed as a symbol (π), so exact
};

// Parses "4.4", "25.0", "-3", "1.5e-3", "π", "pi", "2π", "π/2". Throws std::invalid_argument with the
// text on anything else.
PrintedValue parse_printed_value(const std::string& text);

}  // namespace vac::verify
