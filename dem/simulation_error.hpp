#pragma once
// A run that has gone wrong: it blew up (NaN), a contact ran away, the time step became unstable, or a
// Model could no longer evaluate. It is bad input (the scene asked for it) and names the step.
#include <cstdint>
#include <string>

#include "core/input_error.hpp"
#include "core/number_format.hpp"

namespace vac::dem {

class SimulationError : public InputError {
public:
  using InputError::InputError;
};

// The runaway-overlap check of every contact law and engine: the deepest overlap over the smaller radius
// against run.runaway_overlap_fraction.
inline void check_runaway_overlap(double deepest_fraction, std::uint64_t step, double limit) {
  if (deepest_fraction > limit)
    throw SimulationError("step " + std::to_string(step) + ": runaway overlap: a contact overlaps by " +
                          format_number(deepest_fraction) + " of the smaller radius (limit " + format_number(limit) +
                          "); the contacts are too soft for the loads, or the time step too large");
}

}  // namespace vac::dem
