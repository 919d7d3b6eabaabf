#include "skin/hertz_network.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "analytic/contact_laws.hpp"
#include "analytic/network_assembly.hpp"
#include "analytic/truss_solve.hpp"
#include "core/input_error.hpp"
#include "skin/prestress_loads.hpp"

namespace vac {

HertzSolution solve_hertz_network(const Packing& disks, const std::vector<Contact>& contacts, double skin_radius,
                                  double pressure, const HertzContactLaw& law) {
  require_positive_finite("Young's modulus E", law.young_modulus_MPa, "MPa");
  if (!(law.poisson_ratio > -1.0 && law.poisson_ratio < 0.5))
    throw InputError("Poisson's ratio nu = " + format_number(law.poisson_ratio) + ": must lie in (-1, 0.5)");
  const NetworkSolution rigid =
      solve_linear_network(disks, contacts, skin_prestress_loads(disks, skin_radius, pressure));
  const std::size_t n = disks.size();
  std::vector<double> K(contacts.size());
  for (std::size_t c = 0; c < contacts.size(); ++c)
    K[c] = hertz_coefficient(law, disks[contacts[c].i].radius, disks[contacts[c].j].radius);

  // Initial guess: a uniform contraction about the centroid by the strain of the mean contact.
  Vec2 centroid;
  for (const Disk& d : disks) centroid += (1.0 / static_cast<double>(n)) * d.centre;
  double mean_force = 0, mean_K = 0, mean_length = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    mean_force += std::max(rigid.contacts[c].normal_force, 0.0) / static_cast<double>(contacts.size());
    mean_K += K[c] / static_cast<double>(contacts.size());
    mean_length += (disks[contacts[c].i].radius + disks[contacts[c].j].radius) / static_cast<double>(contacts.size());
  }
  const double strain = hertz_overlap_for_force(mean_K, mean_force) / mean_length;
  HertzSolution out;
  std::vector<Vec2> u(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = -strain * (disks[i].centre - centroid);

  const FreeDofs dofs = free_dofs_without_rigid_modes(disks, contacts);
  const std::vector<long>& dof = dofs.index;
  const long free = dofs.count;

  // Residual (net force on every particle) and contact forces at displacements u from the undeformed
  // packing. A branch is (X_j - X_i) + (u_j - u_i): the overlap of 0.1 mm then keeps its digits on a
  // beam 20 m long, where differences of deformed coordinates near 2e4 mm would lose four of them.
  std::vector<Vec2> branch0(contacts.size());
  for (std::size_t c = 0; c < contacts.size(); ++c)
    branch0[c] = disks[contacts[c].j].centre - disks[contacts[c].i].centre;
  struct State {
    std::vector<Vec2> net, prestress;
    std::vector<double> force;
    double max_residual = 0, max_force = 0;
  };
  auto evaluate = [&](const std::vector<Vec2>& displacement) {
    State s;
    Packing deformed = disks;
    for (std::size_t i = 0; i < n; ++i) deformed[i].centre += displacement[i];
    s.prestress = skin_prestress_loads(deformed, skin_radius, pressure);
    s.net = s.prestress;
    s.force.resize(contacts.size());
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const Vec2 v = branch0[c] + (displacement[contacts[c].j] - displacement[contacts[c].i]);
      const double d = norm(v);
      const Vec2 nrm = (1.0 / d) * v;
      s.force[c] = hertz_force(K[c], disks[contacts[c].i].radius + disks[contacts[c].j].radius - d);
      s.net[contacts[c].j] += s.force[c] * nrm;
      s.net[contacts[c].i] -= s.force[c] * nrm;
      s.max_force = std::max(s.max_force, s.force[c]);
    }
    for (const Vec2& f : s.net) s.max_residual = std::max(s.max_residual, norm(f));
    return s;
  };

  // 1e-11 of the largest contact force: ten times inside the 1e-10 that the network solves promise, and
  // above the rounding floor of the residual (a few 1e-13 with branches formed from displacements).
  constexpr double convergence = 1e-11;
  State state = evaluate(u);
  for (out.iterations = 0; out.iterations < 100; ++out.iterations) {
    if (state.max_residual <= convergence * state.max_force) break;
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(contacts.size() * 16);
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const Vec2 v = branch0[c] + (u[contacts[c].j] - u[contacts[c].i]);
      const double d = norm(v);
      const Vec2 nrm = (1.0 / d) * v;
      const double overlap = disks[contacts[c].i].radius + disks[contacts[c].j].radius - d;
      add_axial_spring(triplets, dofs, contacts[c].i, contacts[c].j, nrm, hertz_tangent_stiffness(K[c], overlap));
    }
    Eigen::SparseMatrix<double> T(free, free);
    T.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::VectorXd r(free);
    for (std::size_t i = 0; i < n; ++i) {
      if (dof[2 * i] >= 0) r[dof[2 * i]] = state.net[i].x;
      if (dof[2 * i + 1] >= 0) r[dof[2 * i + 1]] = state.net[i].y;
    }
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(T);
    if (ldlt.info() != Eigen::Success)
      throw InputError("Hertz solve: the tangent stiffness is singular (a mechanism, or contacts that opened)");
    // Newton: T dx = net force (T is the stiffness against displacement, net = -dR/dx dx balance).
    const Eigen::VectorXd dx = ldlt.solve(r);
    double step = 1.0;
    for (int halving = 0; halving < 30; ++halving, step *= 0.5) {
      std::vector<Vec2> trial = u;
      for (std::size_t i = 0; i < n; ++i) {
        if (dof[2 * i] >= 0) trial[i].x += step * dx[dof[2 * i]];
        if (dof[2 * i + 1] >= 0) trial[i].y += step * dx[dof[2 * i + 1]];
      }
      State next = evaluate(trial);
      if (next.max_residual < state.max_residual || halving == 29) {
        u = std::move(trial);
        state = std::move(next);
        break;
      }
    }
  }
  if (state.max_residual > convergence * state.max_force)
    throw InputError("Hertz solve did not converge in 100 Newton steps: residual " + format_number(state.max_residual) +
                     " N/mm against the largest contact force " + format_number(state.max_force) + " N/mm");

  out.deformed = disks;
  for (std::size_t i = 0; i < n; ++i) out.deformed[i].centre += u[i];
  NetworkSolution& s = out.network;
  s.prestress = state.prestress;
  s.max_contact_force = state.max_force;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    ContactForce cf{contacts[c].i, contacts[c].j, state.force[c], state.force[c] <= 0.0};
    s.has_tension = s.has_tension || cf.tension;
    s.contacts.push_back(cf);
  }
  s.max_residual = state.max_residual;
  s.statically_determinate = rigid.statically_determinate;
  return out;
}

}  // namespace vac
