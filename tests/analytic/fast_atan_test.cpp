// fast_atan2 against the libm atan2 (correctly rounded in glibc): within 1 ulp over ratios from 1e-20
// to 1e20 of either sign, every reduction interval's edges included, and the special values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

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
    for (double s : {std::nextafter(t, 0.0), t, std::nextafter(t, INFINITY)})
      EXPECT_LE(ulps_apart(fast_atan2(s, 1.0), std::atan2(s, 1.0)), 1.0) << s;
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

// turn_angle_is_positive against the test it stands for, fast_turn_angle(y, x) > 0, over every pair of a
// set of values meant to reach each of its branches: zeros of both signs, subnormals, values either side
// of the 2^-900 shortcut and of the arctangent's underflow (ratios near 2^-1075), and of its 2^1000
// scaling, DBL_MAX, infinities and NaN, and random pairs over 600 decades either way.
TEST(FastAtan, TheTurnsPositivityWithoutItsArctangentIsTheArctangentsTest) {
  const double tiny = std::nextafter(0.0, 1.0), huge = std::numeric_limits<double>::max();
  std::vector<double> values{0.0, tiny, 2 * tiny, 0x1p-1022, 1e-300,   0x1p-900, 0x1p-899, 0x1p-75,  0.5,
                             1.0, 3.0,  0x1p200,  0x1p1000,  0x1p1001, 1e307,    huge,     INFINITY, NAN};
  for (double v : std::vector<double>(values))
    values.push_back(std::nextafter(v, 0.0)), values.push_back(std::nextafter(v, INFINITY));
  for (double v : std::vector<double>(values)) values.push_back(-v);
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0), coin(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) values.push_back((coin(random) < 0.5 ? -1 : 1) * std::pow(10.0, exponent(random)));
  std::size_t cases = 0, positive = 0;
  for (double x : values)
    for (double y : values) {
      const bool expected = fast_turn_angle(y, x) > 0.0;
      ASSERT_EQ(turn_angle_is_positive(y, x), expected) << "y = " << y << ", x = " << x;
      ++cases, positive += expected;
    }
  // Both answers reached, the zero turns too (a shortcut that said "positive" everywhere would fail).
  EXPECT_FALSE(turn_angle_is_positive(0.0, 1.0));
  EXPECT_FALSE(turn_angle_is_positive(1e-300, 1e300));  // the ratio underflows: the turn is 0
  EXPECT_FALSE(turn_angle_is_positive(-0.0, 0.0));
  EXPECT_TRUE(turn_angle_is_positive(-1e-300, 1.0));  // just short of a full turn
  std::printf("%zu pairs, %zu positive\n", cases, positive);
}

}  // namespace
}  // namespace vac
