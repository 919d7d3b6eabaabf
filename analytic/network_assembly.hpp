#pragma once
// The pieces both network solves share: the degrees of freedom left once the rigid-body modes are
// fixed, and the assembly of an axial spring between two particles.
#include <Eigen/SparseCore>
#include <cmath>
#include <vector>

#include "analytic/contact_network.hpp"
#include "core/disk.hpp"

namespace vac {

// The prestress is self-equilibrated, so the three rigid-body modes carry no load and are removed by
// fixing both components of particle a and the component of its first neighbour b that lies across
// a-b (the larger of the two across it). index[2 i + c] is the equation of component c of particle i,
// or -1 where fixed.
struct FreeDofs {
  std::vector<long> index;
  long count = 0;
  long of(std::size_t particle, int component) const {
    return index[2 * particle + static_cast<std::size_t>(component)];
  }
};

inline FreeDofs free_dofs_without_rigid_modes(const Packing& disks, const std::vector<Contact>& contacts) {
  const std::size_t a = contacts[0].i, b = contacts[0].j;
  const Vec2 ab = disks[b].centre - disks[a].centre;
  const std::size_t fixed_b = 2 * b + (std::fabs(ab.x) >= std::fabs(ab.y) ? 1 : 0);
  FreeDofs dofs;
  dofs.index.resize(2 * disks.size());
  for (std::size_t d = 0; d < dofs.index.size(); ++d)
    dofs.index[d] = (d == 2 * a || d == 2 * a + 1 || d == fixed_b) ? -1 : dofs.count++;
  return dofs;
}

// An axial spring k along the unit normal n from particle i to particle j: k (e_j - e_i)(e_j - e_i)^T (x) n n^T.
inline void add_axial_spring(std::vector<Eigen::Triplet<double>>& triplets, const FreeDofs& dofs, std::size_t i,
                             std::size_t j, Vec2 n, double k) {
  const double nn[2] = {n.x, n.y};
  const std::size_t node[2] = {i, j};
  for (int p = 0; p < 2; ++p)
    for (int q = 0; q < 2; ++q)
      for (int r = 0; r < 2; ++r)
        for (int s = 0; s < 2; ++s) {
          const long row = dofs.of(node[p], r), col = dofs.of(node[q], s);
          if (row < 0 || col < 0) continue;
          triplets.emplace_back(row, col, (p == q ? k : -k) * nn[r] * nn[s]);
        }
}

}  // namespace vac
