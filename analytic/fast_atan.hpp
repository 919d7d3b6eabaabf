#pragma once
// atan2(y, x) for x >= 0, to within one ulp, at a fraction of the cost of glibc's correctly rounded
// atan2 (which was half the time of an edge-particle evaluation). The method is the classic one of
// fdlibm's atan: the ratio t = |y|/x >= 0 is reduced to |t'| < 7/16 about one of the breakpoints 1/2, 1,
// 3/2 and infinity, whose arctangents are held as hi + lo pairs,
//   atan t = atan c + atan((t - c) / (1 + c t)),
// and atan t' = t' - t' z P(z), z = t'^2, with the minimax coefficients of that library for
// |t'| < 7/16 (P of degree 10 in z, error below 2^-60 relative). The division and the reduction round
// once each, so the result is within 1 ulp (tests/analytic/fast_atan_test.cpp compares it with the libm
// atan2 over 1e6 ratios from 1e-20 to 1e20).
#include <cmath>

namespace vac {

inline double fast_atan_of_nonnegative(double t) {
  // atan(1/2), atan(1), atan(3/2), atan(inf) as hi + lo.
  constexpr double atan_hi[] = {4.63647609000806093515e-01, 7.85398163397448278999e-01, 9.82793723247329054082e-01,
                                1.57079632679489655800e+00};
  constexpr double atan_lo[] = {2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17,
                                6.12323399573676603587e-17};
  constexpr double c[] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                          -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                          6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                          -3.65315727442169155270e-02, 1.62858201153657823623e-02};
  if (!(t < 0x1p66)) return t != t ? t : atan_hi[3] + atan_lo[3];  // NaN stays NaN; beyond 2^66, pi/2
  int id = -1;
  if (t < 0.4375) {
    if (t < 0x1p-27) return t;  // atan t = t (1 - t^2/3 ...) to the last bit
  } else if (t < 0.6875) {
    id = 0, t = (2.0 * t - 1.0) / (2.0 + t);
  } else if (t < 1.1875) {
    id = 1, t = (t - 1.0) / (t + 1.0);
  } else if (t < 2.4375) {
    id = 2, t = (t - 1.5) / (1.0 + 1.5 * t);
  } else {
    id = 3, t = -1.0 / t;
  }
  const double z = t * t, w = z * z;
  // Even and odd coefficients evaluated apart (two short Horner chains instead of one long one).
  const double s1 = z * (c[0] + w * (c[2] + w * (c[4] + w * (c[6] + w * (c[8] + w * c[10])))));
  const double s2 = w * (c[1] + w * (c[3] + w * (c[5] + w * (c[7] + w * c[9]))));
  if (id < 0) return t - t * (s1 + s2);
  return atan_hi[id] - ((t * (s1 + s2) - atan_lo[id]) - t);
}

// atan2(y, x) for x >= 0 (every caller's second argument is a length or a square): in [-pi/2, pi/2].
inline double fast_atan2(double y, double x) {
  if (x == 0.0) return y == 0.0 ? y : std::copysign(1.57079632679489655800e+00, y);
  return std::copysign(fast_atan_of_nonnegative(std::fabs(y) / x), y);
}

}  // namespace vac
