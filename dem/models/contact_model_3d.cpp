#include "dem/models/contact_model_3d.hpp"

#include "dem/models/sphere_pair_loop.hpp"

#include <omp.h>

#include <algorithm>

#include "dem/figure_keys.hpp"
#include "dem/simulation_error.hpp"

namespace vac::dem {

namespace sphere_pairs {
// dem/models/contact_model_3d_avx512.cpp, compiled for AVX-512.
void sum_block_avx512(const Arrays& a, std::size_t begin, std::size_t end, std::uint32_t last, Vec3* force,
                      Vec3* torque, Effect* block_cross, ContactList3D::NormalForceSum& normal_sum, bool sum_normal,
                      double& stiffest, double& deepest);
}  // namespace sphere_pairs

namespace {
using sphere_pairs::Effect;
}  // namespace

ContactModel3D::ContactModel3D(ContactLawParameters parameters, double linear_stiffness_N_per_mm)
    : parameters_(parameters), linear_stiffness_(linear_stiffness_N_per_mm) {
  law_.damping_ratio = parameters_.damping_ratio;
  law_.tangential_stiffness_ratio = parameters_.tangential_stiffness_ratio;
  law_.linear = parameters_.law == NormalLaw::linear;
  mode_factor_ = parameters_.friction > 0 ? std::max(1.0, 3.5 * parameters_.tangential_stiffness_ratio) : 1.0;
  damping_factor_ = std::sqrt(1.0 + law_.damping_ratio * law_.damping_ratio) - law_.damping_ratio;
}

void ContactModel3D::initialise(World& w) {
  for (double m : w.particles.mass) min_mass_ = std::min(min_mass_, m);
}

void ContactModel3D::refresh_coefficients(World& w) {
  ContactList3D& list = w.contacts;
  const auto& s = w.particles;
  const long pairs = static_cast<long>(list.candidate_count());
  const std::uint32_t *first = list.first().data(), *second = list.second().data();
  double* coefficient = list.pair_cache().data();
  const HertzContactLaw hertz = parameters_.hertz;
  const bool linear = law_.linear;
  const double k_linear = linear_stiffness_;
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
  for (long c = 0; c < pairs; ++c)
    if (std::isnan(coefficient[c]))
      coefficient[c] = linear ? k_linear : hertz_coefficient_3d(hertz, s.radius[first[c]], s.radius[second[c]]);
  generation_ = list.generation();
}

void ContactModel3D::add_forces(World& w) {
  ContactList3D& list = w.contacts;
  list.update(w.particles, w.threads);
  if (list.generation() != generation_) refresh_coefficients(w);
  auto& s = w.particles;
  const sphere_pairs::Arrays kernel{list.first().data(),
                                    list.second().data(),
                                    list.spring().data(),
                                    list.normal_force().data(),
                                    list.tangential_force().data(),
                                    list.pair_cache().data(),
                                    s.position.data(),
                                    s.velocity.data(),
                                    s.angular_velocity.data(),
                                    s.radius.data(),
                                    s.mass.data(),
                                    law_,
                                    parameters_.friction,
                                    w.elapsed,
                                    parameters_.damping_ratio > 0,
                                    w.record_pair_forces};
  const std::uint32_t* second = kernel.second;
  Vec3* force = s.force.data();
  Vec3* torque = s.torque.data();
  const auto& block_start = list.block_start();
  const std::size_t block = list.block_size();
  const long blocks = static_cast<long>(block_start.size()) - 1;
  const auto& cross = list.cross();
  cross_effects_.resize(cross.size());
  Effect* effects = cross_effects_.data();
  auto& normal_sums = list.block_normal_sums();
  const bool sum_normal = w.sum_normal_forces;
  const int path = use_lanes_ ? (use_avx512_ ? 8 : 2) : 1;
  if (sum_normal) normal_sums.assign(static_cast<std::size_t>(std::max(blocks, 0L)), {});
  double stiffest = 0, deepest = 0;
  // Each block by one thread, its pairs in (i, j) order: a pair's effect is added to its two particles
  // (interior) or kept for the cross pass (below), in pair order whichever path evaluated it.
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1 && blocks > 1) \
    reduction(max                                                                                 \
              : stiffest, deepest)
  for (long b = 0; b < blocks; ++b) {
    const sphere_pairs::Arrays k = kernel;
    const std::size_t begin = block_start[static_cast<std::size_t>(b)],
                      end = block_start[static_cast<std::size_t>(b) + 1];
    const std::uint32_t last = static_cast<std::uint32_t>((static_cast<std::size_t>(b) + 1) * block);
    Effect* block_cross =
        effects + (std::lower_bound(cross.begin(), cross.end(), static_cast<std::uint32_t>(begin)) - cross.begin());
    ContactList3D::NormalForceSum normal_sum;
    if (path == 8)
      sphere_pairs::sum_block_avx512(k, begin, end, last, force, torque, block_cross, normal_sum, sum_normal, stiffest,
                                     deepest);
    else if (path == 2)
      sphere_pairs::sum_block<lanes::v2d>(k, begin, end, last, force, torque, block_cross, normal_sum, sum_normal,
                                          stiffest, deepest);
    else
      sphere_pairs::sum_block<double>(k, begin, end, last, force, torque, block_cross, normal_sum, sum_normal, stiffest,
                                      deepest);
    if (sum_normal) normal_sums[static_cast<std::size_t>(b)] = normal_sum;
  }
  const auto& owners = list.cross_particles();
  const auto& start = list.cross_incident_start();
  const auto& incident = list.cross_incident();
  const long owner_count = static_cast<long>(owners.size());
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
  for (long q = 0; q < owner_count; ++q) {
    const std::uint32_t p = owners[static_cast<std::size_t>(q)];
    for (std::uint32_t m = start[static_cast<std::size_t>(q)]; m < start[static_cast<std::size_t>(q) + 1]; ++m) {
      const Effect& x = effects[incident[m]];
      if (second[cross[incident[m]]] == p)
        force[p] += x.on_j, torque[p] += x.torque_j;
      else
        force[p] -= x.on_j, torque[p] += x.torque_i;
    }
  }
  stiffest_ = stiffest;
  deepest_ = deepest;
  list.forces_changed(w.record_pair_forces, sum_normal);
}

double ContactModel3D::critical_time_step(const World& w, double load_scale) const {
  double k = 0;
  if (law_.linear) {
    k = linear_stiffness_;
  } else {
    double r_max = 0;
    for (double r : w.particles.radius) r_max = std::max(r_max, r);
    const double K = hertz_coefficient_3d(parameters_.hertz, r_max, r_max);
    k = hertz_tangent_stiffness(K, hertz_overlap_for_force(K, 10 * std::max(load_scale, 1e-12)));
  }
  return k > 0 ? critical_for_stiffness(k) : INFINITY;
}

double ContactModel3D::current_critical_time_step(const World&) const {
  return stiffest_ > 0 ? critical_for_stiffness(stiffest_) : INFINITY;
}

void ContactModel3D::check_health(const World& w, const RunControls& controls) const {
  check_runaway_overlap(deepest_, w.step, controls.runaway_overlap_fraction);
}

void ContactModel3D::report(ModelFigures& f, const World&) const {
  f.scalars.push_back({figure::stiffest_contact_N_per_mm, stiffest_});
  f.scalars.push_back({figure::largest_overlap_fraction, deepest_});
}

}  // namespace vac::dem
