// Close-packed blocks of equal spheres (analytic/sphere_packings.hpp): touching at exactly 2r, twelve
// neighbours inside, the stacking's period, the beam block inside its box, and the bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "analytic/sphere_packings.hpp"
#include "core/input_error.hpp"
#include "tests/support/input_error_of.hpp"

namespace vac {
namespace {

// Neighbours at 2r to 1e-12 (the coordinates' rounding is 1e-16 of them), and the smallest distance.
std::vector<int> touching_counts(const std::vector<Sphere>& s, double r, double& closest) {
  std::vector<int> count(s.size(), 0);
  closest = INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double d = norm(s[j].centre - s[i].centre);
      closest = std::min(closest, d);
      if (std::fabs(d - 2 * r) <= 1e-12 * 2 * r) ++count[i], ++count[j];
    }
  return count;
}

TEST(ClosePackedBlock, SpheresTouchAtTwoRadiiAndTheInteriorHasTwelveNeighbours) {
  for (Stacking st : {Stacking::fcc, Stacking::hcp}) {
    const double r = 2.5;
    const auto s = close_packed_block(6, 7, 6, r, st);
    ASSERT_EQ(s.size(), 6u * 7u * 6u);
    double closest;
    const std::vector<int> count = touching_counts(s, r, closest);
    EXPECT_NEAR(closest, 2 * r, 1e-12 * 2 * r) << "no two spheres overlap";
    EXPECT_EQ(*std::max_element(count.begin(), count.end()), 12);
    EXPECT_GE(std::count(count.begin(), count.end(), 12), 20) << "the block's interior";
  }
}

// FCC repeats every third layer (ABC), HCP every second (AB): sphere (j, i) of layer k and of layer k + 3
// (FCC) or k + 2 (HCP) share x and y; FCC's k and k + 2 do not.
TEST(ClosePackedBlock, TheStackingsRepeatEveryThirdAndEverySecondLayer) {
  const std::size_t rows = 3, columns = 4, per_layer = rows * columns;
  const auto fcc = close_packed_block(rows, columns, 4, 1.0, Stacking::fcc);
  const auto hcp = close_packed_block(rows, columns, 4, 1.0, Stacking::hcp);
  auto same_column = [&](const std::vector<Sphere>& s, std::size_t k, std::size_t l) {
    return std::fabs(s[k * per_layer].centre.x - s[l * per_layer].centre.x) < 1e-12 &&
           std::fabs(s[k * per_layer].centre.y - s[l * per_layer].centre.y) < 1e-12;
  };
  EXPECT_TRUE(same_column(fcc, 0, 3));
  EXPECT_FALSE(same_column(fcc, 0, 2));
  EXPECT_TRUE(same_column(hcp, 0, 2));
  EXPECT_FALSE(same_column(hcp, 0, 1));
}

// The beam block lies inside its box, and one more sphere's pitch along any side would leave it.
TEST(BeamBlock, FillsItsBoxAndStaysInside) {
  const double L = 100, W = 30, H = 20, r = 2.5;
  for (Stacking st : {Stacking::fcc, Stacking::hcp}) {
    const auto s = beam_block(L, W, H, r, st);
    Vec3 hi{0, 0, 0};
    for (const Sphere& b : s) {
      EXPECT_GE(b.centre.x - r, -1e-12);
      EXPECT_GE(b.centre.y - r, -1e-12);
      EXPECT_GE(b.centre.z - r, -1e-12);
      hi = {std::max(hi.x, b.centre.x + r), std::max(hi.y, b.centre.y + r), std::max(hi.z, b.centre.z + r)};
    }
    EXPECT_LE(hi.x, L + 1e-12);
    EXPECT_LE(hi.y, W + 1e-12);
    EXPECT_LE(hi.z, H + 1e-12);
    EXPECT_GT(hi.x, L - 2 * r) << "a column more would fit";
    EXPECT_GT(hi.y, W - std::sqrt(3.0) * r) << "a row more would fit";
    EXPECT_GT(hi.z, H - 2 * r * std::sqrt(2.0 / 3.0)) << "a layer more would fit";
  }
}

using test::input_error_of;

TEST(ClosePackedBlock, CountsBeyondTheBoundAndBadSizesAreRefusedByName) {
  EXPECT_NE(input_error_of([] {
              close_packed_block(10000000, 10000000, 10000000, 1.0, Stacking::fcc);
            }).find("rows x columns x layers = 10000000 x 10000000 x 10000000 is more than 10000000"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { close_packed_block(1000, 1000, 11, 1.0, Stacking::hcp); }).find("is more than"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { close_packed_block(0, 2, 2, 1.0, Stacking::fcc); }).find("at least one row"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { close_packed_block(2, 2, 2, -1.0, Stacking::fcc); }).find("radius"), std::string::npos);
  EXPECT_NE(input_error_of([] { close_packed_block(2, 2, 2, NAN, Stacking::fcc); }).find("radius"), std::string::npos);
  EXPECT_NE(input_error_of([] { beam_block(100, 3, 20, 2.5); }).find("width 3 mm holds no sphere"), std::string::npos);
  EXPECT_NE(input_error_of([] { beam_block(1e300, 10, 10, 2.5); }).find("length"), std::string::npos);
}

// Random sequential addition: no two spheres overlap, all lie inside the box, the volume reaches the
// stated fraction within one sphere's (the last one placed), the same seed gives the same spheres, and
// what placement cannot reach is refused by name.
TEST(RandomSpherePacking, NoOverlapInsideTheBoxAtTheStatedFractionFromItsSeed) {
  const double L = 60, W = 40, H = 30, r_min = 1.5, r_max = 2.5, phi = 0.25;
  const auto s = random_sphere_packing(L, W, H, r_min, r_max, phi, 42);
  double volume = 0, smallest_gap = INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Sphere& a = s[i];
    EXPECT_GE(a.radius, r_min);
    EXPECT_LE(a.radius, r_max);
    EXPECT_GE(a.centre.x - a.radius, 0.0);
    EXPECT_LE(a.centre.x + a.radius, L);
    EXPECT_GE(a.centre.y - a.radius, 0.0);
    EXPECT_LE(a.centre.y + a.radius, W);
    EXPECT_GE(a.centre.z - a.radius, 0.0);
    EXPECT_LE(a.centre.z + a.radius, H);
    volume += 4.0 / 3.0 * 3.14159265358979323846 * a.radius * a.radius * a.radius;
    for (std::size_t j = i + 1; j < s.size(); ++j)
      smallest_gap = std::min(smallest_gap, norm(s[j].centre - a.centre) - a.radius - s[j].radius);
  }
  EXPECT_GE(smallest_gap, 0.0) << "two spheres overlap";
  const double box = L * W * H, last = 4.0 / 3.0 * 3.14159265358979323846 * std::pow(s.back().radius, 3);
  EXPECT_GE(volume, phi * box);
  EXPECT_LT(volume - last, phi * box) << "one sphere more than needed";
  const auto again = random_sphere_packing(L, W, H, r_min, r_max, phi, 42);
  ASSERT_EQ(again.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(again[i].centre.x, s[i].centre.x);
  const auto other = random_sphere_packing(L, W, H, r_min, r_max, phi, 43);
  EXPECT_NE(other.front().centre.x, s.front().centre.x);
}

TEST(RandomSpherePacking, WhatPlacementCannotReachIsRefusedByName) {
  EXPECT_NE(input_error_of([] {
              random_sphere_packing(50, 50, 50, 1, 2, 0.5, 1);
            }).find("solid_fraction 0.5 is not in (0, 0.3]"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { random_sphere_packing(50, 50, -1, 1, 2, 0.2, 1); }).find("height"), std::string::npos);
  EXPECT_NE(input_error_of([] { random_sphere_packing(50, 50, 50, 2, 1, 0.2, 1); }).find("r_min <= r_max"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { random_sphere_packing(3, 50, 50, 1, 2, 0.2, 1); }).find("narrower than a sphere"),
            std::string::npos);
  EXPECT_NE(
      input_error_of([] { random_sphere_packing(1e6, 1e6, 1e6, 1, 1, 0.3, 1); }).find("more than 10000000 spheres"),
      std::string::npos);
  // A box whose fraction needs two spheres of r = 2 mm where centres can lie only 3.9 mm apart: the bound
  // on tries ends the search.
  EXPECT_NE(input_error_of([] {
              random_sphere_packing(7.9, 4.2, 4.2, 2, 2, 0.3, 1);
            }).find("found no room for a sphere in 10000 tries"),
            std::string::npos);
}

}  // namespace
}  // namespace vac
