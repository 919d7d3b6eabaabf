#pragma once
// What every Model sees: the particles, their contacts, the clock, and the figures Models report.
#include <cstdint>
#include <string>
#include <vector>

#include "dem/contact_list.hpp"
#include "dem/particle_state.hpp"

namespace vac::dem {

struct World {
  ParticleState particles;
  ContactList contacts;
  double time = 0;          // s
  double time_step = 0;     // s
  std::uint64_t step = 0;
  int threads = 1;
  // Filled by the Models for outputs and checks.
  std::vector<Vec2> prestress;      // N/mm, the atmospheric pressure Model's force on each particle
  std::vector<double> prestress_torque;  // N mm/mm
  double skin_radius = 0;           // mm, of the last skin update
  double skin_length = 0;           // mm
  double stiffest_contact = 0;      // N/mm per mm, the largest normal tangent stiffness this step
  double largest_overlap_fraction = 0;  // max overlap / smaller radius
  std::vector<Vec2> reaction;       // N/mm, support reactions
};

}  // namespace vac::dem
