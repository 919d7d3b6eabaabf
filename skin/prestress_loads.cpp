#include "skin/prestress_loads.hpp"

#include "skin/compute.hpp"

namespace vac {

std::vector<Vec2> skin_prestress_loads(const Packing& disks, double skin_radius, double pressure) {
  std::vector<Vec2> loads(disks.size());
  for (const ParticlePrestress& p : compute_skin(disks, skin_radius, pressure).edge_particles)
    loads[p.particle] = p.total;
  return loads;
}

}  // namespace vac
