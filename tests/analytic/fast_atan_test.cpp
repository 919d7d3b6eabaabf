// fast_atan2 against the libm atan2 (correctly rounded in glibc): within 1 ulp over ratios from 1e-20
// to 1e20 of either sign, every reduction interval's edges included, and the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <random>

#include "analytic/fast_atan.hpp"
#include "tests/support/ulps.hpp"

namespace vac {
namespace {

using testing::ulps_apart;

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
  EXPECT_TRUE(std::isnan(fast_atan2(1.0, NAN)));
  EXPECT_TRUE(std::isnan(fast_atan2(INFINITY, INFINITY)));
  EXPECT_EQ(fast_atan2(INFINITY, 1.0), std::atan2(INFINITY, 1.0));
  EXPECT_EQ(fast_atan2(-1.0, INFINITY), std::atan2(-1.0, INFINITY));
}

// The reduced ratio is formed from y and x without their quotient, so sums such as x + 1.5 y must not
// overflow near the top of the range, and the interval tests (y against x times a breakpoint) must pick
// an interval that holds for any scale of x, not only x = 1.
TEST(FastAtan, RatiosAtTheEdgesOfTheRangeAndAtEveryBreakpointForAnyScale) {
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> ratio(0.3, 3.0), mantissa(1.0, 1.79);
  double worst = 0;
  for (int k = 0; k < 100000; ++k) {
    const double x = mantissa(random) * 1e308, y = std::min(ratio(random) * x, 1.79e308);
    worst = std::max(worst, ulps_apart(fast_atan2(y, x), std::atan2(y, x)));
    worst = std::max(worst, ulps_apart(fast_atan2(x, y), std::atan2(x, y)));
    worst = std::max(worst, ulps_apart(fast_atan2(y * 1e-300, x * 1e-300), std::atan2(y * 1e-300, x * 1e-300)));
  }
  EXPECT_LE(worst, 1.0);
  for (double x : {3.7, 1e-200, 7e250})
    for (double t : {0.4375, 0.6875, 1.1875, 2.4375, 0x1p-27, 0x1p66})
      for (double s : {std::nextafter(t * x, 0.0), t * x, std::nextafter(t * x, INFINITY)})
        EXPECT_LE(ulps_apart(fast_atan2(s, x), std::atan2(s, x)), 1.0) << s << " / " << x;
}

// fast_turn_angle, the skin's covered angle from the dot and cross of its two ends' directions: within
// 2 ulps of 2 pi (absolute) of libm's atan2 wrapped to [0, 2 pi) in every quadrant, on the axes (both
// signs of zero) and within one ulp of either side of them; 0 only for a zero turn.
TEST(FastAtan, TheTurnAngleCoversTheCircle) {
  const double two_pi = 2 * std::numbers::pi, ulp = std::nextafter(two_pi, 8.0) - two_pi;
  auto libm_turn = [&](double y, double x) {
    const double a = std::atan2(y, x);
    return a < 0 ? a + two_pi : a;
  };
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);
  double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double a = angle(random), x = std::cos(a), y = std::sin(a);
    worst = std::max(worst, std::fabs(fast_turn_angle(y, x) - libm_turn(y, x)) / ulp);
  }
  for (double x : {1.0, -1.0, 1e-300, -1e-300, 0.0, -0.0})
    for (double y : {0.0, -0.0, 1e-300, -1e-300, 1.0, -1.0, std::nextafter(0.0, 1.0), -std::nextafter(0.0, 1.0)}) {
      if (x == 0 && y == 0) continue;
      worst = std::max(worst, std::fabs(fast_turn_angle(y, x) - libm_turn(y, x)) / ulp);
    }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(fast_turn_angle(0.0, 1.0), 0.0);
  EXPECT_GT(fast_turn_angle(-1e-300, 1.0), 6.28);  // just short of a full turn
  EXPECT_DOUBLE_EQ(fast_turn_angle(-0.0, -1.0), std::numbers::pi);
  std::printf("worst turn %.2f ulps of 2 pi\n", worst);
}

}  // namespace
}  // namespace vac
