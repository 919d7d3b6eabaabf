#pragma once
// A uniform cell grid over points, stored as a counting sort (cell -> contiguous items). Built in
// O(N); neighbours within one cell size are in the 3 x 3 block around a point's cell.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/input_error.hpp"
#include "core/vec2.hpp"

namespace vac {

class CellGrid {
public:
  // `positions` of the items; `cell_size` > 0 (mm). Items keep their index order within a cell, so
  // every traversal is deterministic.
  CellGrid() = default;
  CellGrid(const std::vector<Vec2>& positions, double cell_size) { rebuild(positions, cell_size); }

  // Rebuilds in place, reusing the buffers (the DEM rebuilds every step).
  void rebuild(const std::vector<Vec2>& positions, double cell_size) {
    cell_ = cell_size;
    items_.clear();
    if (positions.empty()) return;
    Vec2 lo = positions[0], hi = positions[0];
    for (const Vec2& p : positions) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw InputError("a position (" + format_number(p.x) + ", " + format_number(p.y) + ") mm is not finite");
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    if (!std::isfinite(hi.x - lo.x) || !std::isfinite(hi.y - lo.y) || !(cell_size > 0) || !std::isfinite(cell_size))
      throw InputError("the positions span more than a double can hold, or the cell size " + format_number(cell_size) +
                       " mm is not positive and finite");
    origin_ = lo;
    // Cap the cell count near the item count: for a huge spread, fewer cells than that only means more
    // items per cell, never a wrong neighbour set.
    const double max_cells = 4.0 * static_cast<double>(positions.size()) + 16.0;
    // Bound: the span is finite (checked above) and each turn doubles the cell, so at most the ~2100
    // binary exponents of a double pass before one cell covers it all.
    while ((std::floor((hi.x - lo.x) / cell_) + 1) * (std::floor((hi.y - lo.y) / cell_) + 1) > max_cells) cell_ *= 2;
    nx_ = static_cast<long>(std::floor((hi.x - lo.x) / cell_)) + 1;
    ny_ = static_cast<long>(std::floor((hi.y - lo.y) / cell_)) + 1;
    start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
    cell_of_.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      cell_of_[i] = index(cx(positions[i].x), cy(positions[i].y));
      ++start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(positions.size());
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < positions.size(); ++i) items_[fill_[cell_of_[i]]++] = i;
  }

  double cell_size() const { return cell_; }

  // Calls f(j) for every item in the 3 x 3 block of cells around p, cell by cell along each row. A row's
  // cells are consecutive in the counting sort, so each row is one run of items.
  template <class F>
  void for_each_near(Vec2 p, F&& f) const {
    if (items_.empty()) return;
    const long x0 = cx(p.x), y0 = cy(p.y);
    const long x_first = std::max(0L, x0 - 1), x_last = std::min(nx_ - 1, x0 + 1);
    for (long y = std::max(0L, y0 - 1); y <= std::min(ny_ - 1, y0 + 1); ++y) {
      const std::size_t end = start_[index(x_last, y) + 1];
      for (std::size_t k = start_[index(x_first, y)]; k < end; ++k) f(items_[k]);
    }
  }

  // Calls f(j) for every item in the cells at Chebyshev distance `ring` from p's cell (ring 1 and the
  // cell itself are for_each_near's block).
  template <class F>
  void for_each_on_ring(Vec2 p, long ring, F&& f) const {
    if (items_.empty()) return;
    const long x0 = cx(p.x), y0 = cy(p.y);
    for (long y = std::max(0L, y0 - ring); y <= std::min(ny_ - 1, y0 + ring); ++y)
      for (long x = std::max(0L, x0 - ring); x <= std::min(nx_ - 1, x0 + ring); ++x) {
        if (std::max(std::labs(x - x0), std::labs(y - y0)) != ring) continue;
        const std::size_t c = index(x, y);
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) f(items_[k]);
      }
  }

  // How far p is from every item outside the block of cells within Chebyshev distance `ring` of its
  // cell (ring 1: what for_each_near(p) does not visit): the distance to the block's edge, on the sides
  // where the grid has cells beyond it (INFINITY on the others). Shortened by 1e-9 of a cell for the
  // rounding of the cell indices.
  double unvisited_clearance(Vec2 p, long ring = 1) const {
    const long x0 = cx(p.x), y0 = cy(p.y);
    double clearance = INFINITY;
    if (x0 - ring > 0) clearance = std::min(clearance, p.x - (origin_.x + static_cast<double>(x0 - ring) * cell_));
    if (x0 + ring + 1 < nx_)
      clearance = std::min(clearance, origin_.x + static_cast<double>(x0 + ring + 1) * cell_ - p.x);
    if (y0 - ring > 0) clearance = std::min(clearance, p.y - (origin_.y + static_cast<double>(y0 - ring) * cell_));
    if (y0 + ring + 1 < ny_)
      clearance = std::min(clearance, origin_.y + static_cast<double>(y0 + ring + 1) * cell_ - p.y);
    return clearance - 1e-9 * cell_;
  }

private:
  // Clamped in floating point, then truncated: the same cell as floor-then-clamp (below 0 both give 0),
  // without a call to floor (no rounding instruction in the x86-64 baseline), and no cast of a value out
  // of a long's range.
  static long clamped_cell(double t, long n) {
    return static_cast<long>(std::clamp(t, 0.0, static_cast<double>(n - 1)));
  }
  long cx(double x) const { return clamped_cell((x - origin_.x) / cell_, nx_); }
  long cy(double y) const { return clamped_cell((y - origin_.y) / cell_, ny_); }
  std::size_t index(long x, long y) const { return static_cast<std::size_t>(y * nx_ + x); }

  double cell_ = 1;
  Vec2 origin_;
  long nx_ = 1, ny_ = 1;
  std::vector<std::size_t> start_, items_, cell_of_, fill_;
};

}  // namespace vac
