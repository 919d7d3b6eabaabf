#pragma once
// The toolkit's two ways of printing a number: exact (shortest round-trip form, for messages that
// quote a user's value and for machine-read text) and rounded to significant digits (tables, reports).
#include <cstddef>
#include <string>

namespace vac {

std::string format_number(double value);                // shortest form that round-trips, e.g. "-1", "1e-300", "nan"
std::string significant(double value, int digits = 6);  // printf's %.<digits>g

}  // namespace vac

namespace vac {

// "1 disk", "7 disks": a count with its noun.
inline std::string count_of(std::size_t n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace vac
