#include "analytic/sphere_packings.hpp"

#include <cmath>
#include <string>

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

}  // namespace vac
