#pragma once
// How a run is driven: relaxation, step budget, time step and its safety factor, the residual criterion
// and the health limits. Plain data, part of a scene's spec; `docs/scenes.md` documents every field.
#include <cmath>
#include <cstdint>

namespace vac::dem {

// Bounds on what a scene may ask for, checked before anything is allocated.
inline constexpr long long max_run_steps = 1000000000000LL;  // 1e12 steps
inline constexpr long long max_threads = 1024;

enum class Relaxation { none, damped, fire };

struct RunControls {
  std::uint64_t max_steps = 200000;
  double time_step_s = 0;         // 0: automatic
  double time_step_safety = 0.1;  // fraction of the stability limit
  bool force_time_step = false;   // run a scene's time step even above the stability limit
  Relaxation relaxation = Relaxation::fire;
  double tolerance = 1e-6;                // on max and mean unbalanced force / mean contact force
  std::uint64_t residual_interval = 10;   // steps between residual checks
  double runaway_overlap_fraction = 0.5;  // of the smaller radius
  int threads = 0;                        // 0: all cores
};

// The unbalanced force over the free degrees of freedom, relative to the mean contact force; and the
// unbalanced torque over the particle's radius (a force: the tangential force at the rim that would
// balance it), relative to the same. A relaxed state has both small.
struct Residual {
  double max_relative = INFINITY, mean_relative = INFINITY;
  double max_torque_relative = INFINITY, mean_torque_relative = INFINITY;
  double mean_contact_force = 0;  // N/mm

  bool within(double tolerance) const {
    return max_relative <= tolerance && mean_relative <= tolerance && max_torque_relative <= tolerance &&
           mean_torque_relative <= tolerance;
  }
};

struct RunReport {
  std::uint64_t steps = 0;  // of this run
  double wall_seconds = 0;
  Residual residual;
  bool converged = false;
  bool interrupted = false;  // stopped on request (a signal) at the end of a step
};

}  // namespace vac::dem
