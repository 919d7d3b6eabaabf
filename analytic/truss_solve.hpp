#pragma once
// Contact forces of a packing under its skin's prestress, by truss equilibrium: every particle in
// equilibrium under the prestress and contact forces along its branch vectors (frictionless contacts).
//
// Statically determinate case, the paper's triangle: each particle has two contacts at +-30 deg from
// its inward bisector, so 2 F_n cos 30 deg = F_v and F_n = F_v / sqrt(3).
//
// Hyperstatic packings: a linear elastic network. Contact c has axial stiffness k_c; with nodal
// displacements u, the compression of c = (i, j) is -n . (u_j - u_i), n = (x_j - x_i)/|x_j - x_i|, and
// K u = f with K = sum_c k_c (e_j - e_i)(e_j - e_i)^T (x) n n^T. The prestress loads are self-equilibrated,
// so the three rigid-body modes are removed by fixing u_a = 0 and one component of u_b (b a neighbour
// of a), which carries no reaction. K is factorised by Eigen's sparse Cholesky (LDL^T); a zero pivot
// means a mechanism (an untriangulated packing such as the square one), reported, never solved.
#include <string>
#include <vector>

#include "analytic/contact_laws.hpp"
#include "analytic/contact_network.hpp"
#include "core/disk.hpp"

namespace vac {

struct ContactForce {
  std::size_t i = 0, j = 0;
  double normal_force = 0;  // N/mm, compression positive
  bool tension = false;     // would have to pull: the skin cannot hold the packing together here
};

struct NetworkSolution {
  std::vector<ContactForce> contacts;
  std::vector<Vec2> prestress;   // N/mm on every particle (zero off the skin)
  double max_residual = 0;       // N/mm, the largest per-particle force imbalance
  double max_contact_force = 0;  // N/mm
  bool has_tension = false;
  // 2N - 3 contacts and no mechanism: equilibrium alone fixes the forces, whatever the stiffness.
  bool statically_determinate = false;
};

// `stiffness[c]` for contact c (N/mm per mm); empty means equal stiffness (the "rigid" geometry, whose
// forces do not depend on the stiffness's size). Throws InputError for a packing with no contacts, a
// particle with no contact, or a mechanism.
NetworkSolution solve_linear_network(const Packing& disks, const std::vector<Contact>& contacts,
                                     const std::vector<Vec2>& prestress, const std::vector<double>& stiffness = {});

}  // namespace vac
