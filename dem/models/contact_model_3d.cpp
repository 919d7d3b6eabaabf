#include "dem/models/contact_model_3d.hpp"

#include <omp.h>

#include <algorithm>

#include "dem/figure_keys.hpp"
#include "dem/simulation_error.hpp"

namespace vac::dem {
namespace {

// What a lane type needs to gather its pairs' values and scatter its results.
template <class L>
struct Lanes;
template <>
struct Lanes<double> {
  static constexpr int width = 1;
  static double make(const double* v) { return v[0]; }
  static double get(double x, int) { return x; }
};
template <>
struct Lanes<lanes::v2d> {
  static constexpr int width = 2;
  static lanes::v2d make(const double* v) { return lanes::v2d{v[0], v[1]}; }
  static double get(lanes::v2d x, int k) { return x[k]; }
};

using Effect = ContactModel3D::PairEffect;

// The pair loop's view of the arrays and the law (a copy per thread, kept in registers).
struct SpherePairs {
  const std::uint32_t* first;
  const std::uint32_t* second;
  Vec3* spring;
  double* normal_force;
  Vec3* tangential_force;
  const double* coefficient;
  const double* inverse_radius;
  const Vec3* position;
  const Vec3* velocity;
  const Vec3* omega;
  const double* radius;
  const double* mass;
  SphereLawParameters law;
  double friction, elapsed;
  bool damped, record;

  // Pairs c .. c + width - 1, each lane the same operations as the scalar path (so the same bits):
  // their effects, their normal forces (N, 0 out of contact) and the largest stiffness and overlap.
  template <class L>
  void evaluate(std::size_t c, Effect* effect, double* fn, double& stiffest, double& deepest) const {
    constexpr int W = Lanes<L>::width;
    double g[22][W];  // gathered: d (3), v_j - v_i (3), w_i (3), w_j (3), r_i, r_j, m*, K, spring (3), ...
    for (int k = 0; k < W; ++k) {
      const std::uint32_t i = first[c + k], j = second[c + k];
      const Vec3 d = position[j] - position[i], dv = velocity[j] - velocity[i];
      g[0][k] = d.x, g[1][k] = d.y, g[2][k] = d.z;
      g[3][k] = dv.x, g[4][k] = dv.y, g[5][k] = dv.z;
      g[6][k] = omega[i].x, g[7][k] = omega[i].y, g[8][k] = omega[i].z;
      g[9][k] = omega[j].x, g[10][k] = omega[j].y, g[11][k] = omega[j].z;
      g[12][k] = radius[i], g[13][k] = radius[j];
      g[14][k] = damped ? mass[i] * mass[j] / (mass[i] + mass[j]) : 0.0;
      g[15][k] = coefficient[c + k];
      g[16][k] = spring[c + k].x, g[17][k] = spring[c + k].y, g[18][k] = spring[c + k].z;
      g[19][k] = std::max(inverse_radius[i], inverse_radius[j]);
    }
    const auto at = [&](int row) { return Lanes<L>::make(g[row]); };
    const Vec3Lanes<L> d{at(0), at(1), at(2)};
    const L distance = lanes::sqrt_of(dot(d, d));
    SpherePairInput<L> in;
    in.overlap = at(12) + at(13) - distance;
    in.normal = (lanes::splat<L>(1.0) / distance) * d;
    in.radius_i = at(12), in.radius_j = at(13);
    in.reduced_mass = at(14);
    in.hertz_coefficient = at(15);
    in.relative_velocity = {at(3), at(4), at(5)};
    in.omega_i = {at(6), at(7), at(8)};
    in.omega_j = {at(9), at(10), at(11)};
    Vec3Lanes<L> xi{at(16), at(17), at(18)};
    const SpherePairOutput<L> out =
        sphere_contact_force(law, lanes::splat<L>(friction), lanes::splat<L>(elapsed), in, xi);
    const auto vec = [](const Vec3Lanes<L>& v, int k) {
      return Vec3{Lanes<L>::get(v.x, k), Lanes<L>::get(v.y, k), Lanes<L>::get(v.z, k)};
    };
    for (int k = 0; k < W; ++k) {
      spring[c + k] = vec(xi, k);
      fn[k] = Lanes<L>::get(out.normal_force, k);
      if (record) normal_force[c + k] = fn[k], tangential_force[c + k] = vec(out.tangential_force, k);
      effect[k] = {vec(out.force_on_j, k), vec(out.torque_i, k), vec(out.torque_j, k)};
      stiffest = std::max(stiffest, Lanes<L>::get(out.stiffness, k));
      deepest = std::max(deepest, Lanes<L>::get(in.overlap, k) * g[19][k]);
    }
  }
};

void add_normal(ContactList3D::NormalForceSum& s, double normal_force) {
  const bool positive = normal_force > 0;
  s.sum += positive ? normal_force : 0.0;
  s.count += positive;
}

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
  if (inverse_radius_.size() != s.size()) {
    inverse_radius_.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) inverse_radius_[i] = 1.0 / s.radius[i];
  }
  generation_ = list.generation();
}

void ContactModel3D::add_forces(World& w) {
  ContactList3D& list = w.contacts;
  list.update(w.particles, w.threads);
  if (list.generation() != generation_) refresh_coefficients(w);
  auto& s = w.particles;
  const SpherePairs kernel{list.first().data(),
                           list.second().data(),
                           list.spring().data(),
                           list.normal_force().data(),
                           list.tangential_force().data(),
                           list.pair_cache().data(),
                           inverse_radius_.data(),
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
  const std::uint32_t* first = kernel.first;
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
  const bool sum_normal = w.sum_normal_forces, lanes = use_lanes_;
  if (sum_normal) normal_sums.assign(static_cast<std::size_t>(std::max(blocks, 0L)), {});
  double stiffest = 0, deepest = 0;
  // Each block by one thread, its pairs in (i, j) order: a pair's effect is added to its two particles
  // (interior) or kept for the cross pass (below), in pair order whether it came from a lane or not.
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1 && blocks > 1) \
    reduction(max                                                                                 \
              : stiffest, deepest)
  for (long b = 0; b < blocks; ++b) {
    const SpherePairs k = kernel;
    const std::size_t begin = block_start[static_cast<std::size_t>(b)],
                      end = block_start[static_cast<std::size_t>(b) + 1];
    const std::uint32_t last = static_cast<std::uint32_t>((static_cast<std::size_t>(b) + 1) * block);
    Effect* block_cross =
        effects + (std::lower_bound(cross.begin(), cross.end(), static_cast<std::uint32_t>(begin)) - cross.begin());
    ContactList3D::NormalForceSum normal_sum;
    Effect e[2];
    double fn[2];
    for (std::size_t c = begin; c < end;) {
      const int width = lanes && c + 1 < end ? 2 : 1;
      if (width == 2)
        k.evaluate<lanes::v2d>(c, e, fn, stiffest, deepest);
      else
        k.evaluate<double>(c, e, fn, stiffest, deepest);
      for (int q = 0; q < width; ++q, ++c) {
        if (sum_normal) add_normal(normal_sum, fn[q]);
        if (second[c] >= last) {
          *block_cross++ = e[q];
          continue;
        }
        const std::uint32_t i = first[c], j = second[c];
        force[i] -= e[q].on_j, torque[i] += e[q].torque_i;
        force[j] += e[q].on_j, torque[j] += e[q].torque_j;
      }
    }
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
  if (deepest_ > controls.runaway_overlap_fraction)
    throw SimulationError("step " + std::to_string(w.step) + ": runaway overlap: a contact overlaps by " +
                          format_number(deepest_) + " of the smaller radius (limit " +
                          format_number(controls.runaway_overlap_fraction) +
                          "); the contacts are too soft for the loads, or the time step too large");
}

void ContactModel3D::report(ModelFigures& f, const World&) const {
  f.scalars.push_back({figure::stiffest_contact_N_per_mm, stiffest_});
  f.scalars.push_back({figure::largest_overlap_fraction, deepest_});
}

}  // namespace vac::dem
