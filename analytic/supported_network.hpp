#pragma once
// The linear static response of a supported contact network to loads: K u = f with
// K = sum_c k_c (e_j - e_i)(e_j - e_i)^T (x) n n^T over the contacts (axial springs of stiffness k_c along
// the line of centres), the held degrees of freedom removed. Only the contacts' material stiffness
// enters: their geometric stiffness -(F/d)(I - n n^T) and the follower stiffness of a skin load nearly
// cancel (skin/hertz_network.hpp, solve_hertz_network), and either alone is worse than neither.
//
// Used as the static reference of a DEM experiment at small loads: from a relaxed state, with k_c the
// tangent stiffness of each contact at its force, the increment of the displacements under a load
// increment.
#include <cstdint>
#include <vector>

#include "analytic/contact_network.hpp"
#include "core/disk.hpp"

namespace vac {

struct NetworkSpring {
  std::size_t i = 0, j = 0;
  double stiffness = 0;  // N/mm per mm
};

struct HeldDof {
  std::size_t particle = 0;
  int component = 0;  // 0: x, 1: y
};

// Displacements (mm) of every particle under `loads` (N/mm, one per particle). Throws InputError for a
// network that the supports leave a mechanism (a singular stiffness matrix).
std::vector<Vec2> solve_supported_network(const Packing& disks, const std::vector<NetworkSpring>& springs,
                                          const std::vector<HeldDof>& held, const std::vector<Vec2>& loads);

}  // namespace vac
