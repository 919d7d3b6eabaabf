#include "dem/contact_model.hpp"

#include <algorithm>

namespace vac::dem {

void ContactModel::add_forces(World& w) {
  ParticleState& s = w.particles;
  w.contacts.update(s, w.threads);
  auto& pairs = w.contacts.candidates();
  const long count = static_cast<long>(pairs.size());
  double stiffest = 0, deepest = 0;
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1) reduction(max : stiffest, deepest)
  for (long c = 0; c < count; ++c) {
    ContactPair& p = pairs[static_cast<std::size_t>(c)];
    const Vec2 d = s.position[p.j] - s.position[p.i];
    const double distance = norm(d);
    p.normal = (1.0 / distance) * d;
    p.overlap = s.radius[p.i] + s.radius[p.j] - distance;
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
                       w.time_step};
    const PairOutput out = contact_force(parameters_, in, p.tangential_spring);
    p.normal_force = out.normal_force;
    p.force_on_j = out.force_on_j;
    p.torque_on_i = out.torque_on_i;
    p.torque_on_j = out.torque_on_j;
    stiffest = std::max(stiffest, out.stiffness);
    deepest = std::max(deepest, p.overlap / std::min(s.radius[p.i], s.radius[p.j]));
  }
  w.contacts.forces_changed();
  w.stiffest_contact = stiffest;
  w.largest_overlap_fraction = deepest;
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

}  // namespace vac::dem
