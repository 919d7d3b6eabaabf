#pragma once
// Regular packings of equal spheres of radius r (mm), touching exactly (centres 2r apart): close-packed
// hexagonal layers stacked face-centred cubic (ABC) or hexagonal close-packed (AB), and a rectangular
// beam block of them. Each sphere of the interior touches 12 others; the solid fraction of both
// stackings is pi / (3 sqrt 2) = 0.7405.
#include <cstddef>
#include <vector>

#include "core/vec3.hpp"

namespace vac {

enum class Stacking { fcc, hcp };

// columns spheres along x in a row, rows along y in a layer (odd rows shifted by r, row spacing sqrt 3 r),
// layers along z (spacing 2 r sqrt(2/3)), each layer shifted into the hollows of the one below: by
// (r, r / sqrt 3) per layer, cycling over three positions (FCC) or two (HCP). The first sphere is at
// (r, r, r). InputError naming the count for a zero count, a non-finite or non-positive radius, or
// rows x columns x layers above max_packing_particles (analytic/packing_generators.hpp).
std::vector<Sphere> close_packed_block(std::size_t rows, std::size_t columns, std::size_t layers, double radius,
                                       Stacking stacking);

// The close-packed block that fits a box of length x width x height mm (x, y, z) from the origin, with
// at least one sphere along each; InputError where the box is smaller than one sphere, naming the side.
std::vector<Sphere> beam_block(double length_mm, double width_mm, double height_mm, double radius,
                               Stacking stacking = Stacking::fcc);

}  // namespace vac
