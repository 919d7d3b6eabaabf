#pragma once
// The static state of a packing under its skin, by the Hertz law (the network solve of
// analytic/truss_solve.hpp with the skin's loads re-evaluated on the deformed packing).
#include <vector>

#include "analytic/contact_laws.hpp"
#include "analytic/truss_solve.hpp"

namespace vac {

// The static state under the Hertz law, by Newton's method on the particle positions: every particle in
// equilibrium under the Hertz contact forces and the prestress of the skin recomputed on the deformed
// geometry (the DEM's static state, exactly). The iteration matrix holds only the Hertz stiffness
// 1.5 K sqrt(delta) n n^T. The two terms left out nearly cancel and must go together: the contacts'
// geometric stiffness -(F/d)(I - n n^T) alone softens a long compressed beam towards Euler buckling
// (Newton steps of hundreds of mm were seen on a 4 x 20 beam), and the skin's follower load, which
// turns with the outline, restores it. Without both, the iteration converges linearly at a rate of
// about F / (d k_n), ~1e-3 per step for the default material. Contacts are those of the undeformed packing; one whose overlap falls
// to zero opens and is flagged as tension. Start: the packing contracted uniformly so that the mean
// contact carries the mean rigid-network force. Converged when the largest residual is below
// 1e-11 of the largest contact force.
struct HertzSolution {
  NetworkSolution network;
  Packing deformed;  // mm
  int iterations = 0;
};
HertzSolution solve_hertz_network(const Packing& disks, const std::vector<Contact>& contacts, double skin_radius,
                                  double pressure, const HertzContactLaw& law);

}  // namespace vac
