// The cell grid against a brute-force search: every pair within one cell size is found, for dense,
// sparse, duplicated and hugely spread points (where the cell count is capped).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "core/cell_grid.hpp"

namespace vac {
namespace {

void expect_all_near_pairs(const std::vector<Vec2>& points, double cell) {
  const CellGrid grid(points, cell);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::set<std::size_t> found;
    grid.for_each_near(points[i],
                       [&](std::size_t j) { EXPECT_TRUE(found.insert(j).second) << "visited twice: " << j; });
    for (std::size_t j = 0; j < points.size(); ++j) {
      const Vec2 d = points[j] - points[i];
      if (d.x * d.x + d.y * d.y <= cell * cell) {
        EXPECT_TRUE(found.count(j)) << i << " misses " << j;
      }
    }
  }
}

TEST(CellGrid, FindsEveryNeighbourWithinOneCellSize) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 100);
  std::vector<Vec2> points(600);
  for (Vec2& p : points) p = {u(rng), u(rng)};
  expect_all_near_pairs(points, 7.5);
  points.push_back(points[10]);  // a duplicate
  expect_all_near_pairs(points, 7.5);
}

TEST(CellGrid, AHugeSpreadCapsTheCellCountAndStillFindsEveryNeighbour) {
  std::vector<Vec2> points = {{0, 0}, {1, 0}, {1e12, 1e12}, {1e12 + 0.5, 1e12}, {-3e11, 7e11}};
  expect_all_near_pairs(points, 2.0);
}

TEST(CellGrid, VisitsItemsInIndexOrderWithinACell) {
  const std::vector<Vec2> points = {{0.1, 0.1}, {0.2, 0.2}, {0.3, 0.1}, {0.15, 0.25}};
  const CellGrid grid(points, 10);
  std::vector<std::size_t> order;
  grid.for_each_near({0, 0}, [&](std::size_t j) { order.push_back(j); });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace vac
