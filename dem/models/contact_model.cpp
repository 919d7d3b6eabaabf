#include "dem/models/contact_model.hpp"

#include <algorithm>

#include "dem/scene_spec.hpp"
#include "dem/simulation_error.hpp"

namespace vac::dem {

ContactLawParameters contact_law_of(const MaterialSpec& m, NormalLaw law, double linear_stiffness_MPa) {
  ContactLawParameters p;
  p.law = law;
  p.linear_stiffness_MPa = linear_stiffness_MPa;
  p.hertz = m.hertz_law();
  p.damping_ratio = damping_ratio_from_restitution(m.restitution);
  p.friction = m.friction;
  p.tangential_stiffness_ratio = m.tangential_stiffness_ratio;
  return p;
}

std::unique_ptr<Model> ContactModelSpec::create(const SceneSpec& scene) const {
  return std::make_unique<ContactModel>(contact_law_of(scene.material, law, linear_stiffness_MPa));
}

void ContactModelSpec::describe(SpecWriter& out) const {
  out.value("law", law == NormalLaw::hertz ? "hertz" : "linear");
  out.value("normal_stiffness_MPa", linear_stiffness_MPa);
}

std::shared_ptr<const ModelSpec> read_contact_model(const io::TomlTable& t, const SceneSpec&) {
  t.only_keys({"type", "law", "normal_stiffness_MPa"});
  auto spec = std::make_shared<ContactModelSpec>();
  spec->law = t.choice("law", "hertz", {"hertz", "linear"}) == "hertz" ? NormalLaw::hertz : NormalLaw::linear;
  if (spec->law == NormalLaw::hertz && t.has("normal_stiffness_MPa"))
    t.fail("normal_stiffness_MPa", "belongs to law = \"linear\"; the Hertz law takes its stiffness from [material]");
  spec->linear_stiffness_MPa = t.positive("normal_stiffness_MPa", 1e4);
  return spec;
}

void ContactModel::add_forces(World& w) {
  w.contacts.update(w.particles, w.chain, w.threads);
  if (w.contacts.generation() != generation_) refresh_coefficients(w);
  const LawVariant v = variant_of(parameters_, w.chain.count > 0 ? w.chain.friction : 0.0);
  const int key = (v.hertz ? 4 : 0) | (v.damped ? 2 : 0) | (v.friction ? 1 : 0);
  switch (key) {
    case 0: sum_pairs<false, false, false>(w); break;
    case 1: sum_pairs<false, false, true>(w); break;
    case 2: sum_pairs<false, true, false>(w); break;
    case 3: sum_pairs<false, true, true>(w); break;
    case 4: sum_pairs<true, false, false>(w); break;
    case 5: sum_pairs<true, false, true>(w); break;
    case 6: sum_pairs<true, true, false>(w); break;
    default: sum_pairs<true, true, true>(w); break;
  }
  w.contacts.forces_changed();
}

namespace {

// The pair loop's view of the arrays and the law. Each parallel loop works on its own copy, whose
// pointers the compiler can keep in registers (a shared one would be reloaded after every store).
template <bool Hertz, bool Damped, bool Friction>
struct PairKernel {
  const std::uint32_t* __restrict first;
  const std::uint32_t* __restrict second;
  double* __restrict spring;
  double* __restrict normal_force;
  double* __restrict tangential_force;
  const double* __restrict coefficient;
  const double* __restrict inverse_radius;
  const Vec2* __restrict position;
  const Vec2* __restrict velocity;
  const double* __restrict omega;
  const double* __restrict radius;
  const double* __restrict mass;
  ContactLawParameters law;
  double friction, bead_friction;  // mu of the scene's contacts and of a bead's
  std::size_t first_bead;          // SIZE_MAX without a bead chain
  double elapsed;                  // s, World::elapsed

  // Evaluates pair c, advances its spring and records its forces; a candidate not in contact gets zero
  // forces, and adding them leaves every sum as it was (the sums start at +0, so x + 0 = x exactly).
  template <class Effect>
  __attribute__((always_inline)) inline void evaluate(std::size_t c, Effect& e, double& stiffest, double& deepest) const {
    const std::uint32_t i = first[c], j = second[c];
    const Vec2 d = position[j] - position[i];
    const double distance = norm(d);
    const double overlap = radius[i] + radius[j] - distance;
    const Vec2 n = (1.0 / distance) * d;
    double reduced_mass = 0;
    if constexpr (Damped) reduced_mass = mass[i] * mass[j] / (mass[i] + mass[j]);
    const PairInput in{n, overlap, radius[i], radius[j], reduced_mass, coefficient[c], velocity[j] - velocity[i],
                       omega[i], omega[j], elapsed};
    // A bead's contact takes the chain's friction (the beads are the last bodies, so j is the bead).
    const double mu = j >= first_bead ? bead_friction : friction;
    const PairOutput out = contact_force<Hertz, Damped, Friction>(law, mu, in, spring[c]);
    normal_force[c] = out.normal_force;
    tangential_force[c] = out.tangential_force;
    e.on_j = out.normal_force * n + out.tangential_force * Vec2{-n.y, n.x};
    const PairTorques t = pair_torques(radius[i], radius[j], overlap, out.tangential_force);
    e.torque_i = t.on_i;
    e.torque_j = t.on_j;
    stiffest = std::max(stiffest, out.stiffness);
    deepest = std::max(deepest, overlap * std::max(inverse_radius[i], inverse_radius[j]));
  }
};

}  // namespace

template <bool Hertz, bool Damped, bool Friction>
void ContactModel::sum_pairs(World& w) {
  ParticleState& s = w.particles;
  ContactList& list = w.contacts;
  const PairKernel<Hertz, Damped, Friction> kernel{list.first().data(), list.second().data(), list.spring().data(),
      list.normal_force().data(), list.tangential_force().data(), coefficient_.data(), inverse_radius_.data(),
      s.position.data(), s.velocity.data(), s.angular_velocity.data(), s.radius.data(), s.mass.data(), parameters_,
      parameters_.friction, w.chain.friction, w.chain.count > 0 ? w.chain.first : SIZE_MAX, w.elapsed};
  const std::uint32_t* first = kernel.first;
  const std::uint32_t* second = kernel.second;
  Vec2* force = s.force.data();
  double* torque = s.torque.data();

  // Interior pairs: each block's own particles, by one thread, in (i, j) order. The pairs of one i are
  // consecutive, so i's sum is carried in registers from its first pair to its last (the same order of
  // additions as through memory).
  const auto& block_start = list.block_start();
  const std::size_t block = list.block_size();
  const long blocks = static_cast<long>(block_start.size()) - 1;
  double stiffest = 0, deepest = 0;
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1) reduction(max : stiffest, deepest)
  for (long b = 0; b < blocks; ++b) {
    const auto k = kernel;
    const std::size_t begin = block_start[static_cast<std::size_t>(b)], end = block_start[static_cast<std::size_t>(b) + 1];
    if (begin == end) continue;
    const std::uint32_t last = static_cast<std::uint32_t>((static_cast<std::size_t>(b) + 1) * block);
    std::uint32_t current = first[begin];
    Vec2 force_i = force[current];
    double torque_i = torque[current];
    PairEffect e;
    for (std::size_t c = begin; c < end; ++c) {
      const std::uint32_t i = first[c], j = second[c];
      if (i != current) {
        force[current] = force_i;
        torque[current] = torque_i;
        current = i;
        force_i = force[i];
        torque_i = torque[i];
      }
      if (j >= last) continue;  // a cross pair
      k.evaluate(c, e, stiffest, deepest);
      force_i -= e.on_j;
      torque_i += e.torque_i;
      force[j] += e.on_j;
      torque[j] += e.torque_j;
    }
    force[current] = force_i;
    torque[current] = torque_i;
  }
  // Cross pairs: evaluated in parallel, then added to each particle in (i, j) order after its interior ones.
  const auto& cross = list.cross();
  cross_effects_.resize(cross.size());
  PairEffect* effects = cross_effects_.data();
  const long cross_count = static_cast<long>(cross.size());
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1) reduction(max : stiffest, deepest)
  for (long q = 0; q < cross_count; ++q) {
    const auto k = kernel;
    k.evaluate(cross[static_cast<std::size_t>(q)], effects[q], stiffest, deepest);
  }
  const auto& owners = list.cross_particles();
  const auto& start = list.cross_incident_start();
  const auto& incident = list.cross_incident();
  const long owner_count = static_cast<long>(owners.size());
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
  for (long q = 0; q < owner_count; ++q) {
    const std::uint32_t p = owners[static_cast<std::size_t>(q)];
    for (std::uint32_t k = start[static_cast<std::size_t>(q)]; k < start[static_cast<std::size_t>(q) + 1]; ++k) {
      const PairEffect& e = effects[incident[k]];
      if (second[cross[incident[k]]] == p) force[p] += e.on_j, torque[p] += e.torque_j;
      else force[p] -= e.on_j, torque[p] += e.torque_i;
    }
  }
  stiffest_ = stiffest;
  deepest_ = deepest;
}

void ContactModel::refresh_coefficients(const World& w) {
  const ContactList& list = w.contacts;
  const ParticleState& s = w.particles;
  coefficient_.resize(list.candidate_count());
  for (std::size_t c = 0; c < coefficient_.size(); ++c)
    coefficient_[c] = hertz_coefficient(parameters_.hertz, s.radius[list.first()[c]], s.radius[list.second()[c]]);
  inverse_radius_.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) inverse_radius_[i] = 1.0 / s.radius[i];
  generation_ = list.generation();
}

void ContactModel::initialise(World& w) {
  for (double m : w.particles.mass) min_mass_ = std::min(min_mass_, m);
  if (w.chain.count > 0 && w.chain.friction > 0) mode_factor_ = std::max(1.0, 3.0 * parameters_.tangential_stiffness_ratio);
}

double ContactModel::critical_time_step(const World& w, double load_scale) const {
  double k = 0;
  if (parameters_.law == NormalLaw::linear) {
    k = parameters_.linear_stiffness_MPa;
  } else {
    double r_max = 0;
    for (double r : w.particles.radius) r_max = std::max(r_max, r);
    const double K = hertz_coefficient(parameters_.hertz, r_max, r_max);
    k = hertz_tangent_stiffness(K, hertz_overlap_for_force(K, 10 * std::max(load_scale, 1e-12)));
  }
  return k > 0 ? critical_for_stiffness(k) : INFINITY;
}

double ContactModel::current_critical_time_step(const World&) const {
  return stiffest_ > 0 ? critical_for_stiffness(stiffest_) : INFINITY;
}

void ContactModel::check_health(const World& w, const RunControls& controls) const {
  if (deepest_ > controls.runaway_overlap_fraction)
    throw SimulationError("step " + std::to_string(w.step) + ": runaway overlap: a contact overlaps by " +
                          format_number(deepest_) + " of the smaller radius (limit " +
                          format_number(controls.runaway_overlap_fraction) +
                          "); the contacts are too soft for the loads, or the time step too large");
}

void ContactModel::report(ModelFigures& f, const World&) const {
  f.scalars.push_back({"stiffest_contact_N_per_mm_per_mm", stiffest_});
  f.scalars.push_back({"largest_overlap_fraction", deepest_});
}

}  // namespace vac::dem
