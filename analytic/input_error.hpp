#pragma once
// The one exception type for bad input anywhere in the toolkit. The CLI turns it into one line on
// stderr and exit code 2, so its message must name the input and say what is wrong with it.
#include <cmath>
#include <stdexcept>
#include <string>

namespace vac {

class InputError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

std::string format_number(double value);  // shortest form that round-trips, e.g. "-1", "1e-300", "nan"

// Throws unless value is finite and > 0. `name` is the parameter as the user knows it ("R_p;i", "--rp").
inline void require_positive_finite(const std::string& name, double value, const char* unit) {
  if (!std::isfinite(value) || !(value > 0.0))
    throw InputError(name + " = " + format_number(value) + " " + unit + ": must be positive and finite");
}

}  // namespace vac
