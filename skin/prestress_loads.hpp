#pragma once
// The skin's prestress as the nodal loads of a network solve (analytic/truss_solve.hpp).
#include <vector>

#include "core/disk.hpp"

namespace vac {

// The prestress of the skin at uniform R_s on every particle (zero for interior particles).
std::vector<Vec2> skin_prestress_loads(const Packing& disks, double skin_radius, double pressure);

}  // namespace vac
