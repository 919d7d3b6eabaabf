// fast_sin_of_half_angle against glibc's sin (within 1 ulp of the true value): over [-pi/2, pi/2], at the
// joint pi/4 and the ends, and beyond pi/2 where it hands over to std::sin.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analytic/fast_sin.hpp"
#include "tests/support/ulps.hpp"

namespace vac {
namespace {

using testing::ulps_apart;

TEST(FastSin, WithinOneUlpOfLibmOverTheHalfAngleRange) {
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> angle(-0.5 * std::numbers::pi, 0.5 * std::numbers::pi), decade(-300, 0);
  double worst = 0;
  for (int k = 0; k < 1000000; ++k) {
    const double x = angle(random);
    worst = std::max(worst, ulps_apart(fast_sin_of_half_angle(x), std::sin(x)));
    const double tiny = std::pow(10.0, decade(random)) * (k % 2 ? -1 : 1);
    worst = std::max(worst, ulps_apart(fast_sin_of_half_angle(tiny), std::sin(tiny)));
  }
  EXPECT_LE(worst, 1.0);
}

TEST(FastSin, TheJointTheEndsAndBeyond) {
  for (double t : {std::numbers::pi / 4, std::numbers::pi / 2, 0x1p-27, 1e-300, 2.0, 3.0, 1e5})
    for (double s : {std::nextafter(t, 0.0), t, std::nextafter(t, INFINITY)}) {
      EXPECT_LE(ulps_apart(fast_sin_of_half_angle(s), std::sin(s)), 1.0) << s;
      EXPECT_LE(ulps_apart(fast_sin_of_half_angle(-s), std::sin(-s)), 1.0) << -s;
    }
  EXPECT_EQ(fast_sin_of_half_angle(0.0), 0.0);
  EXPECT_TRUE(std::signbit(fast_sin_of_half_angle(-0.0)));
  EXPECT_TRUE(std::isnan(fast_sin_of_half_angle(NAN)));
}

}  // namespace
}  // namespace vac
