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

bool finite_vector(Vec2 x) { return std::isfinite(x.x) && std::isfinite(x.y); }
bool finite_vector(Vec3 x) { return std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z); }

}  // namespace

int automatic_threads(std::size_t particles, int cores) {
  return static_cast<int>(
      std::clamp<std::size_t>(particles / particles_per_thread, 1, static_cast<std::size_t>(std::max(cores, 1))));
}

template <class S>
BasicSimulation<S>::BasicSimulation(World world, std::vector<std::unique_ptr<Model>> models, RunControls controls)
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

template <class S>
void BasicSimulation<S>::take_inverse_masses() {
  const auto& s = world_.particles;
  inverse_mass_.resize(s.size());
  inverse_inertia_.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    inverse_mass_[i] = 1.0 / s.mass[i], inverse_inertia_[i] = 1.0 / s.inertia[i];
}

template <class S>
void BasicSimulation<S>::add_model(std::unique_ptr<Model> model) {
  model->initialise(world_);
  models_.push_back(std::move(model));
}

template <class S>
void BasicSimulation<S>::compute_forces(bool zeroed) {
  auto& s = world_.particles;
  if (!zeroed) {
    std::fill(s.force.begin(), s.force.end(), typename S::Vector{});
    std::fill(s.torque.begin(), s.torque.end(), typename S::Spin{});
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
          if (!finite_vector(s.position[i])) cause = "particle " + std::to_string(i) + " has a non-finite position";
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

template <class S>
UnbalancedSums unbalanced_chunk(const BasicParticleState<S>& s, std::size_t begin, std::size_t end) {
  UnbalancedSums u;
  for (std::size_t i = begin; i < end; ++i) {
    if (!(s.constraint[i] & hold_rotation)) {
      const double t = spin_norm(s.torque[i]) / s.radius[i];
      u.max_torque = std::max(u.max_torque, t);
      u.sum_torque += t;
      ++u.turning;
    }
    if ((s.constraint[i] & hold_translation<S>) == hold_translation<S>) continue;
    const double f = norm(s.force[i]);
    u.max_force = std::max(u.max_force, f);
    u.sum_force += f;
    ++u.free;
  }
  return u;
}

}  // namespace

template <class S>
UnbalancedSums unbalanced_sums(const BasicParticleState<S>& s, int threads) {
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

template UnbalancedSums unbalanced_sums(const BasicParticleState<Planar>&, int);
template UnbalancedSums unbalanced_sums(const BasicParticleState<Spatial>&, int);

template <class S>
void BasicSimulation<S>::measure_residual() {
  residual_ = residual_of(unbalanced_sums(world_.particles, world_.threads), world_.contacts.mean_normal_force());
}

template <class S>
double BasicSimulation<S>::current_critical_time_step() const {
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

bool finite_state(Vec3 x, Vec3 f) {
  return std::isfinite(x.x + x.y + x.z + f.x + f.y + f.z) ||
         (std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) && std::isfinite(f.x) && std::isfinite(f.y) &&
          std::isfinite(f.z));
}

// One body's half kick on values: v += h F/m and omega += h tau/I (h = dt/2), or zero where it is held.
inline void half_kick(std::uint8_t c, Vec2 f, double t, double to_v, double to_w, double h, Vec2& v, double& w) {
  v.x = c & hold_x ? 0.0 : v.x + h * f.x * to_v;
  v.y = c & hold_y ? 0.0 : v.y + h * f.y * to_v;
  w = c & hold_rotation ? 0.0 : w + h * t * to_w;
}
inline void half_kick(std::uint8_t c, Vec3 f, Vec3 t, double to_v, double to_w, double h, Vec3& v, Vec3& w) {
  v.x = c & hold_x ? 0.0 : v.x + h * f.x * to_v;
  v.y = c & hold_y ? 0.0 : v.y + h * f.y * to_v;
  v.z = c & hold_z ? 0.0 : v.z + h * f.z * to_v;
  const bool held = c & hold_rotation;
  w.x = held ? 0.0 : w.x + h * t.x * to_w;
  w.y = held ? 0.0 : w.y + h * t.y * to_w;
  w.z = held ? 0.0 : w.z + h * t.z * to_w;
}

// The half kick of body i, in the state's arrays.
template <class S>
struct HalfKick {
  using Vector = typename S::Vector;
  using Spin = typename S::Spin;
  Vector* v;
  Spin* w;
  Vector* f;  // read by the kick; the first pass clears it after
  Spin* torque;
  const double* inverse_m;
  const double* inverse_inertia;
  const std::uint8_t* constraint;
  double h;
  void operator()(long i) const {
    Vector vi = v[i];
    Spin wi = w[i];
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
template <class S>
struct FirstPass {
  using Vector = typename S::Vector;
  using Spin = typename S::Spin;
  HalfKick<S> kick;
  Vector* x;
  double* angle;       // 2D only
  const Vector* then;  // positions at the last search; nullptr: no check
  double limit, dt;
  long n;
  int threads;
  template <bool Pending>
  FirstPassResult run() const {
    bool moved = false;
    long first_non_finite = n;
    // Locals, not members: the stores below could alias a member double, which would then be reloaded
    // at every particle.
    const HalfKick<S> k = kick;
    Vector* const position = x;
    double* const turned = angle;
    const Vector* const searched = then;
    const double skin_limit = limit, step = dt;
    Vector* const velocity = k.v;
    Spin* const spin = k.w;
    Vector* const force = k.f;
    Spin* const torque = k.torque;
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
      const Vector f = force[i];
      const Spin t = torque[i];
      const double to_v = inverse_m[i], to_w = inverse_inertia[i];
      Vector v = velocity[i];
      Spin w = spin[i];
      Vector at = position[i];
      if constexpr (Pending) {
        first_non_finite = finite_state(at, f) ? first_non_finite : std::min(first_non_finite, i);
        half_kick(c, f, t, to_v, to_w, h, v, w);
      }
      half_kick(c, f, t, to_v, to_w, h, v, w);
      velocity[i] = v;
      spin[i] = w;
      at += step * v;
      position[i] = at;
      if constexpr (S::dimension == 2) turned[i] += step * w;
      force[i] = {};
      torque[i] = {};
      if (searched) {
        const Vector d = at - searched[i];
        moved |= dot(d, d) > skin_limit;
      }
    }
    return {moved, first_non_finite};
  }
};

}  // namespace

template <class S>
void BasicSimulation<S>::throw_non_finite(long particle) const {
  throw SimulationError("step " + std::to_string(world_.step) + ": particle " + std::to_string(particle) +
                        " has a non-finite position or force (NaN): the run blew up");
}

template <class S>
void BasicSimulation<S>::check_models_health() {
  for (const auto& m : models_) m->check_health(world_, controls_);
  const double critical = current_critical_time_step();
  if (!controls_.force_time_step && world_.time_step > critical) {
    // FIRE grew its step while the contacts were soft (or not yet loaded: a packing that settles under
    // gravity starts with unloaded contacts, which bound nothing), and they have stiffened since: FIRE's
    // step is its own choice, not the scene's, so it falls back to the largest safe one instead of
    // stopping the run. A step the scene chose, or FIRE's first, still stops it.
    if (controls_.relaxation == Relaxation::fire && initial_time_step_ <= critical) {
      fire_.time_step = std::max(initial_time_step_, 0.5 * critical);
      fire_.alpha = fire_alpha_start;
      fire_.positive_steps = 0;
      return;
    }
    throw SimulationError("step " + std::to_string(world_.step) + ": time step " + format_number(world_.time_step) +
                          " s is too large for the contacts: the stiffest needs at most " + format_number(critical) +
                          " s");
  }
}

template <class S>
void BasicSimulation<S>::fire_mix() {
  auto& s = world_.particles;
  // The power counts rotations too, and the mixing turns each kind of velocity towards its own force
  // with its own scale, |v|/|F| for translations and |w|/|tau| for rotations (mm/s per N/mm, rad/s per
  // N mm/mm): one shared scale would mix incommensurable units.
  double power = 0, v2 = 0, f2 = 0, w2 = 0, t2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    power += dot(s.force[i], s.velocity[i]) + spin_dot(s.torque[i], s.angular_velocity[i]);
    v2 += dot(s.velocity[i], s.velocity[i]);
    f2 += dot(s.force[i], s.force[i]);
    w2 += spin_dot(s.angular_velocity[i], s.angular_velocity[i]);
    t2 += spin_dot(s.torque[i], s.torque[i]);
  }
  if (power > 0) {
    const double mix = f2 > 0 ? fire_.alpha * std::sqrt(v2 / f2) : 0.0;
    const double mix_rotation = t2 > 0 ? fire_.alpha * std::sqrt(w2 / t2) : 0.0;
    // Each body on its own, so in parallel (the sums above keep one order: a parallel reduction's would
    // depend on the thread count).
    const double keep = 1 - fire_.alpha;
    const long n = static_cast<long>(s.size());
    auto* velocity = s.velocity.data();
    auto* angular_velocity = s.angular_velocity.data();
    const auto* force = s.force.data();
    const auto* torque = s.torque.data();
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
    std::fill(s.velocity.begin(), s.velocity.end(), typename S::Vector{});
    std::fill(s.angular_velocity.begin(), s.angular_velocity.end(), typename S::Spin{});
  }
  world_.time_step = fire_.time_step;
}

// Velocity Verlet in two fused passes over the particles, each in parallel (every particle on its own,
// so the thread count changes nothing): the half kick, the drift and the clearing of the force the kick
// used; then, after the forces, the second half kick with the check that every position and force is
// finite (the particle named only when one is not). Inside run() the second pass may ride in the next
// step's first (simulation.hpp, advance).
template <class S>
void BasicSimulation<S>::step() {
  advance(true);
  finish_kick();
}

template <class S>
void BasicSimulation<S>::advance(bool record_pair_forces) {
  auto& s = world_.particles;
  const double dt = world_.time_step;
  const long n = static_cast<long>(s.size());
  if (inverse_mass_.size() != s.size()) take_inverse_masses();
  const HalfKick<S> kick{s.velocity.data(),    s.angular_velocity.data(), s.force.data(),      s.torque.data(),
                         inverse_mass_.data(), inverse_inertia_.data(),   s.constraint.data(), 0.5 * dt};
  // The contact list's displacement check rides in this pass too (dem/contact_list.hpp).
  const auto& searched = world_.contacts.searched_at();
  const FirstPass<S> pass{kick,
                          s.position.data(),
                          s.angle.data(),
                          searched.size() == s.size() ? searched.data() : nullptr,
                          world_.contacts.half_skin_squared(),
                          dt,
                          n,
                          world_.threads};
  const FirstPassResult result = kick_pending_ ? pass.template run<true>() : pass.template run<false>();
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

template <class S>
void BasicSimulation<S>::finish_kick() {
  if (!kick_pending_) return;
  auto& s = world_.particles;
  const double h = 0.5 * world_.time_step;
  const long n = static_cast<long>(s.size());
  const auto* x = s.position.data();
  const HalfKick<S> kick{s.velocity.data(),    s.angular_velocity.data(), s.force.data(),      s.torque.data(),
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

template <class S>
RunReport BasicSimulation<S>::run(const std::function<bool(const BasicSimulation&)>& on_step,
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

template class BasicSimulation<Planar>;
template class BasicSimulation<Spatial>;

}  // namespace vac::dem
