#pragma once
// A disk of the packing: centre and radius in mm. Its index in the packing's vector is its identity.
#include <vector>

#include "analytic/vec2.hpp"

namespace vac {

struct Disk {
  Vec2 centre;    // mm
  double radius;  // mm
};

using Packing = std::vector<Disk>;

}  // namespace vac
