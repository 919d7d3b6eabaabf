// The tick and axis routines terminate on any range, and their ticks are what an axis needs: distinct,
// covering the range, no more than the stated bound, with labels that tell neighbours apart.
#include "io/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace vac::io {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
const double nan_value = std::nan("");

struct Range {
  double lo, hi;
};

// Equal ends, a span of one ulp, subnormal, huge, infinite and NaN ends, reversed ends.
std::vector<Range> extreme_ranges() {
  std::vector<Range> r = {{0, 0},
                          {1, 1},
                          {-1, -1},
                          {11.547005383792516, 11.547005383792516},
                          {1, std::nextafter(1.0, 2.0)},
                          {1e300, std::nextafter(1e300, inf)},
                          {-std::nextafter(0.0, 1.0), std::nextafter(0.0, 1.0)},
                          {DBL_TRUE_MIN, DBL_TRUE_MIN},
                          {0, DBL_TRUE_MIN},
                          {DBL_MIN, 2 * DBL_MIN},
                          {-DBL_MAX, DBL_MAX},
                          {DBL_MAX, DBL_MAX},
                          {0, DBL_MAX},
                          {-inf, inf},
                          {0, inf},
                          {-inf, 0},
                          {nan_value, 1},
                          {1, nan_value},
                          {nan_value, nan_value},
                          {5, -5},
                          {1e-310, 1e308},
                          {-3.2e-7, 4.1e-7},
                          {123456789.0, 123456789.5},
                          {0.1, 0.3}};
  return r;
}

TEST(SvgPlot, NiceTicksTerminateWithDistinctCoveringTicksOnAnyRange) {
  const auto start = std::chrono::steady_clock::now();
  for (const Range& r : extreme_ranges())
    for (int count : {-3, 0, 1, 4, 5, 1000}) {
      const std::vector<double> t = nice_ticks(r.lo, r.hi, count);
      const int bounded_count = std::clamp(count, 1, max_tick_count);
      std::ostringstream name;
      name << '[' << r.lo << ", " << r.hi << "] count " << count;
      const std::string what = name.str();
      ASSERT_GE(t.size(), 2u) << what;
      EXPECT_LE(t.size(), static_cast<std::size_t>(bounded_count) + 3) << what;
      for (std::size_t k = 0; k < t.size(); ++k) {
        EXPECT_TRUE(std::isfinite(t[k])) << what;
        if (k > 0) {
          EXPECT_LT(t[k - 1], t[k]) << what << " tick " << k;
        }
      }
      // Finite ends are covered: the first tick at or below the smaller, the last at or above the larger.
      if (std::isfinite(r.lo) && std::isfinite(r.hi)) {
        EXPECT_LE(t.front(), std::min(r.lo, r.hi)) << what;
        EXPECT_GE(t.back(), std::max(r.lo, r.hi)) << what;
      }
      // Labels on the axis's step tell every pair of neighbours apart.
      std::set<std::string> labels;
      for (double v : t) labels.insert(tick_label(v, t[1] - t[0]));
      EXPECT_EQ(labels.size(), t.size()) << what;
    }
  // A generous bound (the whole sweep takes well under a millisecond): the old loop ran for minutes.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(SvgPlot, NiceTicksOfOrdinaryRangesAreOneTwoFiveSteps) {
  EXPECT_EQ(nice_ticks(0, 1, 5), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  EXPECT_EQ(nice_ticks(0, 100, 4), (std::vector<double>{0, 50, 100}));
  EXPECT_EQ(nice_ticks(-7, 12, 5), (std::vector<double>{-10, -5, 0, 5, 10, 15}));
  // Equal values widen to min_relative_span of their magnitude: 1e-9 of 11.5 -> a step of 2e-9 or so.
  const std::vector<double> t = nice_ticks(11.5, 11.5, 4);
  EXPECT_LE(t.back() - t.front(), 10 * min_relative_span * 11.5);
  EXPECT_GE(t.back() - t.front(), min_relative_span * 11.5);
}

TEST(SvgPlot, LogTicksTerminateAndCoverOnAnyRange) {
  for (const Range& r : extreme_ranges()) {
    const std::vector<double> t = log_ticks(r.lo, r.hi);
    std::ostringstream name;
    name << '[' << r.lo << ", " << r.hi << ']';
    const std::string what = name.str();
    ASSERT_GE(t.size(), 1u) << what;
    EXPECT_LE(t.size(), 12u) << what;  // decades thinned to about ten, or 1-2-5 within two decades
    for (std::size_t k = 0; k < t.size(); ++k) {
      EXPECT_TRUE(std::isfinite(t[k]) && t[k] > 0) << what;
      if (k > 0) {
        EXPECT_LT(t[k - 1], t[k]) << what;
      }
    }
  }
  EXPECT_EQ(log_ticks(1, 1000), (std::vector<double>{1, 10, 100, 1000}));
  EXPECT_EQ(log_ticks(2, 9), (std::vector<double>{2, 5, 10}));
  // 600 decades: every 60th.
  const std::vector<double> wide = log_ticks(1e-300, 1e300);
  EXPECT_LE(wide.size(), 12u);
  EXPECT_LE(wide.front(), 1e-300);
  EXPECT_GE(wide.back(), 1e300);
}

TEST(SvgPlot, TickLabelsShowTheStepsDigits) {
  EXPECT_EQ(tick_label(0.05, 0.01), "0.05");
  EXPECT_EQ(tick_label(1500, 500), "1500");
  EXPECT_EQ(tick_label(1.8e8, 1e7), "1.8e8");
  EXPECT_EQ(tick_label(2.5e-7, 5e-8), "2.5e-7");
  EXPECT_EQ(tick_label(11.547, 0.001), "11.547");
  EXPECT_EQ(tick_label(1e-320, 1e-321), "1.0e-320");
  EXPECT_EQ(tick_label(DBL_MAX, DBL_MAX), "2e308");
  EXPECT_EQ(tick_label(0.0, 1.0), "0");
  EXPECT_EQ(tick_label(inf, 1.0), "inf");
}

// Every chart renders whole for data of any range, including non-finite points (named, not drawn).
TEST(SvgPlot, ChartsOfExtremeDataRenderWhole) {
  for (const Range& r : extreme_ranges())
    for (bool log : {false, true}) {
      PlotFigure f("extreme", "extreme", "x (mm)", "y (N/mm)", log, log, {PlotSeries("s", {r.lo, r.hi}, {r.hi, r.lo})});
      std::ostringstream out;
      render_svg_plot(f, out);
      const std::string svg = out.str();
      EXPECT_NE(svg.find("</svg>"), std::string::npos);
      EXPECT_EQ(svg.find("nan"), std::string::npos) << r.lo << " " << r.hi << " log " << log;
      EXPECT_EQ(svg.find("inf\""), std::string::npos) << r.lo << " " << r.hi << " log " << log;
    }
}

}  // namespace
}  // namespace vac::io
