#include "analytic/sphere_packings.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "analytic/packing_generators.hpp"
#include "core/input_error.hpp"
#include "core/number_format.hpp"

namespace vac {

std::vector<Sphere> close_packed_block(std::size_t rows, std::size_t columns, std::size_t layers, double radius,
                                       Stacking stacking) {
  if (rows == 0 || columns == 0 || layers == 0)
    throw InputError("a close-packed block needs at least one row, column and layer (rows " + std::to_string(rows) +
                     ", columns " + std::to_string(columns) + ", layers " + std::to_string(layers) + ")");
  if (!std::isfinite(radius) || !(radius > 0))
    throw InputError("the sphere radius must be positive and finite, not " + format_number(radius) + " mm");
  // The product, without overflow: each factor is checked against the bound over the others.
  if (columns > max_packing_particles / rows || rows * columns > max_packing_particles / layers)
    throw InputError("rows x columns x layers = " + std::to_string(rows) + " x " + std::to_string(columns) + " x " +
                     std::to_string(layers) + " is more than " + std::to_string(max_packing_particles) + " spheres");
  const double row_spacing = std::sqrt(3.0) * radius, layer_spacing = 2.0 * radius * std::sqrt(2.0 / 3.0);
  const std::size_t cycle = stacking == Stacking::fcc ? 3 : 2;
  std::vector<Sphere> spheres;
  spheres.reserve(rows * columns * layers);
  for (std::size_t k = 0; k < layers; ++k) {
    // Layer k sits in the hollows of layer k - 1: shifted by (r, r / sqrt 3) from it.
    const double shift = static_cast<double>(k % cycle);
    const double sx = shift * radius, sy = shift * radius / std::sqrt(3.0);
    for (std::size_t j = 0; j < rows; ++j)
      for (std::size_t i = 0; i < columns; ++i) {
        const double x = radius + 2.0 * radius * static_cast<double>(i) + (j % 2 ? radius : 0.0) + sx;
        spheres.push_back(
            {{x, radius + row_spacing * static_cast<double>(j) + sy, radius + layer_spacing * static_cast<double>(k)},
             radius});
      }
  }
  return spheres;
}

std::vector<Sphere> beam_block(double length_mm, double width_mm, double height_mm, double radius, Stacking stacking) {
  if (!std::isfinite(radius) || !(radius > 0))
    throw InputError("the sphere radius must be positive and finite, not " + format_number(radius) + " mm");
  // How many fit along a side: the first sphere's diameter, then one more per pitch (counted with the
  // layers' and odd rows' shifts, which need up to two radii more along x and y).
  auto count = [&](double side, double pitch, double extra, const char* name) -> std::size_t {
    if (!std::isfinite(side) || side < 2.0 * radius + extra)
      throw InputError(std::string("the beam's ") + name + " " + format_number(side) +
                       " mm holds no sphere of radius " + format_number(radius) + " mm");
    const double n = std::floor((side - 2.0 * radius - extra) / pitch) + 1.0;
    if (!(n <= static_cast<double>(max_packing_particles)))
      throw InputError(std::string("the beam's ") + name + " " + format_number(side) + " mm holds more than " +
                       std::to_string(max_packing_particles) + " spheres");
    return static_cast<std::size_t>(n);
  };
  const double shift_x = (stacking == Stacking::fcc ? 2.0 : 1.0) * radius + radius;  // layers and odd rows
  const double shift_y = (stacking == Stacking::fcc ? 2.0 : 1.0) * radius / std::sqrt(3.0);
  const std::size_t columns = count(length_mm, 2.0 * radius, shift_x, "length");
  const std::size_t rows = count(width_mm, std::sqrt(3.0) * radius, shift_y, "width");
  const std::size_t layers = count(height_mm, 2.0 * radius * std::sqrt(2.0 / 3.0), 0.0, "height");
  return close_packed_block(rows, columns, layers, radius, stacking);
}

std::vector<Sphere> random_sphere_packing(double length_mm, double width_mm, double height_mm, double r_min,
                                          double r_max, double solid_fraction, std::uint64_t seed) {
  for (const auto& [value, name] : {std::pair{length_mm, "length"}, {width_mm, "width"}, {height_mm, "height"}})
    if (!std::isfinite(value) || !(value > 0))
      throw InputError(std::string("the box's ") + name + " must be positive and finite, not " + format_number(value) +
                       " mm");
  if (!std::isfinite(r_min) || !(r_min > 0) || !std::isfinite(r_max) || !(r_max >= r_min))
    throw InputError("the radii need 0 < r_min <= r_max, finite (r_min " + format_number(r_min) + ", r_max " +
                     format_number(r_max) + " mm)");
  if (!(solid_fraction > 0) || !(solid_fraction <= max_random_solid_fraction))
    throw InputError("solid_fraction " + format_number(solid_fraction) + " is not in (0, " +
                     format_number(max_random_solid_fraction) +
                     "]: random placement jams near 0.38; a denser packing needs the DEM to compress or settle it");
  if (2 * r_max > std::min({length_mm, width_mm, height_mm}))
    throw InputError("the box (" + format_number(length_mm) + " x " + format_number(width_mm) + " x " +
                     format_number(height_mm) + " mm) is narrower than a sphere of radius r_max " +
                     format_number(r_max) + " mm");
  const double pi = 3.14159265358979323846, box = length_mm * width_mm * height_mm;
  // The count it will take, at least: the box's share over the largest sphere's volume, bounded as the
  // regular generators are.
  const double at_least = solid_fraction * box / (4.0 / 3.0 * pi * r_max * r_max * r_max);
  if (!(at_least <= static_cast<double>(max_packing_particles)))
    throw InputError("solid_fraction " + format_number(solid_fraction) + " of this box needs more than " +
                     std::to_string(max_packing_particles) + " spheres");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Spheres by cell of side 2 r_max: an overlap can only be with a sphere of the 27 cells around.
  const double cell = 2 * r_max;
  auto key = [&](double x, double y, double z) {
    const auto c = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
    return std::tuple{c(x), c(y), c(z)};
  };
  struct CellHash {
    std::size_t operator()(const std::tuple<std::int64_t, std::int64_t, std::int64_t>& k) const {
      const auto [a, b, c] = k;
      return static_cast<std::size_t>(a * 73856093 ^ b * 19349663 ^ c * 83492791);
    }
  };
  std::unordered_map<std::tuple<std::int64_t, std::int64_t, std::int64_t>, std::vector<std::size_t>, CellHash> cells;
  std::vector<Sphere> spheres;
  double volume = 0;
  while (volume < solid_fraction * box) {
    const double r = r_min + (r_max - r_min) * unit(rng);
    bool placed = false;
    for (int tries = 0; tries < max_random_placement_tries && !placed; ++tries) {
      const Vec3 p{r + (length_mm - 2 * r) * unit(rng), r + (width_mm - 2 * r) * unit(rng),
                   r + (height_mm - 2 * r) * unit(rng)};
      const auto [cx, cy, cz] = key(p.x, p.y, p.z);
      bool free = true;
      for (std::int64_t dx = -1; dx <= 1 && free; ++dx)
        for (std::int64_t dy = -1; dy <= 1 && free; ++dy)
          for (std::int64_t dz = -1; dz <= 1 && free; ++dz) {
            const auto it = cells.find({cx + dx, cy + dy, cz + dz});
            if (it == cells.end()) continue;
            for (std::size_t k : it->second) {
              const double reach = r + spheres[k].radius;
              const Vec3 d = spheres[k].centre - p;
              if (dot(d, d) < reach * reach) {
                free = false;
                break;
              }
            }
          }
      if (!free) continue;
      cells[{cx, cy, cz}].push_back(spheres.size());
      spheres.push_back({p, r});
      volume += 4.0 / 3.0 * pi * r * r * r;
      placed = true;
    }
    if (!placed)
      throw InputError("random placement found no room for a sphere in " + std::to_string(max_random_placement_tries) +
                       " tries at solid fraction " + format_number(volume / box) + " (asked " +
                       format_number(solid_fraction) + "): ask for less, or compress with the DEM");
  }
  return spheres;
}

}  // namespace vac
