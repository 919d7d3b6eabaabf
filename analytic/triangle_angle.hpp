#pragma once
// Angles of a triangle from its sides, without acos.
//
// For sides a, b enclosing the angle theta and the opposite side c, the law of cosines gives
//   1 - cos theta = (c - a + b)(c + a - b) / (2ab),   1 + cos theta = (a + b - c)(a + b + c) / (2ab),
// so  tan(theta/2) = sqrt( (c - a + b)(c + a - b) / ((a + b - c)(a + b + c)) ).
// Each factor is a signed sum of the sides, formed by the caller with compensated sums (it often knows
// exact differences, such as R_i - R_j for two inflated radii), so no factor carries cancellation error.
// atan2 of the two square roots is then accurate to a few ulps over the whole range 0..pi: this is
// Kahan's remedy for needle-like triangles, where acos of a value near +-1 loses half the digits.

#include <cmath>

namespace vac {

struct HalfAngleFactors {
  double c_minus_a_plus_b;  // >= 0 for a triangle
  double c_plus_a_minus_b;  // >= 0
  double a_plus_b_minus_c;  // >= 0
  double a_plus_b_plus_c;   // > 0
  bool is_triangle() const {
    return c_minus_a_plus_b >= 0.0 && c_plus_a_minus_b >= 0.0 && a_plus_b_minus_c >= 0.0 && a_plus_b_plus_c > 0.0;
  }
};

// Angle in [0, pi] rad. Precondition: f.is_triangle().
inline double angle_from_factors(const HalfAngleFactors& f) {
  // sqrt of each factor separately keeps products of huge or tiny sides (1e12 mm, 1e-12 mm) in range.
  const double opposite = std::sqrt(f.c_minus_a_plus_b) * std::sqrt(f.c_plus_a_minus_b);
  const double adjacent = std::sqrt(f.a_plus_b_minus_c) * std::sqrt(f.a_plus_b_plus_c);
  return 2.0 * std::atan2(opposite, adjacent);
}

// pi - theta, with the same relative accuracy when theta is close to pi: cot(theta/2) = 1 / tan(theta/2).
inline double supplement_from_factors(const HalfAngleFactors& f) {
  const double opposite = std::sqrt(f.c_minus_a_plus_b) * std::sqrt(f.c_plus_a_minus_b);
  const double adjacent = std::sqrt(f.a_plus_b_minus_c) * std::sqrt(f.a_plus_b_plus_c);
  return 2.0 * std::atan2(adjacent, opposite);
}

// pi/2 - theta, accurate when theta is close to pi/2. With tan(theta/2) = y/x,
// tan(pi/4 - theta/2) = (x - y)/(x + y) = (x^2 - y^2)/(x + y)^2, and x^2 - y^2 is handed in by the
// caller, computed without cancellation (it is 4ab cos(theta) times a positive scale, see its callers).
inline double complement_from_factors(const HalfAngleFactors& f, double x2_minus_y2) {
  const double y = std::sqrt(f.c_minus_a_plus_b) * std::sqrt(f.c_plus_a_minus_b);
  const double x = std::sqrt(f.a_plus_b_minus_c) * std::sqrt(f.a_plus_b_plus_c);
  return 2.0 * std::atan2(x2_minus_y2, (x + y) * (x + y));
}

}  // namespace vac
