#pragma once
// Random disk packings for tests and benchmarks (seeded, so every run sees the same packings).
//
// grown_cluster: Eden-like growth. Each new disk touches a randomly chosen existing disk at a random
// angle and overlaps none, so the contact graph is connected (any R_s closes it) while the outline is
// ragged and concave and the inside keeps holes the skin cannot reach.
// jittered_lattice: a dense, nearly hexagonal packing with small gaps, as a compacted sample looks.
#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

#include "analytic/disk.hpp"

namespace vac::test {

inline Packing grown_cluster(std::size_t n, double r_min, double r_max, std::uint64_t seed) {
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
  while (disks.size() < n) {
    const Disk& parent = disks[static_cast<std::size_t>(uniform(rng) * static_cast<double>(disks.size())) % disks.size()];
    const double r = r_min + (r_max - r_min) * uniform(rng);
    const double theta = 2 * M_PI * uniform(rng);
    const Vec2 c = parent.centre + (parent.radius + r) * unit_at_angle(theta);
    bool free = true;
    for (int dy = -1; dy <= 1 && free; ++dy)
      for (int dx = -1; dx <= 1 && free; ++dx) {
        auto it = cells.find(key(c.x + dx * cell, c.y + dy * cell));
        if (it == cells.end()) continue;
        for (std::size_t j : it->second)
          if (norm(disks[j].centre - c) < disks[j].radius + r - 1e-9 * r) { free = false; break; }
      }
    if (!free) continue;
    cells[key(c.x, c.y)].push_back(disks.size());
    disks.push_back({c, r});
  }
  return disks;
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
