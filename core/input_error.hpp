#pragma once
// The one error hierarchy for bad input anywhere in the toolkit. The CLI turns an InputError into one
// line on stderr and exit code 2, so its message must name the input, its value and the rule it breaks.
// Readers derive their own errors from it (io::TomlError, io::OutputError, dem::SimulationError), so a
// caller catches one type and never translates between them.
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/number_format.hpp"

namespace vac {

class InputError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

// An input file or directory that is not there (Python raises FileNotFoundError for it, the CLI exits 2).
class MissingFileError : public InputError {
public:
  using InputError::InputError;
};

[[noreturn, gnu::cold, gnu::noinline]] inline void throw_not_positive_finite(std::string_view name, double value,
                                                                             const char* unit) {
  throw InputError(std::string(name) + " = " + format_number(value) + " " + unit + ": must be positive and finite");
}

// Throws unless value is finite and > 0. `name` is the parameter as the user knows it ("R_p;i", "--rp").
// The message is built only on failure: the closed-form calculator checks nine inputs per evaluation.
inline void require_positive_finite(std::string_view name, double value, const char* unit) {
  if (!std::isfinite(value) || !(value > 0.0)) throw_not_positive_finite(name, value, unit);
}

}  // namespace vac
