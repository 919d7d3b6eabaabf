#pragma once
// The 3D counterpart of core/cell_grid.hpp: a uniform grid of cubic cells over points, stored as a
// counting sort (cell -> contiguous items), built in O(N); neighbours within one cell size lie in the
// 3 x 3 x 3 block around a point's cell. Items keep their index order within a cell, so every
// traversal is deterministic.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "core/vec3.hpp"

namespace vac {

class CellGrid3 {
public:
  CellGrid3() = default;
  CellGrid3(const std::vector<Vec3>& positions, double cell_size) { rebuild(positions, cell_size); }

  void rebuild(const std::vector<Vec3>& positions, double cell_size) {
    cell_ = cell_size;
    items_.clear();
    if (positions.empty()) return;
    Vec3 lo = positions[0], hi = positions[0];
    for (const Vec3& p : positions) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError("a position (" + format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.z) +
                         ") mm is not finite");
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    if (!std::isfinite(hi.x - lo.x) || !std::isfinite(hi.y - lo.y) || !std::isfinite(hi.z - lo.z) || !(cell_size > 0) ||
        !std::isfinite(cell_size))
      throw InputError("the positions span more than a double can hold, or the cell size " + format_number(cell_size) +
                       " mm is not positive and finite");
    origin_ = lo;
    // Cells capped near the item count, as in 2D: a coarser grid means more items a cell, never a
    // wrong neighbour set. Bound: each turn doubles the cell, so at most ~2100 turns (a double's
    // binary exponents) before one cell covers the finite span.
    const double max_cells = 4.0 * static_cast<double>(positions.size()) + 64.0;
    const auto cells_along = [&](double span) { return std::floor(span / cell_) + 1; };
    while (cells_along(hi.x - lo.x) * cells_along(hi.y - lo.y) * cells_along(hi.z - lo.z) > max_cells) cell_ *= 2;
    nx_ = static_cast<long>(cells_along(hi.x - lo.x));
    ny_ = static_cast<long>(cells_along(hi.y - lo.y));
    nz_ = static_cast<long>(cells_along(hi.z - lo.z));
    start_.assign(static_cast<std::size_t>(nx_ * ny_ * nz_) + 1, 0);
    cell_of_.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const Vec3 p = positions[i];
      cell_of_[i] = index(clamped_cell((p.x - origin_.x) / cell_, nx_), clamped_cell((p.y - origin_.y) / cell_, ny_),
                          clamped_cell((p.z - origin_.z) / cell_, nz_));
      ++start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(positions.size());
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < positions.size(); ++i) items_[fill_[cell_of_[i]]++] = i;
  }

  double cell_size() const { return cell_; }

  // Calls f(j) for every item in the 3 x 3 x 3 block of cells around p; each of the block's nine rows
  // along x is one run of the counting sort.
  template <class F>
  void for_each_near(Vec3 p, F&& f) const {
    if (items_.empty()) return;
    const long x0 = clamped_cell((p.x - origin_.x) / cell_, nx_), y0 = clamped_cell((p.y - origin_.y) / cell_, ny_),
               z0 = clamped_cell((p.z - origin_.z) / cell_, nz_);
    const long x_first = std::max(0L, x0 - 1), x_last = std::min(nx_ - 1, x0 + 1);
    for (long z = std::max(0L, z0 - 1); z <= std::min(nz_ - 1, z0 + 1); ++z)
      for (long y = std::max(0L, y0 - 1); y <= std::min(ny_ - 1, y0 + 1); ++y) {
        const std::size_t end = start_[index(x_last, y, z) + 1];
        for (std::size_t k = start_[index(x_first, y, z)]; k < end; ++k) f(items_[k]);
      }
  }

private:
  // As in 2D: clamped in floating point, then truncated (no cast of a value beyond a long's range).
  static long clamped_cell(double t, long n) {
    return static_cast<long>(std::clamp(t, 0.0, static_cast<double>(n - 1)));
  }
  std::size_t index(long x, long y, long z) const { return static_cast<std::size_t>((z * ny_ + y) * nx_ + x); }

  double cell_ = 1;
  Vec3 origin_;
  long nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::size_t> start_, items_, cell_of_, fill_;
};

}  // namespace vac
