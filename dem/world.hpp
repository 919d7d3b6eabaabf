#pragma once
// What every Model sees: the particles, their contacts and the clock. Figures that belong to one Model
// (the prestress, the reactions) live in that Model and reach consumers through its report.
#include <cstddef>
#include <cstdint>

#include "dem/chain_bodies.hpp"
#include "dem/contact_list.hpp"
#include "dem/particle_state.hpp"

namespace vac::dem {

template <class S>
struct BasicWorld {
  using Space = S;
  BasicParticleState<S> particles;
  ChainBodies chain;  // a 2D bead chain's beads (none in 3D)
  BasicContactList<S> contacts;
  double time = 0;       // s
  double time_step = 0;  // s
  // s since the state of the last force evaluation: the time over which the contacts' tangential springs
  // advance. 0 at the first evaluation of a run, whose springs are the state's own (LAMMPS' setup does
  // not advance its shear history either); the step's dt after every drift.
  double elapsed = 0;
  std::uint64_t step = 0;
  int threads = 1;
  // Whether this step's force evaluation writes every contact pair's normal and tangential force (16 B
  // a pair written, of about 64 B a pair the step streams). Simulation::run clears it on steps after
  // which no one reads them; every other step records.
  bool record_pair_forces = true;
  // Whether it sums each block's positive normal forces (ContactList::mean_normal_force): on the
  // residual's steps, which need only that mean.
  bool sum_normal_forces = false;

  // The pairs in contact at the last force evaluation, with their forces (ContactList::pairs).
  const std::vector<BasicContactPair<S>>& contact_pairs() const { return contacts.pairs(particles); }
};

using World = BasicWorld<Planar>;
using World3D = BasicWorld<Spatial>;

}  // namespace vac::dem
