#pragma once
// Contacts between overlapping disks, with the tangential spring of each pair (Coulomb friction needs
// that history).
//
// A Verlet list: candidate pairs are those within r_i + r_j + skin, found on a cell grid, and found
// again only when some particle has moved more than skin/2 since (so no pair can have come into
// contact unseen). skin = 0.2 r_min. Candidates are kept sorted by (i, j), i < j, so carrying history
// across a rebuild is a linear merge and every loop has one order whatever the thread count.
#include <cstdint>
#include <vector>

#include "analytic/cell_grid.hpp"
#include "analytic/vec2.hpp"
#include "dem/particle_state.hpp"

namespace vac::dem {

struct ContactPair {
  std::uint32_t i = 0, j = 0;
  Vec2 tangential_spring;  // mm, the elastic tangential displacement (history)
  Vec2 normal;             // unit, from i to j
  double overlap = 0;      // mm; <= 0: not in contact
  double normal_force = 0;  // N/mm, elastic + viscous, compression positive
  Vec2 force_on_j;         // N/mm, total (normal + tangential); i gets the opposite
  double torque_on_i = 0, torque_on_j = 0;  // N mm/mm, from the tangential force
  double hertz_coefficient = 0;  // cache of the pair's Hertz K (0: not yet computed)
};

class ContactList {
public:
  // Refreshes the candidates if any particle moved more than skin/2 since the last search.
  void update(const ParticleState& state, int threads);

  // Every candidate pair, in contact or not (the contact Model computes over these).
  std::vector<ContactPair>& candidates() { return candidates_; }
  const std::vector<ContactPair>& candidates() const { return candidates_; }
  // Per particle, the indices into candidates() of its pairs, ascending (for the deterministic sums).
  const std::vector<std::uint32_t>& incident_start() const { return incident_start_; }
  const std::vector<std::uint32_t>& incident() const { return incident_; }

  // The pairs in contact (overlap > 0), in (i, j) order; built on demand after the forces changed.
  const std::vector<ContactPair>& pairs() const;
  void forces_changed() { active_valid_ = false; }

  // For restart: the pairs in contact with their histories; the next update searches afresh.
  void restore(std::vector<ContactPair> pairs, std::size_t particle_count);

  // How often the candidates were searched again, and the wall time it took (bench/bench_dem shows the
  // share of the step).
  struct RebuildStats {
    std::uint64_t rebuilds = 0;
    double seconds = 0;
  };
  const RebuildStats& rebuild_stats() const { return stats_; }

private:
  void rebuild(const ParticleState& state, int threads);
  void rebuild_incidence(std::size_t particle_count);
  std::vector<ContactPair> candidates_, next_;
  std::vector<std::uint32_t> incident_start_, incident_, fill_;
  std::vector<std::vector<std::uint32_t>> scratch_;
  std::vector<Vec2> searched_at_;
  double skin_ = 0;
  bool force_rebuild_ = true;
  CellGrid grid_;
  mutable std::vector<ContactPair> active_;
  mutable bool active_valid_ = false;
  RebuildStats stats_;
};

}  // namespace vac::dem
