#include "analytic/packing_generators.hpp"

#include <cmath>
#include <random>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/concat.hpp"
#include "core/input_error.hpp"

namespace vac {
namespace {

void require_count(const char* name, std::size_t n) {
  if (n < 1) throw InputError(std::string(name) + " = 0: must be at least 1");
}

// A radius so large that the lattice's coordinates overflow is refused, not returned as infinities.
Packing finite_or_refused(Packing p, double r) {
  for (const Disk& d : p)
    if (!std::isfinite(d.centre.x) || !std::isfinite(d.centre.y))
      throw InputError("R_p = " + format_number(r) + " mm: the packing's coordinates overflow a double");
  return p;
}

// Checked before anything is allocated: rows x columns cannot wrap, and the total is capped.
void require_grid(std::size_t rows, std::size_t columns) {
  require_count("rows", rows);
  require_count("columns", columns);
  if (rows > max_packing_particles / columns)
    throw InputError("rows x columns = " + std::to_string(rows) + " x " + std::to_string(columns) + " is more than " +
                     std::to_string(max_packing_particles) + " particles, the most a generator builds");
}

}  // namespace

Packing triangle_packing(double r) {
  require_positive_finite("R_p", r, "mm");
  return finite_or_refused({{{0, 0}, r}, {{2 * r, 0}, r}, {{r, r * std::sqrt(3.0)}, r}}, r);
}

Packing hexagon_packing(std::size_t rings, double r) {
  require_positive_finite("R_p", r, "mm");
  require_count("rings", rings);
  if (rings > max_hexagon_rings)
    throw InputError("rings = " + std::to_string(rings) + " is more than " + std::to_string(max_hexagon_rings) +
                     " (10 million particles, the most a generator builds)");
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
  return finite_or_refused(std::move(p), r);
}

Packing beam_packing(std::size_t rows, std::size_t columns, double r, RowOffset offset) {
  require_positive_finite("R_p", r, "mm");
  require_grid(rows, columns);
  Packing p;
  for (std::size_t row = 0; row < rows; ++row) {
    const bool shifted = (row % 2 == 1) == (offset == RowOffset::shift_odd_rows);
    for (std::size_t col = 0; col < columns; ++col)
      p.push_back(
          {{2 * r * static_cast<double>(col) + (shifted ? r : 0.0), std::sqrt(3.0) * r * static_cast<double>(row)}, r});
  }
  return finite_or_refused(std::move(p), r);
}

Packing square_packing(std::size_t rows, std::size_t columns, double r) {
  require_positive_finite("R_p", r, "mm");
  require_grid(rows, columns);
  Packing p;
  for (std::size_t row = 0; row < rows; ++row)
    for (std::size_t col = 0; col < columns; ++col)
      p.push_back({{2 * r * static_cast<double>(col), 2 * r * static_cast<double>(row)}, r});
  return finite_or_refused(std::move(p), r);
}

Packing grown_cluster(std::size_t count, double r_min, double r_max, std::uint64_t seed) {
  require_count("count", count);
  require_positive_finite("r_min", r_min, "mm");
  require_positive_finite("r_max", r_max, "mm");
  if (r_max < r_min)
    throw InputError("r_max = " + format_number(r_max) + " mm is below r_min = " + format_number(r_min) + " mm");
  if (count > max_packing_particles)
    throw InputError("count = " + std::to_string(count) + " is more than " + std::to_string(max_packing_particles) +
                     " particles");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double cell = 2.0 * r_max;
  auto key = [&](double x, double y) {
    return (static_cast<std::int64_t>(std::floor(x / cell)) << 32) ^
           (static_cast<std::int64_t>(std::floor(y / cell)) & 0xffffffff);
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  Packing disks{{{0, 0}, r_min + (r_max - r_min) * uniform(rng)}};
  cells[key(0, 0)].push_back(0);
  // Each try places a disk tangent to a random one at a random angle; most succeed (a grown cluster's
  // rim is open), so 1000 tries a disk on average is a bound no seed reaches (tested at 1e5 disks).
  const std::size_t max_tries = 1000 * count + 1000;
  for (std::size_t tries = 0; disks.size() < count; ++tries) {
    if (tries == max_tries)
      throw InputError("the grown cluster placed only " + std::to_string(disks.size()) + " of " +
                       std::to_string(count) + " disks in " + std::to_string(max_tries) + " tries");
    const Disk& parent =
        disks[static_cast<std::size_t>(uniform(rng) * static_cast<double>(disks.size())) % disks.size()];
    const double r = r_min + (r_max - r_min) * uniform(rng);
    const double theta = 2 * M_PI * uniform(rng);
    const Vec2 c = parent.centre + (parent.radius + r) * unit_at_angle(theta);
    bool free = true;
    for (int dy = -1; dy <= 1 && free; ++dy)
      for (int dx = -1; dx <= 1 && free; ++dx) {
        auto it = cells.find(key(c.x + dx * cell, c.y + dy * cell));
        if (it == cells.end()) continue;
        for (std::size_t j : it->second)
          if (norm(disks[j].centre - c) < disks[j].radius + r - 1e-9 * r) {
            free = false;
            break;
          }
      }
    if (!free) continue;
    cells[key(c.x, c.y)].push_back(disks.size());
    disks.push_back({c, r});
  }
  return disks;
}

}  // namespace vac

namespace vac {
namespace {
// A count from a signed option: negative values are named before the cast could wrap them.
std::size_t count_option(std::string_view prefix, const char* name, long long value) {
  if (value < 1) throw InputError(concat(prefix, name, " = ", std::to_string(value), ": must be at least 1"));
  return static_cast<std::size_t>(value);
}
}  // namespace

Packing generate_packing(const PackingRequest& q, std::string_view prefix) {
  if (q.kind == "triangle") return triangle_packing(q.radius_mm);
  if (q.kind == "hexagon") return hexagon_packing(count_option(prefix, "rings", q.rings), q.radius_mm);
  if (q.kind == "cluster") {
    if (q.seed < 0) throw InputError(concat(prefix, "seed = ", std::to_string(q.seed), ": must not be negative"));
    return grown_cluster(count_option(prefix, "count", q.count), q.r_min_mm, q.r_max_mm,
                         static_cast<std::uint64_t>(q.seed));
  }
  if (q.kind == "beam" || q.kind == "square") {
    const std::size_t rows = count_option(prefix, "rows", q.rows);
    const std::size_t columns = count_option(prefix, "cols", q.columns);
    if (q.kind == "beam")
      return beam_packing(rows, columns, q.radius_mm,
                          q.shift_even_rows ? RowOffset::shift_even_rows : RowOffset::shift_odd_rows);
    if (!q.allow_square)
      throw InputError(
          concat("square packing: it is not triangulated, so the truss solve cannot give its forces; it is "
                 "built only when asked for explicitly with ",
                 prefix, prefix == "--" ? "allow-square" : "allow_square"));
    return square_packing(rows, columns, q.radius_mm);
  }
  throw InputError(concat("packing kind '", q.kind, "': use triangle, hexagon, beam, cluster or square"));
}

}  // namespace vac
