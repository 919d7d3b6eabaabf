#pragma once
// Contacts between overlapping disks, found on a cell grid every step, with the tangential spring of
// each pair carried over from the previous step (Coulomb friction needs that history).
//
// Pairs are kept sorted by (i, j), i < j, so carrying history is a linear merge, and every loop over
// them has one order whatever the thread count.
#include <cstdint>
#include <vector>

#include "analytic/vec2.hpp"
#include "dem/particle_state.hpp"

namespace vac::dem {

struct ContactPair {
  std::uint32_t i = 0, j = 0;
  Vec2 tangential_spring;  // mm, the elastic tangential displacement (history)
  Vec2 normal;             // unit, from i to j
  double overlap = 0;      // mm
  double normal_force = 0;  // N/mm, elastic + viscous, compression positive
  Vec2 force_on_j;         // N/mm, total (normal + tangential); i gets the opposite
  double torque_on_i = 0, torque_on_j = 0;  // N mm/mm, from the tangential force
};

class ContactList {
public:
  // Rebuilds the list of overlapping pairs from positions; pairs already in contact keep their spring.
  void update(const ParticleState& state, int threads);

  std::vector<ContactPair>& pairs() { return pairs_; }
  const std::vector<ContactPair>& pairs() const { return pairs_; }
  // Per particle, the indices into pairs() of its contacts, ascending (for the deterministic sums).
  const std::vector<std::uint32_t>& incident_start() const { return incident_start_; }
  const std::vector<std::uint32_t>& incident() const { return incident_; }

  // For restart: replace the pairs wholesale (histories included) and rebuild the incidence.
  void restore(std::vector<ContactPair> pairs, std::size_t particle_count);

private:
  void rebuild_incidence(std::size_t particle_count);
  std::vector<ContactPair> pairs_;
  std::vector<std::uint32_t> incident_start_, incident_;
  std::vector<std::vector<std::uint32_t>> scratch_;
};

}  // namespace vac::dem
