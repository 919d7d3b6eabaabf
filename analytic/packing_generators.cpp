#include "analytic/packing_generators.hpp"

#include <cmath>
#include <string>

#include "core/input_error.hpp"

namespace vac {
namespace {

void require_count(const char* name, std::size_t n) {
  if (n < 1) throw InputError(std::string(name) + " = 0: must be at least 1");
}

}  // namespace

Packing triangle_packing(double r) {
  require_positive_finite("R_p", r, "mm");
  return {{{0, 0}, r}, {{2 * r, 0}, r}, {{r, r * std::sqrt(3.0)}, r}};
}

Packing hexagon_packing(std::size_t rings, double r) {
  require_positive_finite("R_p", r, "mm");
  require_count("rings", rings);
  // Axial coordinates (q, s) of a hexagonal lattice with |q|, |s|, |q + s| <= rings.
  Packing p;
  const long n = static_cast<long>(rings);
  for (long s = -n; s <= n; ++s)
    for (long q = -n; q <= n; ++q) {
      if (std::labs(q + s) > n) continue;
      const double x = 2 * r * (static_cast<double>(q) + 0.5 * static_cast<double>(s));
      const double y = 2 * r * std::sqrt(3.0) / 2 * static_cast<double>(s);
      p.push_back({{x, y}, r});
    }
  return p;
}

Packing beam_packing(std::size_t rows, std::size_t columns, double r, RowOffset offset) {
  require_positive_finite("R_p", r, "mm");
  require_count("rows", rows);
  require_count("columns", columns);
  Packing p;
  for (std::size_t row = 0; row < rows; ++row) {
    const bool shifted = (row % 2 == 1) == (offset == RowOffset::shift_odd_rows);
    for (std::size_t col = 0; col < columns; ++col)
      p.push_back({{2 * r * static_cast<double>(col) + (shifted ? r : 0.0), std::sqrt(3.0) * r * static_cast<double>(row)}, r});
  }
  return p;
}

Packing square_packing(std::size_t rows, std::size_t columns, double r) {
  require_positive_finite("R_p", r, "mm");
  require_count("rows", rows);
  require_count("columns", columns);
  Packing p;
  for (std::size_t row = 0; row < rows; ++row)
    for (std::size_t col = 0; col < columns; ++col)
      p.push_back({{2 * r * static_cast<double>(col), 2 * r * static_cast<double>(row)}, r});
  return p;
}

}  // namespace vac
