#pragma once
// atan2(y, x) for x >= 0, to within one ulp, at a fraction of the cost of glibc's correctly rounded
// atan2 (which was half the time of an edge-particle evaluation). The method is the classic one of
// fdlibm's atan: the ratio t = |y|/x >= 0 is reduced to |t'| < 7/16 about one of the breakpoints 1/2, 1,
// 3/2 and infinity, whose arctangents are held as hi + lo pairs,
//   atan t = atan c + atan((t - c) / (1 + c t)),
// and atan t' = t' - t' z P(z), z = t'^2, with the minimax coefficients of that library for
// |t'| < 7/16 (P of degree 10 in z, error below 2^-60 relative). The reduced ratio is formed with one
// division (below), so the result is within 1 ulp (tests/analytic/fast_atan_test.cpp compares it with the libm
// atan2 over 1e6 ratios from 1e-20 to 1e20).
#include <cmath>
#include <limits>

namespace vac {

// atan(ay / x) for ay >= 0, x > 0, with the ratio never formed before its reduction: about breakpoint c,
// (t - c) / (1 + c t) = (ay - c x) / (x + c ay), one division instead of fdlibm's two (t = ay/x, then the
// reduced ratio). The numerators are exact by Sterbenz's lemma (2 ay - x, ay - x) or carry the one
// rounding of 1.5 x, which fdlibm's t carries too, so the reduced ratio is at least as accurate. The
// interval tests compare ay with x times the breakpoint; a product rounded by one ulp moves a ratio at
// the very edge to the neighbouring interval, whose expansion still holds there.
inline double fast_atan_of_ratio(double ay, double x) {
  // atan(1/2), atan(1), atan(3/2), atan(inf) as hi + lo.
  constexpr double atan_hi[] = {4.63647609000806093515e-01, 7.85398163397448278999e-01, 9.82793723247329054082e-01,
                                1.57079632679489655800e+00};
  constexpr double atan_lo[] = {2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17,
                                6.12323399573676603587e-17};
  constexpr double c[] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                          -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                          6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                          -3.65315727442169155270e-02, 1.62858201153657823623e-02};
  // Beyond 2^1000 the sums below (x + 1.5 ay) could overflow. Scaling both by 2^-200 is exact unless the
  // smaller one becomes subnormal, and then the ratio is below 2^-1800 or above 2^1800: the result is 0
  // or pi/2 either way.
  if (x > 0x1p1000 || ay > 0x1p1000) x *= 0x1p-200, ay *= 0x1p-200;
  if (!(ay < 0x1p66 * x)) {  // beyond 2^66, pi/2; NaN stays NaN, and so does inf / inf
    if (ay != ay || x != x || (ay == INFINITY && x == INFINITY)) return std::numeric_limits<double>::quiet_NaN();
    return atan_hi[3] + atan_lo[3];
  }
  int id = -1;
  double t;
  if (ay < 0.4375 * x) {
    t = ay / x;
    if (t < 0x1p-27) return t;  // atan t = t (1 - t^2/3 ...) to the last bit
  } else if (ay < 0.6875 * x) {
    id = 0, t = (2.0 * ay - x) / (2.0 * x + ay);
  } else if (ay < 1.1875 * x) {
    id = 1, t = (ay - x) / (ay + x);
  } else if (ay < 2.4375 * x) {
    id = 2, t = (ay - 1.5 * x) / (x + 1.5 * ay);
  } else {
    id = 3, t = -x / ay;
  }
  // atan t = t - t z P(z), P of degree 10 in z = t^2, by Estrin's scheme: pairs, then pairs of pairs in
  // z^2, z^4 and z^8, a dependency chain of four multiply-adds instead of Horner's ten. P's rounding
  // enters the result through t z P <= 0.064 t, so it stays far below half an ulp either way.
  const double z = t * t, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double p01 = c[0] + c[1] * z, p23 = c[2] + c[3] * z, p45 = c[4] + c[5] * z, p67 = c[6] + c[7] * z,
               p89 = c[8] + c[9] * z;
  const double q03 = p01 + p23 * z2, q47 = p45 + p67 * z2, q8_10 = p89 + c[10] * z2;
  const double polynomial = (q03 + q47 * z4) + q8_10 * z8;
  const double correction = t * (z * polynomial);
  if (id < 0) return t - correction;
  return atan_hi[id] - ((correction - atan_lo[id]) - t);
}

// atan2(y, x) for x >= 0 (every caller's second argument is a length or a square): in [-pi/2, pi/2].
inline double fast_atan2(double y, double x) {
  if (x == 0.0) return y == 0.0 ? y : std::copysign(1.57079632679489655800e+00, y);
  return std::copysign(fast_atan_of_ratio(std::fabs(y), x), y);
}

// The counter-clockwise turn in [0, 2 pi) whose cosine and sine are proportional to x and y (x = dot,
// y = cross of two directions), within 1 ulp of pi absolute: where x < 0, atan2(y, x) = +-pi - atan(y/|x|),
// which fast_atan2 takes with a positive second argument.
inline double fast_turn_angle(double y, double x) {
  constexpr double pi_rounded = 3.14159265358979311600e+00;
  const double angle = x >= 0.0 ? fast_atan2(y, x) : std::copysign(pi_rounded, y) - fast_atan2(y, -x);
  return angle < 0.0 ? angle + 2.0 * pi_rounded : angle;
}

// fast_turn_angle(y, x) > 0, without the arctangent where the answer needs none. The turn is 0 (or -0)
// only for x >= 0 with y zero, or so small against x that the reduced ratio underflows; it is NaN for a
// NaN or for inf / inf. With both finite, for x < 0 (a turn in [pi/2, 3 pi/2]) and for |y| > 2^-900 x (a
// ratio that no scaling or division takes to zero) it is positive; the rest are evaluated.
inline bool turn_angle_is_positive(double y, double x) {
  constexpr double largest = std::numeric_limits<double>::max();
  if (std::fabs(x) <= largest && std::fabs(y) <= largest && (x < 0.0 || std::fabs(y) > 0x1p-900 * x)) return true;
  return fast_turn_angle(y, x) > 0.0;
}

}  // namespace vac
