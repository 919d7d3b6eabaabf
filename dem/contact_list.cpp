#include "dem/contact_list.hpp"

#include <omp.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "dem/contact_force.hpp"

namespace vac::dem {

std::size_t pairing_block_size(std::size_t n) { return std::max<std::size_t>(1024, (n + 15) / 16); }

template <class S>
void BasicContactList<S>::update(const ParticleState& s, const ChainBodies& chain, int threads) {
  bool stale = force_rebuild_ || searched_at_.size() != s.size();
  const int checked = checked_;
  checked_ = 0;
  if (!stale && checked != 0) {
    stale = checked == 2;
  } else if (!stale) {
    const double limit = 0.25 * skin_ * skin_;  // (skin/2)^2
    const long n = static_cast<long>(s.size());
    const Vector* now = s.position.data();
    const Vector* then = searched_at_.data();
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1) reduction(|| : stale)
    for (long i = 0; i < n; ++i) {
      const Vector d = now[i] - then[i];
      stale = stale || dot(d, d) > limit;
    }
  }
  if (!stale) return;
  const auto start = std::chrono::steady_clock::now();
  rebuild(s, chain, threads);
  ++stats_.rebuilds;
  stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

namespace {

// A particle's partners arrive nearly sorted (cells row by row, each in index order) and are few (about
// three in a dense packing): insertion sort, without std::sort's set-up a call.
void sort_few(std::uint32_t* begin, std::uint32_t* end) {
  for (std::uint32_t* p = begin + (begin != end); p < end; ++p) {
    const std::uint32_t v = *p;
    std::uint32_t* q = p;
    for (; q > begin && q[-1] > v; --q) *q = q[-1];
    *q = v;
  }
}

}  // namespace

template <class S>
void BasicContactList<S>::rebuild(const ParticleState& s, const ChainBodies& chain, int threads) {
  const std::size_t n = s.size();
  double r_min = INFINITY, r_max = 0;
  for (double r : s.radius) r_min = std::min(r_min, r), r_max = std::max(r_max, r);
  skin_ = 0.2 * r_min;
  grid_.rebuild(s.position, 2.0 * r_max + skin_);
  const auto& grid = grid_;
  const double skin = skin_;
  partners_.resize(static_cast<std::size_t>(std::max(threads, 1)));
  offset_.resize(n + 1);
  offset_[0] = 0;
  const std::size_t old_count = first_.size();
  std::size_t total = 0;
  // One team for the search and the merge, each thread on the same run of particles in both: it collects
  // its particles' partners j > i, sorted, into its own buffer (in (i, j) order, its slice of the new
  // list), and after the counts' prefix sum merges that slice with the old candidates, from the first
  // old pair of its first particle (a binary search): a persisting pair keeps its spring and its cached
  // value. (A serial merge would leave the second thread waiting at every rebuild.)
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const std::size_t team = static_cast<std::size_t>(omp_get_num_threads()),
                      me = static_cast<std::size_t>(omp_get_thread_num());
    const auto from = static_cast<std::uint32_t>(n * me / team), to = static_cast<std::uint32_t>(n * (me + 1) / team);
    std::vector<std::uint32_t>& mine = partners_[me].partners;
    mine.clear();
    for (std::uint32_t i = from; i < to; ++i) {
      const std::size_t before = mine.size();
      const bool bead_i = chain.count > 0 && chain.contains(i);
      const Vector xi = s.position[i];
      const double ri = s.radius[i];
      grid.for_each_near(xi, [&](std::size_t j) {
        if (j <= i) return;
        if (bead_i && chain.contains(j) && chain.joined(i - chain.first, j - chain.first)) return;
        const Vector d = s.position[j] - xi;
        const double reach = ri + s.radius[j] + skin;
        if (dot(d, d) < reach * reach) mine.push_back(static_cast<std::uint32_t>(j));
      });
      sort_few(mine.data() + before, mine.data() + mine.size());
      offset_[i + 1] = mine.size() - before;
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
      total = offset_[n];
      // The other generation's buffers, reused (no allocation, no page faults, at a steady size).
      next_first_.resize(total);
      next_second_.resize(total);
      next_spring_.resize(total);
      next_cache_.resize(total);
    }
    std::size_t old = static_cast<std::size_t>(std::lower_bound(first_.begin(), first_.end(), from) - first_.begin());
    std::size_t c = offset_[from];
    const std::uint32_t* partner = mine.data();
    for (std::uint32_t i = from; i < to; ++i)
      for (const std::size_t end = offset_[i + 1]; c < end; ++c) {
        const std::uint32_t j = *partner++;
        while (old < old_count && (first_[old] < i || (first_[old] == i && second_[old] < j))) ++old;
        const bool persists = old < old_count && first_[old] == i && second_[old] == j;
        next_first_[c] = i;
        next_second_[c] = j;
        next_spring_[c] = persists ? spring_[old] : Tangent{};
        next_cache_[c] = persists ? cache_[old] : NAN;
      }
  }
  first_.swap(next_first_);
  second_.swap(next_second_);
  spring_.swap(next_spring_);
  cache_.swap(next_cache_);
  // The force records belong to the candidates of the evaluation that wrote them: unread until the
  // next one writes them again.
  normal_force_.resize(total);
  tangential_force_.resize(total);
  forces_recorded_ = false;
  normal_sums_valid_ = false;
  searched_at_ = s.position;
  force_rebuild_ = false;
  rebuild_blocks(n);
  ++generation_;
  active_valid_ = false;
}

template <class S>
void BasicContactList<S>::rebuild_blocks(std::size_t n) {
  // 3D: a sphere's neighbours lie up to a lattice plane's worth of indices away (thousands, in a
  // packing generated layer by layer), so blocks of a sixteenth made half the pairs cross pairs; four
  // blocks keep them to a few in a hundred and still give two threads two blocks each.
  block_size_ = S::dimension == 2 ? pairing_block_size(n) : std::max<std::size_t>(1024, (n + 3) / 4);
  const std::size_t blocks = (n + block_size_ - 1) / block_size_;
  block_start_.assign(blocks + 1, 0);
  cross_.clear();
  // The pairs are sorted by i, so i's block only grows along them, and j > i is in a later block exactly
  // when it is at least the end of i's: no integer division a pair.
  std::size_t block = 0, block_end = block_size_;
  for (std::uint32_t c = 0; c < first_.size(); ++c) {
    while (first_[c] >= block_end) block_start_[++block] = c, block_end += block_size_;
    if (second_[c] >= block_end) cross_.push_back(c);
  }
  // The blocks after the last pair's start (empty) at the end, as does the end itself.
  for (std::size_t b = block + 1; b <= blocks; ++b) block_start_[b] = static_cast<std::uint32_t>(first_.size());
  // Per particle, its positions in cross_ (ascending k, so ascending pair index); only particles with any.
  std::vector<std::uint32_t> count(n + 1, 0);
  for (std::uint32_t c : cross_) ++count[first_[c] + 1], ++count[second_[c] + 1];
  cross_particles_.clear();
  cross_incident_start_.assign(1, 0);
  fill_.assign(n, 0);
  for (std::uint32_t p = 0; p < n; ++p)
    if (count[p + 1] > 0) {
      fill_[p] = cross_incident_start_.back();
      cross_particles_.push_back(p);
      cross_incident_start_.push_back(cross_incident_start_.back() + count[p + 1]);
    }
  cross_incident_.resize(cross_incident_start_.back());
  for (std::uint32_t k = 0; k < cross_.size(); ++k) {
    cross_incident_[fill_[first_[cross_[k]]]++] = k;
    cross_incident_[fill_[second_[cross_[k]]]++] = k;
  }
}

namespace {
[[noreturn]] void throw_not_recorded() {
  throw std::logic_error(
      "the contact pairs' forces were not recorded at the last evaluation (World::record_pair_forces was "
      "false): the integrator must be told which steps are read");
}
}  // namespace

template <class S>
const std::vector<double>& BasicContactList<S>::normal_force() const {
  if (!forces_recorded_) throw_not_recorded();
  return normal_force_;
}

template <class S>
double BasicContactList<S>::mean_normal_force() const {
  if (!normal_sums_valid_)
    throw std::logic_error(
        "the contact pairs' normal forces were not summed at the last evaluation (World::sum_normal_forces "
        "was false)");
  double sum = 0;
  std::uint64_t count = 0;
  for (const NormalForceSum& b : block_normal_sums_) sum += b.sum, count += b.count;
  return count ? sum / static_cast<double>(count) : 0.0;
}

template <class S>
const std::vector<BasicContactPair<S>>& BasicContactList<S>::pairs(const ParticleState& s) const {
  if (!forces_recorded_) throw_not_recorded();
  if (!active_valid_) {
    active_.clear();
    for (std::size_t c = 0; c < first_.size(); ++c) {
      const std::uint32_t i = first_[c], j = second_[c];
      // The same expressions as the pair loop's, so the same pairs are in contact.
      const Vector d = s.position[j] - s.position[i];
      const double distance = norm(d);
      const double overlap = s.radius[i] + s.radius[j] - distance;
      if (!(overlap > 0)) continue;
      ContactPair p;
      p.i = i;
      p.j = j;
      p.tangential_spring = spring_[c];
      p.normal = (1.0 / distance) * d;
      p.overlap = overlap;
      p.normal_force = normal_force_[c];
      p.tangential_force = tangential_force_[c];
      if constexpr (S::dimension == 2) {
        p.force_on_j = p.normal_force * p.normal + p.tangential_force * Vec2{-p.normal.y, p.normal.x};
        const PairTorques t = pair_torques(s.radius[i], s.radius[j], overlap, p.tangential_force);
        p.torque_on_i = t.on_i;
        p.torque_on_j = t.on_j;
      } else {
        // As the pair loop's kernel (dem/contact_force_3d.hpp): the arms to the contact point.
        p.force_on_j = p.normal_force * p.normal + p.tangential_force;
        const Vec3 n_cross_ft = vac::cross(p.normal, p.tangential_force);
        p.torque_on_i = -(s.radius[i] - 0.5 * overlap) * n_cross_ft;
        p.torque_on_j = -(s.radius[j] - 0.5 * overlap) * n_cross_ft;
      }
      active_.push_back(p);
    }
    active_valid_ = true;
  }
  return active_;
}

template <class S>
void BasicContactList<S>::restore(const std::vector<ContactPair>& pairs) {
  first_.resize(pairs.size());
  second_.resize(pairs.size());
  spring_.resize(pairs.size());
  cache_.assign(pairs.size(), NAN);
  normal_force_.resize(pairs.size());
  tangential_force_.resize(pairs.size());
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    first_[c] = pairs[c].i;
    second_[c] = pairs[c].j;
    spring_[c] = pairs[c].tangential_spring;
    normal_force_[c] = pairs[c].normal_force;
    tangential_force_[c] = pairs[c].tangential_force;
  }
  force_rebuild_ = true;
  ++generation_;
  active_valid_ = false;
  forces_recorded_ = true;
  // No evaluation of its own: a mean of 0 until the contact Model's first (a scene without one keeps it).
  block_normal_sums_.clear();
  normal_sums_valid_ = true;
}

template class BasicContactList<Planar>;
template class BasicContactList<Spatial>;

}  // namespace vac::dem
