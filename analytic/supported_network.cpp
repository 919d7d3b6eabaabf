#include "analytic/supported_network.hpp"

#include <Eigen/SparseCholesky>

#include "analytic/network_assembly.hpp"
#include "core/input_error.hpp"

namespace vac {

std::vector<Vec2> solve_supported_network(const Packing& disks, const std::vector<NetworkSpring>& springs,
                                          const std::vector<HeldDof>& held, const std::vector<Vec2>& loads) {
  const std::size_t n = disks.size();
  if (loads.size() != n) throw InputError("one load per particle is needed");
  require_network_range(disks);
  FreeDofs dofs;
  dofs.index.assign(2 * n, 0);
  for (const HeldDof& h : held) dofs.index.at(2 * h.particle + static_cast<std::size_t>(h.component)) = -1;
  for (long& d : dofs.index)
    if (d >= 0) d = dofs.count++;
  std::vector<Eigen::Triplet<double>> triplets;
  for (const NetworkSpring& s : springs) {
    const Vec2 v = disks[s.j].centre - disks[s.i].centre;
    add_axial_spring(triplets, dofs, s.i, s.j, (1.0 / norm(v)) * v, s.stiffness);
  }
  Eigen::SparseMatrix<double> K(dofs.count, dofs.count);
  K.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.count);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 2; ++c)
      if (dofs.of(i, c) >= 0) f[dofs.of(i, c)] = c == 0 ? loads[i].x : loads[i].y;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
  const Eigen::VectorXd D = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || D.size() == 0 || D.minCoeff() <= 1e-12 * D.cwiseAbs().maxCoeff())
    throw InputError("the supported network is a mechanism: the supports and contacts leave it free to move");
  const Eigen::VectorXd u = ldlt.solve(f);
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = {dofs.of(i, 0) >= 0 ? u[dofs.of(i, 0)] : 0.0, dofs.of(i, 1) >= 0 ? u[dofs.of(i, 1)] : 0.0};
  return out;
}

}  // namespace vac
