// The four-wide gap ends (skin/gap_turns.cpp) against the scalar evaluation they stand for:
// the gap's direction v / |v| and skin_contact_turns, bit for bit, lane by lane; and a group refused
// (nothing written) wherever one lane needs the scalar path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "analytic/edge_particle.hpp"
#include "skin/gap_turns.hpp"

namespace vac {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Five disks in a row of gaps (x, y, r of disks 0..4) and the four gaps' skin radii.
struct Group {
  double x[5], y[5], r[5], rs[4];
};

// The scalar evaluation of gap q, as skin/evaluate.cpp's gap_ends does it.
detail::GapTurns scalar_gap(const Group& g, int q) {
  const Vec2 v{g.x[q + 1] - g.x[q], g.y[q + 1] - g.y[q]};
  const double d = norm(v);
  const GapContactTurns t = skin_contact_turns(g.r[q], g.r[q + 1], d, g.rs[q]);
  return {{v.x / d, v.y / d}, t.turn_at_i, t.turn_at_j};
}

void expect_lanes_equal_scalar(const Group& g, const char* what) {
  detail::GapTurns four[4];
  ASSERT_TRUE(detail::four_gap_turns(g.x, g.y, g.r, g.rs, four)) << what;
  for (int q = 0; q < 4; ++q) {
    const detail::GapTurns s = scalar_gap(g, q);
    const double got[6] = {four[q].along.x,     four[q].along.y,   four[q].turn_from.x,
                           four[q].turn_from.y, four[q].turn_to.x, four[q].turn_to.y};
    const double want[6] = {s.along.x, s.along.y, s.turn_from.x, s.turn_from.y, s.turn_to.x, s.turn_to.y};
    for (int c = 0; c < 6; ++c)
      ASSERT_TRUE(same_bits(got[c], want[c]))
          << what << ": lane " << q << " component " << c << ": " << got[c] << " against " << want[c];
  }
}

// Random gaps over the range an evaluation meets: radii over 12 decades of ratio, gaps from touching to
// nearly 2 R_s wide, skin radii from 1e-6 to 1e6 of the radii, so that both ends run acute and obtuse
// (opposite > adjacent), near a right angle, and at either end of each formula's range.
TEST(FourGapTurns, EveryLaneIsTheScalarEvaluationBitForBit) {
  if (!detail::four_gap_turns_available()) GTEST_SKIP() << "this processor has no AVX2: only the scalar gaps run here";
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t groups = 0, obtuse = 0, acute = 0;
  for (int n = 0; n < 20000; ++n) {
    Group g;
    g.x[0] = unit(random) * 100 - 50, g.y[0] = unit(random) * 100 - 50, g.r[0] = std::pow(10.0, 6 * unit(random) - 3);
    for (int k = 1; k < 5; ++k) {
      g.r[k] = g.r[0] * std::pow(10.0, 12 * unit(random) - 6) * (unit(random) < 0.3 ? 0.0 : 1.0);
      if (g.r[k] == 0.0) g.r[k] = g.r[k - 1];  // equal radii, a DEM's most common case
      const double rs = std::max(g.r[k - 1], g.r[k]) * std::pow(10.0, 12 * unit(random) - 6);
      g.rs[k - 1] = rs;
      // A gap from touching (with a little overlap) to 99.9 % of the widest a skin arc spans.
      const double gap =
          unit(random) < 0.2 ? -1e-3 * std::min(g.r[k - 1], g.r[k]) * unit(random) : 2.0 * rs * 0.999 * unit(random);
      const double d = g.r[k - 1] + g.r[k] + gap, angle = 6.283185307179586 * unit(random);
      g.x[k] = g.x[k - 1] + d * std::cos(angle), g.y[k] = g.y[k - 1] + d * std::sin(angle);
    }
    detail::GapTurns four[4];
    if (!detail::four_gap_turns(g.x, g.y, g.r, g.rs, four)) continue;  // a lane out of range: covered below
    expect_lanes_equal_scalar(g, "random group");
    if (testing::Test::HasFatalFailure()) return;
    ++groups;
    for (int q = 0; q < 4; ++q) (four[q].turn_from.x < 0 ? obtuse : acute) += 1;
  }
  EXPECT_GT(groups, 15000u);  // coverage, not a tolerance: most groups run four-wide
  EXPECT_GT(obtuse, 1000u);
  EXPECT_GT(acute, 1000u);
  std::printf("%zu groups four-wide; %zu obtuse and %zu acute ends\n", groups, obtuse, acute);
}

// A group with one lane that only the scalar path takes is refused and leaves `out` alone, in each lane:
// a gap wider than 2 R_s (the scalar path throws, naming it), one disk inside the other, a product of
// factors below 2^-1000 or beyond 2^1000 (the scalar path takes the roots apart), and a NaN centre.
TEST(FourGapTurns, AGroupWithALaneForTheScalarPathIsRefusedWholeInEveryLane) {
  if (!detail::four_gap_turns_available()) GTEST_SKIP() << "this processor has no AVX2: only the scalar gaps run here";
  Group plain;
  for (int k = 0; k < 5; ++k) plain.x[k] = 2.0 * k, plain.y[k] = 0.01 * k * k, plain.r[k] = 1.0;
  for (double& rs : plain.rs) rs = 0.5;
  expect_lanes_equal_scalar(plain, "plain row");
  // A row of 1e-125 mm (below 2^-400, which the scalar path scales by a power of two): its products stay
  // above 2^-1000, so the lanes take it unscaled, and the scaling changes no bit.
  Group small = plain;
  for (int k = 0; k < 5; ++k) small.x[k] *= 1e-125, small.y[k] *= 1e-125, small.r[k] *= 1e-125;
  for (double& rs : small.rs) rs *= 1e-125;
  expect_lanes_equal_scalar(small, "a row of 1e-125 mm");
  struct Breaker {
    const char* name;
    void (*apply)(Group&, int);
  };
  const Breaker breakers[] = {
      {"gap wider than 2 R_s", [](Group& g, int q) { g.rs[q] = 1e-6; }},
      {"one disk inside the other", [](Group& g, int q) { g.r[q + 1] = 10.0; }},
      // Touching disks in a straight row, so that 2 R_s + R_i + R_j - d is 2 R_s exactly: 4e-302 < 2^-1000.
      {"a product below 2^-1000",
       [](Group& g, int q) {
         for (double& y : g.y) y = 0.0;
         g.rs[q] = 1e-302;
       }},
      {"a product beyond 2^1000", [](Group& g, int q) { g.rs[q] = 1e301; }},
      {"a NaN centre", [](Group& g, int q) { g.x[q] = NAN; }},
  };
  for (const Breaker& b : breakers)
    for (int q = 0; q < 4; ++q) {
      Group g = plain;
      b.apply(g, q);
      detail::GapTurns four[4];
      for (detail::GapTurns& t : four) t = {{7, 7}, {7, 7}, {7, 7}};
      EXPECT_FALSE(detail::four_gap_turns(g.x, g.y, g.r, g.rs, four)) << b.name << " in lane " << q;
      for (const detail::GapTurns& t : four) EXPECT_EQ(t.along.x, 7.0) << b.name << " in lane " << q << ": written";
    }
}

}  // namespace
}  // namespace vac
