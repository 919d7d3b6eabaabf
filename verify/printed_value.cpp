#include "verify/printed_value.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

namespace vac::verify {

PrintedValue parse_printed_value(const std::string& text) {
  PrintedValue p;
  p.text = text;
  // Symbolic multiples of pi: [k](π|pi)[/n].
  for (const std::string symbol : {"π", "pi"}) {
    const auto at = text.find(symbol);
    if (at == std::string::npos) continue;
    const std::string before = text.substr(0, at), after = text.substr(at + symbol.size());
    double factor = before.empty() ? 1.0 : std::strtod(before.c_str(), nullptr);
    if (!before.empty() && before.find_first_not_of("0123456789.-") != std::string::npos)
      throw std::invalid_argument("cannot read the printed value '" + text + "'");
    if (!after.empty()) {
      if (after[0] != '/' || after.size() < 2 || after.find_first_not_of("0123456789", 1) != std::string::npos)
        throw std::invalid_argument("cannot read the printed value '" + text + "'");
      factor /= std::strtod(after.c_str() + 1, nullptr);
    }
    p.value = factor * std::numbers::pi;
    p.symbolic = true;
    return p;
  }
  char* end = nullptr;
  p.value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(p.value))
    throw std::invalid_argument("cannot read the printed value '" + text + "'");
  // The last printed digit sets the unit: count the digits after the point, minus any exponent.
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::atoi(text.c_str() + e + 1);
  const auto point = mantissa.find('.');
  const int decimals = point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  p.half_unit = 0.5 * std::pow(10.0, exponent - decimals);
  return p;
}

}  // namespace vac::verify
