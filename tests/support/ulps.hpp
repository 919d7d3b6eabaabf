#pragma once
// Distance of a from the reference b in units of b's last place (the spacing of doubles just above |b|).
#include <cmath>

namespace vac::testing {

inline double ulps_apart(double a, double b) {
  if (a == b) return 0;
  const double scale = std::nextafter(std::fabs(b), INFINITY) - std::fabs(b);
  return std::fabs(a - b) / scale;
}

}  // namespace vac::testing
