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
  ParticleState& s = w.particles;
  w.contacts.update(s, w.threads);
  auto& pairs = w.contacts.candidates();
  const ChainBodies& chain = w.chain;
  const long count = static_cast<long>(pairs.size());
  double stiffest = 0, deepest = 0;
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1) reduction(max : stiffest, deepest)
  for (long c = 0; c < count; ++c) {
    ContactPair& p = pairs[static_cast<std::size_t>(c)];
    const Vec2 d = s.position[p.j] - s.position[p.i];
    const double distance = norm(d);
    p.normal = (1.0 / distance) * d;
    p.overlap = s.radius[p.i] + s.radius[p.j] - distance;
    // A bead's contact takes the chain's friction; two beads joined by the chain's springs are no contact.
    const bool bead_contact = chain.count > 0 && chain.contains(p.j);
    if (bead_contact && chain.contains(p.i) && chain.joined(p.i - chain.first, p.j - chain.first)) p.overlap = 0;
    if (p.overlap <= 0) {  // a candidate not (or no longer) in contact: no force, no history
      p.tangential_spring = {};
      p.normal_force = 0;
      p.force_on_j = {};
      p.torque_on_i = p.torque_on_j = 0;
      continue;
    }
    const double mi = s.mass[p.i], mj = s.mass[p.j];
    if (p.hertz_coefficient == 0) p.hertz_coefficient = hertz_coefficient(parameters_.hertz, s.radius[p.i], s.radius[p.j]);
    const PairInput in{p.normal, p.overlap, s.radius[p.i], s.radius[p.j], mi * mj / (mi + mj), p.hertz_coefficient,
                       s.velocity[p.j] - s.velocity[p.i], s.angular_velocity[p.i], s.angular_velocity[p.j],
                       w.elapsed};
    const PairOutput out = contact_force(bead_contact ? chain_parameters_ : parameters_, in, p.tangential_spring);
    p.normal_force = out.normal_force;
    p.force_on_j = out.force_on_j;
    p.torque_on_i = out.torque_on_i;
    p.torque_on_j = out.torque_on_j;
    stiffest = std::max(stiffest, out.stiffness);
    deepest = std::max(deepest, p.overlap / std::min(s.radius[p.i], s.radius[p.j]));
  }
  w.contacts.forces_changed();
  stiffest_ = stiffest;
  deepest_ = deepest;
  const auto& start = w.contacts.incident_start();
  const auto& incident = w.contacts.incident();
  const long n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
  for (long li = 0; li < n; ++li) {
    const std::size_t i = static_cast<std::size_t>(li);
    Vec2 f;
    double t = 0;
    for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const ContactPair& p = pairs[incident[k]];
      if (p.j == i) f += p.force_on_j, t += p.torque_on_j;
      else f -= p.force_on_j, t += p.torque_on_i;
    }
    s.force[i] += f;
    s.torque[i] += t;
  }
}

void ContactModel::initialise(World& w) {
  for (double m : w.particles.mass) min_mass_ = std::min(min_mass_, m);
  chain_parameters_ = parameters_;
  chain_parameters_.friction = w.chain.friction;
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
