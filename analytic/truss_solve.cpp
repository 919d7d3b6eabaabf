#include "analytic/truss_solve.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "analytic/network_assembly.hpp"
#include "core/input_error.hpp"

namespace vac {

NetworkSolution solve_linear_network(const Packing& disks, const std::vector<Contact>& contacts,
                                     const std::vector<Vec2>& prestress, const std::vector<double>& stiffness) {
  const std::size_t n = disks.size();
  require_network_range(disks);
  if (contacts.empty()) throw InputError("the packing has no contacts: no force network can carry the prestress");
  if (!stiffness.empty() && stiffness.size() != contacts.size())
    throw InputError("one contact stiffness per contact is needed");
  std::vector<int> degree(n, 0);
  for (const Contact& c : contacts) ++degree[c.i], ++degree[c.j];
  for (std::size_t i = 0; i < n; ++i)
    if (degree[i] == 0) throw InputError("particle " + std::to_string(i) + " touches no other particle");

  const FreeDofs dofs = free_dofs_without_rigid_modes(disks, contacts);
  const std::vector<long>& dof_index = dofs.index;
  const long free = dofs.count;

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(contacts.size() * 16);
  std::vector<Vec2> normals(contacts.size());
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Vec2 v = disks[contacts[c].j].centre - disks[contacts[c].i].centre;
    normals[c] = (1.0 / norm(v)) * v;
    add_axial_spring(triplets, dofs, contacts[c].i, contacts[c].j, normals[c], stiffness.empty() ? 1.0 : stiffness[c]);
  }
  Eigen::SparseMatrix<double> K(free, free);
  K.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::VectorXd f(free);
  for (std::size_t i = 0; i < n; ++i) {
    if (dof_index[2 * i] >= 0) f[dof_index[2 * i]] = prestress[i].x;
    if (dof_index[2 * i + 1] >= 0) f[dof_index[2 * i + 1]] = prestress[i].y;
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
  const Eigen::VectorXd D = ldlt.vectorD();
  const double d_max = D.cwiseAbs().maxCoeff();
  if (ldlt.info() != Eigen::Success || D.minCoeff() <= 1e-10 * d_max)
    throw InputError(
        "the packing is a mechanism: its contact network is not triangulated (the stiffness matrix "
        "is singular), so its contact forces are not determined by equilibrium");
  const Eigen::VectorXd u_free = ldlt.solve(f);
  auto u = [&](std::size_t i) {
    const long x = dof_index[2 * i], y = dof_index[2 * i + 1];
    return Vec2{x >= 0 ? u_free[x] : 0.0, y >= 0 ? u_free[y] : 0.0};
  };

  NetworkSolution s;
  s.prestress = prestress;
  std::vector<Vec2> net = prestress;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const double k = stiffness.empty() ? 1.0 : stiffness[c];
    ContactForce cf{contacts[c].i, contacts[c].j, -k * dot(normals[c], u(contacts[c].j) - u(contacts[c].i)), false};
    // Compression pushes j along +n and i along -n.
    net[cf.j] += cf.normal_force * normals[c];
    net[cf.i] -= cf.normal_force * normals[c];
    s.max_contact_force = std::max(s.max_contact_force, std::fabs(cf.normal_force));
    s.contacts.push_back(cf);
  }
  for (ContactForce& cf : s.contacts) {
    // A tensile force beyond rounding (1e-12 of the largest) cannot be carried by a skin-held packing.
    cf.tension = cf.normal_force < -1e-12 * s.max_contact_force;
    s.has_tension = s.has_tension || cf.tension;
  }
  for (const Vec2& r : net) s.max_residual = std::max(s.max_residual, norm(r));
  s.statically_determinate = contacts.size() + 3 == 2 * n;
  return s;
}

}  // namespace vac
