#pragma once
// One DEM run: velocity Verlet over the scene's Models, with quasi-static relaxation (damped dynamics
// or FIRE) until the unbalanced force is small, and the checks that stop a run that has gone wrong.
//
// The step, in stages: half kick (v += dt/2 F/m), drift (x += dt v), forces (force Models in scene
// order, then supports, then damping), residual, half kick, FIRE mixing.
//
// Residual: over the free degrees of freedom, the largest and the mean |net force| (before damping),
// each divided by the mean contact force, measured every `residual_interval` steps. Relaxed when both
// are at most `tolerance`.
//
// Time step: dt = safety * 2 / omega, omega = sqrt(2 k / m_min) for the stiffest contact expected: the
// law's tangent stiffness at 10x the largest force any Model applies (contacts in a network carry
// several times the skin force). Velocity Verlet is stable for omega dt < 2; every step checks that
// with the stiffest actual contact and stops the run unless the scene forces its time step.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/contact_force.hpp"
#include "dem/model.hpp"

namespace vac::dem {

class SimulationError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

enum class Relaxation { none, damped, fire };

struct RunControls {
  std::uint64_t max_steps = 200000;
  double time_step_s = 0;            // 0: automatic
  double time_step_safety = 0.1;
  bool force_time_step = false;      // run a scene's time step even above the stability limit
  Relaxation relaxation = Relaxation::fire;
  double tolerance = 1e-6;           // on max and mean unbalanced force / mean contact force
  std::uint64_t residual_interval = 10;  // steps between residual checks
  double runaway_overlap_fraction = 0.5;  // of the smaller radius
  int threads = 0;                   // 0: all cores
};

// FIRE, with the defaults of Bitzek et al. (2006): N_min 5, f_inc 1.1, f_dec 0.5, alpha_start 0.1,
// f_alpha 0.99, dt_max 10 dt_0 (capped at half the stability limit).
struct FireState {
  double time_step = 0, alpha = 0.1;
  std::uint64_t positive_steps = 0;
};

struct Residual {
  double max_relative = INFINITY, mean_relative = INFINITY;
  double mean_contact_force = 0;  // N/mm
};

struct RunReport {
  std::uint64_t steps = 0;
  double wall_seconds = 0;
  Residual residual;
  bool converged = false;
};

class Simulation {
public:
  Simulation(World world, std::vector<std::unique_ptr<Model>> models, RunControls controls,
             const ContactLawParameters* contact_law);

  // Runs until relaxed (or max_steps; with relaxation none, exactly max_steps). `on_step` is called
  // after every step (outputs, progress); it may throw to stop.
  RunReport run(const std::function<void(const Simulation&)>& on_step = {});
  void step();

  const World& world() const { return world_; }
  World& world() { return world_; }
  const RunControls& controls() const { return controls_; }
  const Residual& residual() const { return residual_; }
  const FireState& fire() const { return fire_; }
  double initial_time_step() const { return initial_time_step_; }
  // Restart: the integrator's own state.
  void restore_clock(const FireState& f, double initial_time_step, const Residual& r) {
    fire_ = f, initial_time_step_ = initial_time_step, residual_ = r;
  }
  double stable_time_step(double stiffness) const;  // 2 / omega for a contact of that stiffness
  const std::vector<std::unique_ptr<Model>>& models() const { return models_; }

private:
  void compute_forces();
  void measure_residual();
  void check_health() const;
  void fire_mix();

  World world_;
  std::vector<std::unique_ptr<Model>> models_;
  RunControls controls_;
  Residual residual_;
  FireState fire_;
  double initial_time_step_ = 0, min_mass_ = 0;
};

}  // namespace vac::dem
