#include "dem/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

namespace vac::dem {
namespace {

constexpr double fire_f_inc = 1.1, fire_f_dec = 0.5, fire_alpha_start = 0.1, fire_f_alpha = 0.99;
constexpr std::uint64_t fire_n_min = 5;

}  // namespace

int automatic_threads(std::size_t particles, int cores) {
  return static_cast<int>(
      std::clamp<std::size_t>(particles / particles_per_thread, 1, static_cast<std::size_t>(std::max(cores, 1))));
}

Simulation::Simulation(World world, std::vector<std::unique_ptr<Model>> models, RunControls controls)
    : world_(std::move(world)), models_(std::move(models)), controls_(controls) {
  for (auto& m : models_) m->add_bodies(world_);
  world_.threads =
      controls_.threads > 0 ? controls_.threads : automatic_threads(world_.particles.size(), omp_get_num_procs());
  for (auto& m : models_) m->initialise(world_);
  take_inverse_masses();
  double scale = 0;
  for (const auto& m : models_) scale = std::max(scale, m->force_scale(world_));
  double critical = INFINITY;
  for (const auto& m : models_) critical = std::min(critical, m->critical_time_step(world_, scale));
  expected_critical_ = critical;
  const double automatic = std::isfinite(critical) ? controls_.time_step_safety * critical : 1e-6;
  if (controls_.time_step_s > 0) {
    if (controls_.time_step_s > critical && !controls_.force_time_step)
      throw InputError("run.time_step_s = " + format_number(controls_.time_step_s) + " s is above the stable limit " +
                       format_number(critical) +
                       " s of the stiffest expected contact (set run.force_time_step = true to run it anyway)");
    world_.time_step = controls_.time_step_s;
  } else {
    world_.time_step = automatic;
  }
  initial_time_step_ = world_.time_step;
  fire_.time_step = world_.time_step;
  fire_.alpha = fire_alpha_start;
  world_.elapsed = 0;
  compute_forces(false);  // forces at t = 0, for the first half kick, on the springs as given
}

void Simulation::take_inverse_masses() {
  const ParticleState& s = world_.particles;
  inverse_mass_.resize(s.size());
  inverse_inertia_.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    inverse_mass_[i] = 1.0 / s.mass[i], inverse_inertia_[i] = 1.0 / s.inertia[i];
}

void Simulation::add_model(std::unique_ptr<Model> model) {
  model->initialise(world_);
  models_.push_back(std::move(model));
}

void Simulation::compute_forces(bool zeroed) {
  ParticleState& s = world_.particles;
  if (!zeroed) {
    std::fill(s.force.begin(), s.force.end(), Vec2{});
    std::fill(s.torque.begin(), s.torque.end(), 0.0);
  }
  // A Model that cannot evaluate (a skin that no longer closes around particles that flew apart) stops
  // the run, naming the step and the Model.
  auto run_stage = [&](ModelStage stage) {
    for (auto& m : models_) {
      if (m->stage() != stage) continue;
      try {
        m->add_forces(world_);
      } catch (const SimulationError&) {
        throw;
      } catch (const InputError& e) {
        // A Model that fails because the particles flew apart reports the blow-up, not its symptom.
        std::string cause;
        for (std::size_t i = 0; i < s.size() && cause.empty(); ++i)
          if (!std::isfinite(s.position[i].x) || !std::isfinite(s.position[i].y))
            cause = "particle " + std::to_string(i) + " has a non-finite position";
        const double critical = std::min(current_critical_time_step(), expected_critical_);
        if (cause.empty() && world_.time_step > critical)
          cause = "the time step " + format_number(world_.time_step) + " s is above the stable " +
                  format_number(critical) + " s";
        throw SimulationError("step " + std::to_string(world_.step) + ": " +
                              (cause.empty() ? "" : "the run blew up (" + cause + "), and ") + "the " + m->name() +
                              " Model failed: " + e.what());
      }
    }
  };
  // Only where the run tests it: a full pass over the particles, and the pair loop's sums of the normal
  // forces, that no other stage needs.
  const bool residual_step = world_.step % controls_.residual_interval == 0;
  world_.sum_normal_forces = residual_step;
  run_stage(ModelStage::force);
  run_stage(ModelStage::support);
  world_.sum_normal_forces = false;
  if (residual_step) measure_residual();
  run_stage(ModelStage::damping);
}

namespace {

// The residual's sums over fixed chunks: independent of the thread count, so a run's residual (and the
// step at which it relaxes) is too, while its particles and contacts are measured in parallel.
constexpr std::size_t residual_chunk = 1024;

std::size_t chunk_count(std::size_t n) { return (n + residual_chunk - 1) / residual_chunk; }

UnbalancedSums unbalanced_chunk(const ParticleState& s, std::size_t begin, std::size_t end) {
  UnbalancedSums u;
  for (std::size_t i = begin; i < end; ++i) {
    if (!(s.constraint[i] & hold_rotation)) {
      const double t = std::fabs(s.torque[i]) / s.radius[i];
      u.max_torque = std::max(u.max_torque, t);
      u.sum_torque += t;
      ++u.turning;
    }
    if ((s.constraint[i] & (hold_x | hold_y)) == (hold_x | hold_y)) continue;
    const double f = norm(s.force[i]);
    u.max_force = std::max(u.max_force, f);
    u.sum_force += f;
    ++u.free;
  }
  return u;
}

}  // namespace

UnbalancedSums unbalanced_sums(const ParticleState& s, int threads) {
  const std::size_t chunks = chunk_count(s.size());
  std::vector<UnbalancedSums> part(chunks);
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1 && chunks > 1)
  for (long c = 0; c < static_cast<long>(chunks); ++c) {
    const std::size_t begin = static_cast<std::size_t>(c) * residual_chunk;
    part[static_cast<std::size_t>(c)] = unbalanced_chunk(s, begin, std::min(s.size(), begin + residual_chunk));
  }
  UnbalancedSums u;
  for (const UnbalancedSums& p : part) {
    u.max_force = std::max(u.max_force, p.max_force), u.max_torque = std::max(u.max_torque, p.max_torque);
    u.sum_force += p.sum_force, u.sum_torque += p.sum_torque;
    u.free += p.free, u.turning += p.turning;
  }
  return u;
}

Residual residual_of(const UnbalancedSums& u, double mean_contact_force) {
  Residual r;
  r.mean_contact_force = mean_contact_force;
  const double scale = mean_contact_force > 0 ? mean_contact_force : 1.0;
  r.max_relative = u.max_force / scale;
  r.mean_relative = u.free ? u.sum_force / static_cast<double>(u.free) / scale : 0.0;
  r.max_torque_relative = u.max_torque / scale;
  r.mean_torque_relative = u.turning ? u.sum_torque / static_cast<double>(u.turning) / scale : 0.0;
  return r;
}

void Simulation::measure_residual() {
  residual_ = residual_of(unbalanced_sums(world_.particles, world_.threads), world_.contacts.mean_normal_force());
}

double Simulation::current_critical_time_step() const {
  double critical = INFINITY;
  for (const auto& m : models_) critical = std::min(critical, m->current_critical_time_step(world_));
  return critical;
}

namespace {

// The sum first (one test a particle; any non-finite term makes it non-finite), the terms one by one
// only where it is not (finite terms whose sum overflows are finite).
bool finite_state(Vec2 x, Vec2 f) {
  return std::isfinite(x.x + x.y + f.x + f.y) ||
         (std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(f.x) && std::isfinite(f.y));
}

// One body's half kick on values: v += h F/m and omega += h tau/I (h = dt/2), or zero where it is held.
inline void half_kick(std::uint8_t c, Vec2 f, double t, double to_v, double to_w, double h, Vec2& v, double& w) {
  v.x = c & hold_x ? 0.0 : v.x + h * f.x * to_v;
  v.y = c & hold_y ? 0.0 : v.y + h * f.y * to_v;
  w = c & hold_rotation ? 0.0 : w + h * t * to_w;
}

// The half kick of body i, in the state's arrays.
struct HalfKick {
  Vec2* v;
  double* w;
  Vec2* f;  // read by the kick; the first pass clears it after
  double* torque;
  const double* inverse_m;
  const double* inverse_inertia;
  const std::uint8_t* constraint;
  double h;
  void operator()(long i) const {
    Vec2 vi = v[i];
    double wi = w[i];
    half_kick(constraint[i], f[i], torque[i], inverse_m[i], inverse_inertia[i], h, vi, wi);
    v[i] = vi, w[i] = wi;
  }
};

struct FirstPassResult {
  bool moved;             // a particle beyond half the Verlet skin from where the candidates were searched
  long first_non_finite;  // the pending kick's state: the first particle not finite, or n
};

// The step's first pass: [the previous step's pending second half kick and its finite check,] the half
// kick, the drift, the clearing of the forces and the Verlet displacement check. One loop for each case,
// so the common one carries no test of the pending kick.
struct FirstPass {
  HalfKick kick;
  Vec2* x;
  double* angle;
  const Vec2* then;  // positions at the last search; nullptr: no check
  double limit, dt;
  long n;
  int threads;
  template <bool Pending>
  FirstPassResult run() const {
    bool moved = false;
    long first_non_finite = n;
    // Locals, not members: the stores below could alias a member double, which would then be reloaded
    // at every particle.
    const HalfKick k = kick;
    Vec2* const position = x;
    double* const turned = angle;
    const Vec2* const searched = then;
    const double skin_limit = limit, step = dt;
    Vec2* const velocity = k.v;
    double* const spin = k.w;
    Vec2* const force = k.f;
    double* const torque = k.torque;
    const double* const inverse_m = k.inverse_m;
    const double* const inverse_inertia = k.inverse_inertia;
    const std::uint8_t* const constraint = k.constraint;
    const double h = k.h;
// clang-format off (it breaks an OpenMP clause list at its colons)
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1) reduction(||       \
                                                                                          : moved) \
    reduction(min                                                                                  \
              : first_non_finite)
    // clang-format on
    for (long i = 0; i < n; ++i) {
      // The kicks on locals: through HalfKick, every store to a velocity made the compiler reload the
      // kick's members, and the two kicks went through memory in between.
      const std::uint8_t c = constraint[i];
      const Vec2 f = force[i];
      const double t = torque[i], to_v = inverse_m[i], to_w = inverse_inertia[i];
      Vec2 v = velocity[i];
      double w = spin[i];
      Vec2 at = position[i];
      if constexpr (Pending) {
        first_non_finite = finite_state(at, f) ? first_non_finite : std::min(first_non_finite, i);
        half_kick(c, f, t, to_v, to_w, h, v, w);
      }
      half_kick(c, f, t, to_v, to_w, h, v, w);
      velocity[i] = v;
      spin[i] = w;
      at += step * v;
      position[i] = at;
      turned[i] += step * w;
      force[i] = {};
      torque[i] = 0;
      if (searched) {
        const Vec2 d = at - searched[i];
        moved |= d.x * d.x + d.y * d.y > skin_limit;
      }
    }
    return {moved, first_non_finite};
  }
};

}  // namespace

void Simulation::throw_non_finite(long particle) const {
  throw SimulationError("step " + std::to_string(world_.step) + ": particle " + std::to_string(particle) +
                        " has a non-finite position or force (NaN): the run blew up");
}

void Simulation::check_models_health() const {
  for (const auto& m : models_) m->check_health(world_, controls_);
  const double critical = current_critical_time_step();
  if (!controls_.force_time_step && world_.time_step > critical)
    throw SimulationError("step " + std::to_string(world_.step) + ": time step " + format_number(world_.time_step) +
                          " s is too large for the contacts: the stiffest needs at most " + format_number(critical) +
                          " s");
}

void Simulation::fire_mix() {
  ParticleState& s = world_.particles;
  // The power counts rotations too, and the mixing turns each kind of velocity towards its own force
  // with its own scale, |v|/|F| for translations and |w|/|tau| for rotations (mm/s per N/mm, rad/s per
  // N mm/mm): one shared scale would mix incommensurable units.
  double power = 0, v2 = 0, f2 = 0, w2 = 0, t2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    power += dot(s.force[i], s.velocity[i]) + s.torque[i] * s.angular_velocity[i];
    v2 += dot(s.velocity[i], s.velocity[i]);
    f2 += dot(s.force[i], s.force[i]);
    w2 += s.angular_velocity[i] * s.angular_velocity[i];
    t2 += s.torque[i] * s.torque[i];
  }
  if (power > 0) {
    const double mix = f2 > 0 ? fire_.alpha * std::sqrt(v2 / f2) : 0.0;
    const double mix_rotation = t2 > 0 ? fire_.alpha * std::sqrt(w2 / t2) : 0.0;
    // Each body on its own, so in parallel (the sums above keep one order: a parallel reduction's would
    // depend on the thread count).
    const double keep = 1 - fire_.alpha;
    const long n = static_cast<long>(s.size());
    Vec2* velocity = s.velocity.data();
    double* angular_velocity = s.angular_velocity.data();
    const Vec2* force = s.force.data();
    const double* torque = s.torque.data();
#pragma omp parallel for schedule(static) num_threads(world_.threads) if (world_.threads > 1)
    for (long i = 0; i < n; ++i) {
      velocity[i] = keep * velocity[i] + mix * force[i];
      angular_velocity[i] = keep * angular_velocity[i] + mix_rotation * torque[i];
    }
    if (++fire_.positive_steps > fire_n_min) {
      const double critical = current_critical_time_step();
      const double cap = std::min(10 * initial_time_step_, std::isfinite(critical) ? 0.5 * critical : INFINITY);
      fire_.time_step = std::min(fire_.time_step * fire_f_inc, std::max(cap, initial_time_step_));
      fire_.alpha *= fire_f_alpha;
    }
  } else {
    fire_.time_step *= fire_f_dec;
    fire_.alpha = fire_alpha_start;
    fire_.positive_steps = 0;
    std::fill(s.velocity.begin(), s.velocity.end(), Vec2{});
    std::fill(s.angular_velocity.begin(), s.angular_velocity.end(), 0.0);
  }
  world_.time_step = fire_.time_step;
}

// Velocity Verlet in two fused passes over the particles, each in parallel (every particle on its own,
// so the thread count changes nothing): the half kick, the drift and the clearing of the force the kick
// used; then, after the forces, the second half kick with the check that every position and force is
// finite (the particle named only when one is not). Inside run() the second pass may ride in the next
// step's first (simulation.hpp, advance).
void Simulation::step() {
  advance(true);
  finish_kick();
}

void Simulation::advance(bool record_pair_forces) {
  ParticleState& s = world_.particles;
  const double dt = world_.time_step;
  const long n = static_cast<long>(s.size());
  if (inverse_mass_.size() != s.size()) take_inverse_masses();
  const HalfKick kick{s.velocity.data(),    s.angular_velocity.data(), s.force.data(),      s.torque.data(),
                      inverse_mass_.data(), inverse_inertia_.data(),   s.constraint.data(), 0.5 * dt};
  // The contact list's displacement check rides in this pass too (dem/contact_list.hpp).
  const std::vector<Vec2>& searched = world_.contacts.searched_at();
  const FirstPass pass{kick,
                       s.position.data(),
                       s.angle.data(),
                       searched.size() == s.size() ? searched.data() : nullptr,
                       world_.contacts.half_skin_squared(),
                       dt,
                       n,
                       world_.threads};
  const FirstPassResult result = kick_pending_ ? pass.run<true>() : pass.run<false>();
  kick_pending_ = false;
  if (result.first_non_finite < n) throw_non_finite(result.first_non_finite);  // the previous step's state
  if (pass.then) world_.contacts.displacements_checked(result.moved);
  world_.time += dt;
  world_.elapsed = dt;
  ++world_.step;
  world_.record_pair_forces = record_pair_forces;
  compute_forces(true);
  world_.record_pair_forces = true;
  kick_pending_ = true;
  check_models_health();
}

void Simulation::finish_kick() {
  if (!kick_pending_) return;
  ParticleState& s = world_.particles;
  const double h = 0.5 * world_.time_step;
  const long n = static_cast<long>(s.size());
  const Vec2* x = s.position.data();
  const HalfKick kick{s.velocity.data(),    s.angular_velocity.data(), s.force.data(),      s.torque.data(),
                      inverse_mass_.data(), inverse_inertia_.data(),   s.constraint.data(), h};
  long first_non_finite = n;
// clang-format off (it breaks an OpenMP clause list at its colons)
#pragma omp parallel for schedule(static) num_threads(world_.threads) if (world_.threads > 1) \
    reduction(min                                                                             \
              : first_non_finite)
  // clang-format on
  for (long i = 0; i < n; ++i) {
    kick(i);
    if (!finite_state(x[i], kick.f[i])) first_non_finite = std::min(first_non_finite, i);
  }
  kick_pending_ = false;
  if (first_non_finite < n) throw_non_finite(first_non_finite);
  if (controls_.relaxation == Relaxation::fire) fire_mix();
}

RunReport Simulation::run(const std::function<bool(const Simulation&)>& on_step,
                          const std::function<bool(std::uint64_t)>& reads_state_after) {
  const auto start = std::chrono::steady_clock::now();
  RunReport report;
  const std::uint64_t first = world_.step;
  // FIRE mixes the synchronous velocities every step; an observer may read them after any step unless
  // it says after which.
  const bool may_defer = controls_.relaxation == Relaxation::none;
  while (world_.step - first < controls_.max_steps) {
    const std::uint64_t next = world_.step + 1;
    const bool observed = on_step && (!reads_state_after || reads_state_after(next));
    advance(!may_defer || observed || next - first == controls_.max_steps);
    if (!may_defer || observed) finish_kick();
    if (on_step && !on_step(*this)) {
      report.interrupted = true;
      // Stopped where the pair forces were not recorded: one whole step more, so that the state the run
      // leaves has every figure of its last step.
      if (!world_.contacts.forces_recorded()) step();
      break;
    }
    if (controls_.relaxation != Relaxation::none && world_.step % controls_.residual_interval == 0 &&
        residual_.within(controls_.tolerance)) {
      report.converged = true;
      break;
    }
  }
  finish_kick();
  report.steps = world_.step - first;
  report.residual = residual_;
  report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace vac::dem
