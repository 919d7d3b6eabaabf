#include "analytic/truss_solve.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "analytic/input_error.hpp"
#include "analytic/skin.hpp"

namespace vac {

std::vector<Vec2> skin_prestress_loads(const Packing& disks, double skin_radius, double pressure) {
  std::vector<Vec2> loads(disks.size());
  for (const ParticlePrestress& p : compute_skin(disks, skin_radius, pressure).edge_particles) loads[p.particle] = p.total;
  return loads;
}

NetworkSolution solve_linear_network(const Packing& disks, const std::vector<Contact>& contacts,
                                     const std::vector<Vec2>& prestress, const std::vector<double>& stiffness) {
  const std::size_t n = disks.size();
  if (contacts.empty()) throw InputError("the packing has no contacts: no force network can carry the prestress");
  if (!stiffness.empty() && stiffness.size() != contacts.size())
    throw InputError("one contact stiffness per contact is needed");
  std::vector<int> degree(n, 0);
  for (const Contact& c : contacts) ++degree[c.i], ++degree[c.j];
  for (std::size_t i = 0; i < n; ++i)
    if (degree[i] == 0) throw InputError("particle " + std::to_string(i) + " touches no other particle");

  // Rigid-body modes: fix both components of particle a and one component of its first neighbour b.
  const std::size_t a = contacts[0].i, b = contacts[0].j;
  const Vec2 ab = disks[b].centre - disks[a].centre;
  const std::size_t fixed_b = 2 * b + (std::fabs(ab.x) >= std::fabs(ab.y) ? 1 : 0);
  std::vector<long> dof_index(2 * n);
  long free = 0;
  for (std::size_t d = 0; d < 2 * n; ++d) dof_index[d] = (d == 2 * a || d == 2 * a + 1 || d == fixed_b) ? -1 : free++;

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(contacts.size() * 16);
  std::vector<Vec2> normals(contacts.size());
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Vec2 v = disks[contacts[c].j].centre - disks[contacts[c].i].centre;
    normals[c] = (1.0 / norm(v)) * v;
    const double k = stiffness.empty() ? 1.0 : stiffness[c];
    const double nn[2] = {normals[c].x, normals[c].y};
    const std::size_t node[2] = {contacts[c].i, contacts[c].j};
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q)
        for (int r = 0; r < 2; ++r)
          for (int s = 0; s < 2; ++s) {
            const long row = dof_index[2 * node[p] + r], col = dof_index[2 * node[q] + s];
            if (row < 0 || col < 0) continue;
            triplets.emplace_back(row, col, (p == q ? k : -k) * nn[r] * nn[s]);
          }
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
    throw InputError("the packing is a mechanism: its contact network is not triangulated (the stiffness matrix "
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
