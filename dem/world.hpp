#pragma once
// What every Model sees: the particles, their contacts and the clock. Figures that belong to one Model
// (the prestress, the reactions) live in that Model and reach consumers through its report.
#include <cstdint>

#include "dem/contact_list.hpp"
#include "dem/particle_state.hpp"

namespace vac::dem {

struct World {
  ParticleState particles;
  ContactList contacts;
  double time = 0;       // s
  double time_step = 0;  // s
  std::uint64_t step = 0;
  int threads = 1;
};

}  // namespace vac::dem
