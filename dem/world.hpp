#pragma once
// What every Model sees: the particles, their contacts and the clock. Figures that belong to one Model
// (the prestress, the reactions) live in that Model and reach consumers through its report.
#include <cstddef>
#include <cstdint>

#include "dem/contact_list.hpp"
#include "dem/particle_state.hpp"

namespace vac::dem {

// Bodies a Model brought after the scene's particles: a bead chain's beads, [first, first + count), in
// order along a closed chain. The contact Model gives their contacts the chain's own friction and skips
// pairs of beads at most `joined_neighbours` apart along the chain (joined by the chain's springs, and
// overlapping or touching at rest).
struct ChainBodies {
  std::size_t first = 0, count = 0;
  std::size_t joined_neighbours = 1;
  double friction = 0;  // mu of bead contacts
  bool contains(std::size_t i) const { return i >= first && i < first + count; }
  // i < j, both beads: joined when their distance along the closed chain is at most joined_neighbours.
  bool joined(std::size_t i, std::size_t j) const {
    const std::size_t d = j - i;
    return d <= joined_neighbours || count - d <= joined_neighbours;
  }
};

struct World {
  ParticleState particles;
  ChainBodies chain;
  ContactList contacts;
  double time = 0;       // s
  double time_step = 0;  // s
  // s since the state of the last force evaluation: the time over which the contacts' tangential springs
  // advance. 0 at the first evaluation of a run, whose springs are the state's own (LAMMPS' setup does
  // not advance its shear history either); the step's dt after every drift.
  double elapsed = 0;
  std::uint64_t step = 0;
  int threads = 1;
};

}  // namespace vac::dem
