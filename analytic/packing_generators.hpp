#pragma once
// Regular packings of equal disks of radius r (mm), touching exactly: centres 2r apart.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/disk.hpp"

namespace vac {

// The largest packing a generator builds (10 million disks, about 2 GB of DEM state): a larger request
// is refused before anything is allocated. A hexagon of 1825 rings holds 10 million disks.
inline constexpr std::size_t max_packing_particles = 10000000;
inline constexpr std::size_t max_hexagon_rings = 1825;

// Three disks in an equilateral triangle.
Packing triangle_packing(double radius);

// A hexagonal cluster: a centre disk and `rings` rings around it (rings = 1: 7 disks, 2: 19, 3: 37).
Packing hexagon_packing(std::size_t rings, double radius);

// A hex-packed beam of rows x columns along x. Odd rows are shifted by +r (offset = shift_odd_rows) or
// even rows are (shift_even_rows): the two ways to start the stacking.
enum class RowOffset { shift_odd_rows, shift_even_rows };
Packing beam_packing(std::size_t rows, std::size_t columns, double radius,
                     RowOffset offset = RowOffset::shift_odd_rows);

// A polydisperse cluster grown disk by disk (Eden-like): each new disk, of radius uniform in
// [r_min, r_max], touches a randomly chosen earlier disk at a random angle and overlaps none, so the
// contact graph is connected (any R_s closes it) while the outline is ragged and concave and the inside
// keeps holes the skin cannot reach. Seeded: the same arguments give the same disks (with libstdc++).
Packing grown_cluster(std::size_t count, double r_min, double r_max, std::uint64_t seed);

// A square packing: not triangulated, so a mechanism under any load. Only built when asked for.
Packing square_packing(std::size_t rows, std::size_t columns, double radius);

// A packing by name, as the command line and the Python module ask for one: kind is triangle, hexagon,
// beam, cluster or square. Errors name the parameter with `option_prefix` before it ("--rows" on the
// command line, "rows" in Python); the square packing, a mechanism, only with allow_square.
struct PackingRequest {
  std::string kind;
  double radius_mm = 50;            // triangle, hexagon, beam, square
  long long rings = 1;              // hexagon
  long long rows = 0, columns = 0;  // beam, square
  bool shift_even_rows = false;     // beam
  long long count = 50;             // cluster
  double r_min_mm = 20, r_max_mm = 60;
  long long seed = 1;
  bool allow_square = false;
};
Packing generate_packing(const PackingRequest& request, std::string_view option_prefix);

}  // namespace vac
