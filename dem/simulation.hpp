#pragma once
// One DEM run of the native engine: velocity Verlet over the scene's Models, with quasi-static
// relaxation (damped dynamics or FIRE) until the unbalanced force is small, and the checks that stop a
// run that has gone wrong.
//
// The step, in stages: half kick (v += dt/2 F/m), drift (x += dt v), forces (force Models in scene
// order, then supports, then damping), residual, half kick, health checks, FIRE mixing.
//
// Residual: over the free degrees of freedom, the largest and the mean |net force| (before damping),
// and the largest and the mean |net torque| / r over the particles free to turn, each divided by the
// mean contact force, measured every `residual_interval` steps. Relaxed when all four are at most
// `tolerance`: a frictional state whose forces balance but whose particles still turn is not relaxed.
//
// Time step: dt = safety x the smallest critical time step any Model reports before the run (the
// contact Model's: 2 / omega of the stiffest contact expected). Velocity Verlet is stable for
// omega dt < 2; every step checks that against the Models' current bounds and stops the run unless the
// scene forces its time step. With no bound at all (no contact Model) dt = 1e-6 s.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "dem/model.hpp"
#include "dem/run_controls.hpp"
#include "dem/simulation_error.hpp"

namespace vac::dem {

// threads = 0 in a scene: one thread per `particles_per_thread` particles, at most the cores. Below 2048
// disks the pairs are one or two blocks of the contact list (dem/contact_list.hpp), which one thread sums,
// so a second thread only pays from a few thousand disks (docs/performance.md, "Threads").
inline constexpr std::size_t particles_per_thread = 2000;
int automatic_threads(std::size_t particles, int cores);

// The residual's numerators over the free degrees of freedom (the header's definition), and the
// Residual they give over a mean contact force; both engines measure it so.
struct UnbalancedSums {
  double max_force = 0, sum_force = 0, max_torque = 0, sum_torque = 0;  // |F| N/mm, |tau|/r N/mm
  std::size_t free = 0, turning = 0;  // particles not held in x and y; not held in rotation
};
// Summed over fixed chunks of particles, the chunks' sums added in order: the same figures on any
// number of `threads` (up to 4096 particles, the plain sum in index order).
template <class S>
UnbalancedSums unbalanced_sums(const BasicParticleState<S>& particles, int threads = 1);
Residual residual_of(const UnbalancedSums& sums, double mean_contact_force);

// FIRE, with the defaults of Bitzek et al. (2006): N_min 5, f_inc 1.1, f_dec 0.5, alpha_start 0.1,
// f_alpha 0.99, dt_max 10 dt_0 (capped at half the stability limit).
struct FireState {
  double time_step = 0, alpha = 0.1;
  std::uint64_t positive_steps = 0;
};

// Templated on the dimension (dem/space.hpp); instantiated for Planar (Simulation) and Spatial
// (Simulation3D) in simulation.cpp.
template <class S>
class BasicSimulation {
public:
  using World = BasicWorld<S>;
  using Model = BasicModel<S>;
  BasicSimulation(World world, std::vector<std::unique_ptr<Model>> models, RunControls controls);

  // Runs until relaxed (or max_steps; with relaxation none, exactly max_steps). `on_step` is called
  // after every step; it returns false to stop the run there (an interrupt). `reads_state_after(step)`
  // says whether on_step reads the velocities, the forces or the contact pairs after that step; empty:
  // after every step. Between such steps a run without relaxation leaves each step's second half kick
  // to the next step's first pass (below) and does not record the pairs' forces;
  // run() returns with every kick done and the last step's pair forces recorded.
  RunReport run(const std::function<bool(const BasicSimulation&)>& on_step = {},
                const std::function<bool(std::uint64_t)>& reads_state_after = {});
  // One whole step: the state is synchronous when it returns.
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
  const std::vector<std::unique_ptr<Model>>& models() const { return models_; }
  std::vector<std::unique_ptr<Model>>& models() { return models_; }
  // A Model joining a running scene (a protocol's new support); it is initialised at once.
  void add_model(std::unique_ptr<Model> model);

private:
  // The step without its second half kick: the kick is left pending, and the next advance applies it
  // in its first pass, with the same operations in the same order (so the results are bit for bit
  // those of whole steps), checking there that the previous step's positions and forces are finite
  // (the error names that step). That spares a pass over the particles per step (about a sixth of the
  // bytes a step streams); it needs no observer of the velocities in between (FIRE is one).
  // record_pair_forces: this step's evaluation writes every pair's forces (World::record_pair_forces);
  // the residual's steps need only their mean (World::sum_normal_forces).
  void advance(bool record_pair_forces);
  void finish_kick();  // the pending second half kick, the finite check, and FIRE's mixing
  bool kick_pending_ = false;
  void compute_forces(bool zeroed);  // zeroed: the forces and torques are cleared already
  void measure_residual();
  [[noreturn]] void throw_non_finite(long particle) const;  // its position or force is not finite
  void check_models_health();  // each Model's own checks, and the time step against the contacts
  double current_critical_time_step() const;
  void fire_mix();

  World world_;
  std::vector<std::unique_ptr<Model>> models_;
  RunControls controls_;
  Residual residual_;
  FireState fire_;
  double initial_time_step_ = 0;
  // 1/m and 1/I per body (the kicks multiply instead of dividing: six divisions a particle-step less).
  // Taken once the bodies are all there; masses and inertias do not change during a run.
  std::vector<double> inverse_mass_, inverse_inertia_;
  void take_inverse_masses();
  double expected_critical_ = INFINITY;  // s, the Models' bound before the run
};

using Simulation = BasicSimulation<Planar>;
using Simulation3D = BasicSimulation<Spatial>;
extern template class BasicSimulation<Planar>;
extern template class BasicSimulation<Spatial>;

}  // namespace vac::dem
