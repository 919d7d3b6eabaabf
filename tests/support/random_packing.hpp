#pragma once
// Random disk packings for tests and benchmarks (seeded, so every run sees the same packings).
//
// grown_cluster: analytic/packing_generators.hpp's.
// jittered_lattice: a dense, nearly hexagonal packing with small gaps, as a compacted sample looks.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "analytic/packing_generators.hpp"
#include "core/disk.hpp"

namespace vac::test {

inline Packing grown_cluster(std::size_t n, double r_min, double r_max, std::uint64_t seed) {
  return vac::grown_cluster(n, r_min, r_max, seed);
}

// Rows of disks of radius r on a hexagonal lattice of spacing 2 r (1 + gap), each centre moved by up
// to jitter * r. Neighbouring gaps stay below 2 r (gap + jitter).
inline Packing jittered_lattice(std::size_t n, double r, double gap, double jitter, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const std::size_t columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double spacing = 2 * r * (1 + gap);
  Packing disks;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t row = k / columns, col = k % columns;
    const double x = spacing * (static_cast<double>(col) + 0.5 * static_cast<double>(row % 2));
    const double y = spacing * std::sqrt(3.0) / 2 * static_cast<double>(row);
    disks.push_back({{x + jitter * r * uniform(rng), y + jitter * r * uniform(rng)}, r});
  }
  return disks;
}

}  // namespace vac::test
