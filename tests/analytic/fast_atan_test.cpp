// fast_atan2 against the libm atan2 (correctly rounded in glibc): within 1 ulp over ratios from 1e-20
// to 1e20 of either sign, every reduction interval's edges included, and the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/fast_atan.hpp"

namespace vac {
namespace {

double ulps_apart(double a, double b) {
  if (a == b) return 0;
  const double scale = std::nextafter(std::fabs(b), INFINITY) - std::fabs(b);
  return std::fabs(a - b) / scale;
}

TEST(FastAtan, WithinOneUlpOfLibmOverTwentyDecadesEitherWay) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> decade(-20, 20), unit(0, 1);
  double worst = 0;
  for (int k = 0; k < 1000000; ++k) {
    const double y = std::pow(10.0, decade(random)) * (unit(random) < 0.2 ? -1 : 1), x = std::pow(10.0, decade(random));
    worst = std::max(worst, ulps_apart(fast_atan2(y, x), std::atan2(y, x)));
  }
  EXPECT_LE(worst, 1.0);
}

TEST(FastAtan, TheReductionBreakpointsAndTheSpecialValues) {
  for (double t : {0.4375, 0.6875, 1.1875, 2.4375, 0x1p-27, 0x1p66, 0.5, 1.0, 1.5})
    for (double s : {std::nextafter(t, 0.0), t, std::nextafter(t, INFINITY)}) EXPECT_LE(ulps_apart(fast_atan2(s, 1.0), std::atan2(s, 1.0)), 1.0) << s;
  EXPECT_EQ(fast_atan2(0.0, 1.0), 0.0);
  EXPECT_EQ(fast_atan2(0.0, 0.0), 0.0);
  EXPECT_EQ(fast_atan2(1.0, 0.0), std::atan2(1.0, 0.0));
  EXPECT_EQ(fast_atan2(-1.0, 0.0), std::atan2(-1.0, 0.0));
  EXPECT_EQ(fast_atan2(1e300, 1e-300), std::atan2(1e300, 1e-300));
  EXPECT_EQ(fast_atan2(1e-300, 1e300), std::atan2(1e-300, 1e300));
  EXPECT_TRUE(std::isnan(fast_atan2(NAN, 1.0)));
}

}  // namespace
}  // namespace vac
