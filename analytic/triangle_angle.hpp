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

#include "analytic/fast_atan.hpp"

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

// The two legs of the half-angle: tan(theta/2) = opposite / adjacent, each the square root of a product
// of two factors. One sqrt of the rounded product is within 0.75 ulp (against 1.5 for the product of two
// roots) and takes half the square-root unit, which the divisions share and which bounds an
// evaluation; where the product would leave [2^-1000, 2^1000] (sides of 1e-160 mm or 1e160 mm relative to
// the others), the roots are taken apart so the product cannot underflow or overflow. Precondition:
// f.is_triangle().
struct HalfAngleLegs {
  double opposite = 0, adjacent = 0;
};
inline double root_of_product(double p, double q) {
  const double product = p * q;
  return product >= 0x1p-1000 && product <= 0x1p1000 ? std::sqrt(product) : std::sqrt(p) * std::sqrt(q);
}
inline HalfAngleLegs half_angle_legs(const HalfAngleFactors& f) {
  return {root_of_product(f.c_minus_a_plus_b, f.c_plus_a_minus_b),
          root_of_product(f.a_plus_b_minus_c, f.a_plus_b_plus_c)};
}

// Angle in [0, pi] rad.
inline double angle_from_legs(const HalfAngleLegs& l) { return 2.0 * fast_atan2(l.opposite, l.adjacent); }

// The bits of pi and pi/2 that a double drops: pi = std::numbers::pi + pi_lo to about 1e-32.
inline constexpr double pi_lo = 1.2246467991473532e-16;

// Where the result is at least this (rad), pi - theta and pi/2 - theta are taken by subtraction from the
// angle: pi_hi - theta is exact for theta in [pi/2, 2 pi], pi_hi/2 - theta for theta in [pi/4, pi] (Sterbenz),
// and either rounds once outside that, so the result carries the angle's absolute error (a few ulps of pi, against the 1e-14 rad the precision sweep asks)
// and at most 2.2e-16 / 0.5 of relative error. Below it a second atan2 keeps the relative accuracy that
// a small supplement or complement needs. The threshold saves one atan2 in most evaluations, and for the
// complement the exact products its atan2 needs.
inline constexpr double subtract_above_rad = 0.5;

// pi - theta, with the same relative accuracy when theta is close to pi: cot(theta/2) = 1 / tan(theta/2).
inline double supplement_from_legs(const HalfAngleLegs& l, double theta) {
  const double by_subtraction = (3.14159265358979323846 - theta) + pi_lo;
  return by_subtraction >= subtract_above_rad ? by_subtraction : 2.0 * fast_atan2(l.adjacent, l.opposite);
}

// pi/2 - theta by subtraction: accurate where it is at least subtract_above_rad in magnitude.
inline double complement_by_subtraction(double theta) { return (0.5 * 3.14159265358979323846 - theta) + 0.5 * pi_lo; }

// pi/2 - theta, accurate when theta is close to pi/2. With tan(theta/2) = y/x,
// tan(pi/4 - theta/2) = (x - y)/(x + y) = (x^2 - y^2)/(x + y)^2, and x^2 - y^2 is handed in by the
// caller, computed without cancellation (it is 4ab cos(theta) times a positive scale, see its callers).
inline double complement_from_legs(const HalfAngleLegs& l, double x2_minus_y2) {
  const double sum = l.adjacent + l.opposite;
  return 2.0 * fast_atan2(x2_minus_y2, sum * sum);
}

}  // namespace vac
