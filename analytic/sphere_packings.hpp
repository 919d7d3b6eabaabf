#pragma once
// Regular packings of equal spheres of radius r (mm), touching exactly (centres 2r apart): close-packed
// hexagonal layers stacked face-centred cubic (ABC) or hexagonal close-packed (AB), and a rectangular
// beam block of them. Each sphere of the interior touches 12 others; the solid fraction of both
// stackings is pi / (3 sqrt 2) = 0.7405.
#include <cstddef>
#include <cstdint>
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

// Random sequential addition: spheres of radius uniform in [r_min, r_max] (mm) placed one by one at
// uniformly random points of the box [0, L] x [0, W] x [0, H], each kept only where it overlaps no
// earlier one and lies inside, until their volume is `solid_fraction` of the box's. Seeded: the same
// arguments give the same spheres (with libstdc++'s mt19937_64 and uniform_real_distribution).
// Placement alone jams near a solid fraction of 0.38 (monodisperse); denser packings need the DEM to
// compress or settle them, so a fraction above max_random_solid_fraction is refused, as is one a sphere
// cannot be placed for in max_random_placement_tries tries (the box too small for the radii), naming
// the fraction reached. InputError names the argument that is wrong.
inline constexpr double max_random_solid_fraction = 0.3;
inline constexpr int max_random_placement_tries = 10000;
std::vector<Sphere> random_sphere_packing(double length_mm, double width_mm, double height_mm, double r_min,
                                          double r_max, double solid_fraction, std::uint64_t seed);

}  // namespace vac
