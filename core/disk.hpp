#pragma once
// A disk of the packing: centre and radius in mm. Its index in the packing's vector is its identity.
#include <vector>

#include "core/vec2.hpp"

namespace vac {

struct Disk {
  Vec2 centre;    // mm
  double radius;  // mm
};

using Packing = std::vector<Disk>;

// The mean radius (mm) of a packing's disks, each weighed 1/n as it is added (the order of the sum is the
// packing's); 0 for an empty packing.
inline double mean_radius_of(const Packing& p) {
  double r = 0;
  for (const Disk& d : p) r += d.radius / static_cast<double>(p.size());
  return r;
}

}  // namespace vac
