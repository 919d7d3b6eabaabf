#pragma once
// The restart state of a run: every number that the next step reads, in hexadecimal floating point
// (exact), so a run restarted from it continues bit-identically to the uninterrupted run: positions,
// velocities, angles, the forces of the last evaluation (the next half kick uses them), the contact
// pairs with their tangential springs, the cached prestress, the skin radius, the clock and FIRE.
#include <filesystem>

#include "dem/simulation.hpp"

namespace vac::dem {

void write_restart(const std::filesystem::path& file, const Simulation& sim);

// Overwrites the simulation's state with the file's. The simulation must come from the same scene
// (same particle count); throws InputError naming the file and line otherwise.
void read_restart(const std::filesystem::path& file, Simulation& sim);

}  // namespace vac::dem
