#pragma once
// sin(x) for |x| <= pi/2, to within one ulp, without the general range reduction of libm's sin (which was
// a tenth of an edge-particle evaluation). The covered-angle kernels take sines of half-angles only, so
// their arguments lie in [-pi/2, pi/2] (prestress_kernels.hpp, half_angle). Below pi/4 it is fdlibm's
// __kernel_sin; from pi/4 to pi/2 it is sin x = cos(pi/2 - x) by fdlibm's __kernel_cos, with
// pi/2 - x = (pio2_hi - x) + pio2_lo exact in its first part (Sterbenz) and the tail handed to the kernel.
// The polynomials are fdlibm's minimax coefficients (errors below 2^-58 on |x| < pi/4). Beyond pi/2 it is
// std::sin (tests/analytic/fast_sin_test.cpp compares it with libm's over the whole range).
#include <cmath>

namespace vac {

inline double fast_sin_of_half_angle(double x) {
  constexpr double pio4 = 7.85398163397448278999e-01;
  constexpr double pio2_hi = 1.57079632679489655800e+00, pio2_lo = 6.12323399573676603587e-17;
  const double a = std::fabs(x);
  if (a < pio4) {
    constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                     S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                     S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
    if (a < 0x1p-27) return x;  // sin x = x (1 - x^2/6 ...) to the last bit
    const double z = x * x, v = z * x;
    const double r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    return x + v * (S1 + z * r);
  }
  if (!(a <= pio2_hi)) return std::sin(x);
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03, C3 = 2.48015872894767294178e-05,
                   C4 = -2.75573143513906633035e-07, C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double y = pio2_hi - a, tail = pio2_lo;  // cos(y + tail) = sin a
  const double z = y * y, w = z * z;
  const double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z, one_minus_hz = 1.0 - hz;
  const double c = one_minus_hz + (((1.0 - one_minus_hz) - hz) + (z * r - y * tail));
  return std::copysign(c, x);
}

}  // namespace vac
