#pragma once
// A run that has gone wrong: it blew up (NaN), a contact ran away, the time step became unstable, or a
// Model could no longer evaluate. It is bad input (the scene asked for it) and names the step.
#include "core/input_error.hpp"

namespace vac::dem {

class SimulationError : public InputError {
public:
  using InputError::InputError;
};

}  // namespace vac::dem
