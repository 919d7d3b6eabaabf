#include "dem/contact_list.hpp"

#include <algorithm>

#include "analytic/cell_grid.hpp"

namespace vac::dem {

void ContactList::update(const ParticleState& s, int threads) {
  const std::size_t n = s.size();
  double r_max = 0;
  for (double r : s.radius) r_max = std::max(r_max, r);
  const CellGrid grid(s.position, 2.0 * r_max);
  scratch_.resize(n);
  // Each particle collects its partners j > i, sorted: the concatenation is sorted by (i, j).
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    auto& mine = scratch_[i];
    mine.clear();
    grid.for_each_near(s.position[i], [&](std::size_t j) {
      if (j <= i) return;
      const Vec2 d = s.position[j] - s.position[i];
      const double reach = s.radius[i] + s.radius[j];
      if (d.x * d.x + d.y * d.y < reach * reach) mine.push_back(static_cast<std::uint32_t>(j));
    });
    std::sort(mine.begin(), mine.end());
  }
  std::vector<ContactPair> next;
  std::size_t total = 0;
  for (const auto& v : scratch_) total += v.size();
  next.reserve(total);
  std::size_t old = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t j : scratch_[i]) {
      ContactPair p;
      p.i = static_cast<std::uint32_t>(i);
      p.j = j;
      while (old < pairs_.size() && (pairs_[old].i < p.i || (pairs_[old].i == p.i && pairs_[old].j < p.j))) ++old;
      if (old < pairs_.size() && pairs_[old].i == p.i && pairs_[old].j == p.j) p.tangential_spring = pairs_[old].tangential_spring;
      next.push_back(p);
    }
  pairs_ = std::move(next);
  rebuild_incidence(n);
}

void ContactList::restore(std::vector<ContactPair> pairs, std::size_t particle_count) {
  pairs_ = std::move(pairs);
  rebuild_incidence(particle_count);
}

void ContactList::rebuild_incidence(std::size_t n) {
  incident_start_.assign(n + 1, 0);
  for (const ContactPair& p : pairs_) ++incident_start_[p.i + 1], ++incident_start_[p.j + 1];
  for (std::size_t k = 1; k <= n; ++k) incident_start_[k] += incident_start_[k - 1];
  incident_.resize(incident_start_[n]);
  std::vector<std::uint32_t> fill(incident_start_.begin(), incident_start_.end() - 1);
  for (std::uint32_t c = 0; c < pairs_.size(); ++c) {  // ascending c, so each particle's list is ascending
    incident_[fill[pairs_[c].i]++] = c;
    incident_[fill[pairs_[c].j]++] = c;
  }
}

}  // namespace vac::dem
