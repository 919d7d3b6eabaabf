#pragma once
// Contacts between overlapping particles (disks or spheres: the list is templated on the dimension,
// dem/space.hpp), with the tangential spring of each pair (Coulomb friction needs
// that history).
//
// A Verlet list: candidate pairs are those within r_i + r_j + skin, found on a cell grid, and found
// again only when some particle has moved more than skin/2 since (so no pair can have come into
// contact unseen). skin = 0.2 r_min. Candidates are kept sorted by (i, j), i < j, so carrying history
// across a rebuild is a linear merge and every loop has one order whatever the thread count.
//
// The candidates are parallel arrays (structure of arrays): the pair loop reads i, j and the spring
// and writes the spring and the two force components, 40 bytes a pair with the contact Model's cached
// coefficient; the normal, the overlap and the force vector of a pair in contact are derived from the
// positions when a consumer asks (pairs()).
//
// Deterministic sums on any number of threads: the particles fall into blocks of consecutive indices
// whose size depends on the particle count only (pairing_block_size). A pair of two particles in one
// block is interior: each block's interior pairs are summed into its own particles by one thread, in
// (i, j) order. The other pairs, the cross pairs, are evaluated in parallel into a scratch record and
// then added to each of their particles in (i, j) order, after the interior ones. Each particle's sum
// thus has one order for 1 or 2 threads, and the results are bit-identical.
#include <cstdint>
#include <vector>

#include <type_traits>

#include "core/cell_grid.hpp"
#include "core/cell_grid_3d.hpp"
#include "dem/chain_bodies.hpp"
#include "dem/particle_state.hpp"

namespace vac::dem {

// One pair in contact at the last force evaluation, with its derived figures (for reports, restarts
// and checks; the pair loop does not use this record).
// In 2D the tangential figures are lengths along t = n rotated by +90 degrees; in 3D vectors in the
// tangent plane. Forces N/mm and torques N mm/mm in 2D; N and N mm in 3D.
template <class S>
struct BasicContactPair {
  using Vector = typename S::Vector;
  using Tangent = typename S::Tangent;
  std::uint32_t i = 0, j = 0;
  Tangent tangential_spring{};                    // mm, the elastic tangential displacement
  Vector normal;                                  // unit, from i to j
  double overlap = 0;                             // mm
  double normal_force = 0;                        // elastic + viscous, compression positive
  Tangent tangential_force{};                     // on j
  Vector force_on_j;                              // total (normal + tangential); i gets the opposite
  typename S::Spin torque_on_i{}, torque_on_j{};  // from the tangential force
};
using ContactPair = BasicContactPair<Planar>;
using ContactPair3D = BasicContactPair<Spatial>;

// Particles per block of the deterministic parallel sums: at least 1024, and at most 16 blocks (enough
// to balance a few threads; larger blocks make fewer cross pairs, which cost a scratch record each).
std::size_t pairing_block_size(std::size_t particle_count);

template <class S>
class BasicContactList {
public:
  using Vector = typename S::Vector;
  using Tangent = typename S::Tangent;
  using ContactPair = BasicContactPair<S>;
  using ParticleState = BasicParticleState<S>;
  // Refreshes the candidates if any particle moved more than skin/2 since the last search. Pairs of
  // beads that `chain` joins are never candidates.
  void update(const ParticleState& state, const ChainBodies& chain, int threads);
  void update(const ParticleState& state, int threads) { update(state, ChainBodies{}, threads); }

  // For an integrator that checks the displacements in its own pass over the particles (instead of
  // update's): the positions of the last search (empty before the first) and (skin/2)^2. It reports
  // what it found with displacements_checked; the next update alone trusts that report.
  const std::vector<Vector>& searched_at() const { return searched_at_; }
  double half_skin_squared() const { return 0.25 * skin_ * skin_; }
  void displacements_checked(bool some_moved_past_half_skin) { checked_ = some_moved_past_half_skin ? 2 : 1; }

  // The candidates, in (i, j) order, in contact or not.
  std::size_t candidate_count() const { return first_.size(); }
  const std::vector<std::uint32_t>& first() const { return first_; }    // i
  const std::vector<std::uint32_t>& second() const { return second_; }  // j > i
  std::vector<Tangent>& spring() { return spring_; }                    // mm; 0 for a pair not in contact
  // One value a candidate that the contact Model derives from the pair's two bodies alone (its Hertz
  // coefficient; the radii do not change during a run): carried across a rebuild for a pair that
  // persists, NaN for a new pair, which the Model fills in.
  std::vector<double>& pair_cache() { return cache_; }
  std::vector<double>& normal_force() { return normal_force_; }  // N/mm of the last evaluation
  std::vector<Tangent>& tangential_force() { return tangential_force_; }
  const std::vector<double>& normal_force() const;  // throws as pairs() does when not recorded

  // The blocks (see above): the pairs whose i lies in block b are [block_start()[b], block_start()[b + 1]).
  std::size_t block_size() const { return block_size_; }
  const std::vector<std::uint32_t>& block_start() const { return block_start_; }
  // The cross pairs, ascending; per particle that has any, its positions in cross(), ascending:
  // cross_particles()[q] owns cross_incident()[cross_incident_start()[q] .. cross_incident_start()[q + 1]).
  const std::vector<std::uint32_t>& cross() const { return cross_; }
  const std::vector<std::uint32_t>& cross_particles() const { return cross_particles_; }
  const std::vector<std::uint32_t>& cross_incident_start() const { return cross_incident_start_; }
  const std::vector<std::uint32_t>& cross_incident() const { return cross_incident_; }
  // Changes whenever the candidates do (a rebuild or a restore): per-pair caches are refreshed then.
  std::uint64_t generation() const { return generation_; }

  // The pairs in contact (overlap > 0 at the positions of the last evaluation), in (i, j) order;
  // built on demand after the forces changed. Throws std::logic_error when the last evaluation did
  // not record the pairs' forces (World::record_pair_forces): a caller that reads them must ask first.
  const std::vector<ContactPair>& pairs(const ParticleState& state) const;
  // After an evaluation; `recorded`: it wrote every pair's normal and tangential force; `summed`: it
  // wrote every block's normal-force sum (below).
  void forces_changed(bool recorded, bool summed) {
    active_valid_ = false, forces_recorded_ = recorded, normal_sums_valid_ = summed;
  }
  bool forces_recorded() const { return forces_recorded_; }

  // The residual's mean contact force without a record of every pair: the pair loop sums each block's
  // positive normal forces in pair order and counts them, where World::sum_normal_forces asks, and
  // mean_normal_force adds the blocks in order, so the mean has one value on any number of threads.
  struct NormalForceSum {
    double sum = 0;  // N/mm
    std::uint64_t count = 0;
  };
  std::vector<NormalForceSum>& block_normal_sums() { return block_normal_sums_; }  // one a block
  // N/mm, over the pairs with a positive normal force at the last evaluation (0 without any); throws
  // std::logic_error when that evaluation did not sum them.
  double mean_normal_force() const;

  // For restart: the pairs in contact with their springs and forces; the next update searches afresh.
  void restore(const std::vector<ContactPair>& pairs);

  // How often the candidates were searched again, and the wall time it took (bench/bench_dem shows the
  // share of the step).
  struct RebuildStats {
    std::uint64_t rebuilds = 0;
    double seconds = 0;
  };
  const RebuildStats& rebuild_stats() const { return stats_; }

private:
  void rebuild(const ParticleState& state, const ChainBodies& chain, int threads);
  void rebuild_blocks(std::size_t particle_count);
  std::vector<std::uint32_t> first_, second_;
  std::vector<Tangent> spring_, tangential_force_;
  std::vector<double> normal_force_, cache_;
  // A rebuild's scratch, kept for the next: each thread's partners, the prefix of their counts, and the
  // candidates' arrays of the other generation (swapped in).
  struct alignas(64) ThreadPartners {  // a cache line each: a push_back writes its vector's end
    std::vector<std::uint32_t> partners;
  };
  std::vector<ThreadPartners> partners_;
  std::vector<std::size_t> offset_;
  std::vector<std::uint32_t> next_first_, next_second_;
  std::vector<Tangent> next_spring_;
  std::vector<double> next_cache_;
  std::size_t block_size_ = 1;
  std::vector<std::uint32_t> block_start_, cross_, cross_particles_, cross_incident_start_, cross_incident_, fill_;
  std::vector<Vector> searched_at_;
  double skin_ = 0;
  bool force_rebuild_ = true;
  bool forces_recorded_ = true;
  std::vector<NormalForceSum> block_normal_sums_;
  bool normal_sums_valid_ = true;  // no evaluation yet: no pairs, a mean of 0
  int checked_ = 0;  // 0: not checked since the last update; 1: checked, none moved past skin/2; 2: some did
  std::uint64_t generation_ = 0;
  std::conditional_t<S::dimension == 2, CellGrid, CellGrid3> grid_;
  mutable std::vector<ContactPair> active_;
  mutable bool active_valid_ = false;
  RebuildStats stats_;
};

using ContactList = BasicContactList<Planar>;
using ContactList3D = BasicContactList<Spatial>;
extern template class BasicContactList<Planar>;
extern template class BasicContactList<Spatial>;

}  // namespace vac::dem
