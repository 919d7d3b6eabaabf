#include "dem/contact_list.hpp"

#include <algorithm>
#include <chrono>

namespace vac::dem {

void ContactList::update(const ParticleState& s, int threads) {
  bool stale = force_rebuild_ || searched_at_.size() != s.size();
  if (!stale) {
    const double limit = 0.25 * skin_ * skin_;  // (skin/2)^2
    for (std::size_t i = 0; i < s.size() && !stale; ++i) {
      const Vec2 d = s.position[i] - searched_at_[i];
      stale = d.x * d.x + d.y * d.y > limit;
    }
  }
  if (!stale) return;
  const auto start = std::chrono::steady_clock::now();
  rebuild(s, threads);
  ++stats_.rebuilds;
  stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void ContactList::rebuild(const ParticleState& s, int threads) {
  const std::size_t n = s.size();
  double r_min = INFINITY, r_max = 0;
  for (double r : s.radius) r_min = std::min(r_min, r), r_max = std::max(r_max, r);
  skin_ = 0.2 * r_min;
  grid_.rebuild(s.position, 2.0 * r_max + skin_);
  const CellGrid& grid = grid_;
  scratch_.resize(n);
  const double skin = skin_;
  // Each particle collects its partners j > i, sorted: the concatenation is sorted by (i, j).
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (std::size_t i = 0; i < n; ++i) {
    auto& mine = scratch_[i];
    mine.clear();
    grid.for_each_near(s.position[i], [&](std::size_t j) {
      if (j <= i) return;
      const Vec2 d = s.position[j] - s.position[i];
      const double reach = s.radius[i] + s.radius[j] + skin;
      if (d.x * d.x + d.y * d.y < reach * reach) mine.push_back(static_cast<std::uint32_t>(j));
    });
    std::sort(mine.begin(), mine.end());
  }
  next_.clear();
  std::size_t old = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t j : scratch_[i]) {
      ContactPair p;
      p.i = static_cast<std::uint32_t>(i);
      p.j = j;
      while (old < candidates_.size() &&
             (candidates_[old].i < p.i || (candidates_[old].i == p.i && candidates_[old].j < p.j)))
        ++old;
      if (old < candidates_.size() && candidates_[old].i == p.i && candidates_[old].j == p.j) p = candidates_[old];
      next_.push_back(p);
    }
  candidates_.swap(next_);
  searched_at_ = s.position;
  force_rebuild_ = false;
  rebuild_incidence(n);
  active_valid_ = false;
}

const std::vector<ContactPair>& ContactList::pairs() const {
  if (!active_valid_) {
    active_.clear();
    for (const ContactPair& p : candidates_)
      if (p.overlap > 0) active_.push_back(p);
    active_valid_ = true;
  }
  return active_;
}

void ContactList::restore(std::vector<ContactPair> pairs, std::size_t particle_count) {
  candidates_ = std::move(pairs);
  force_rebuild_ = true;
  rebuild_incidence(particle_count);
  active_valid_ = false;
}

void ContactList::rebuild_incidence(std::size_t n) {
  incident_start_.assign(n + 1, 0);
  for (const ContactPair& p : candidates_) ++incident_start_[p.i + 1], ++incident_start_[p.j + 1];
  for (std::size_t k = 1; k <= n; ++k) incident_start_[k] += incident_start_[k - 1];
  incident_.resize(incident_start_[n]);
  fill_.assign(incident_start_.begin(), incident_start_.end() - 1);
  for (std::uint32_t c = 0; c < candidates_.size(); ++c) {  // ascending c, so each particle's list is ascending
    incident_[fill_[candidates_[c].i]++] = c;
    incident_[fill_[candidates_[c].j]++] = c;
  }
}

}  // namespace vac::dem
