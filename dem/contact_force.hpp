#pragma once
// The force of one contact: a stateless kernel over the pair's geometry, velocities and tangential
// history. The normal laws are analytic/contact_laws.hpp's, shared with the network solves.
//
// Normal: F = F_elastic(delta) - c v_n (compression positive, never tensile), v_n the separating speed,
// c = 2 zeta sqrt(m* k(delta)) with k the law's tangent stiffness and zeta = -ln e / sqrt(pi^2 + ln^2 e)
// (exact restitution e for the linear law; for Hertz the same zeta on the tangent stiffness gives e
// only approximately, within a few % for e >= 0.5).
// Tangential (friction mu > 0): a spring k_t = ratio * k(delta) on the accumulated tangential slip,
// capped at Coulomb's mu F (the spring then slides back to the cap). As the contact turns, the spring
// is rotated into the new tangent line at constant length (LAMMPS' pair granular projects it and
// rescales it to its old length, which in 2D is the same rotation). The slip rate is that of the
// material points at r_i and r_j from the centres, (v_j - v_i).t - (w_i r_i + w_j r_j), as in LAMMPS'
// pair granular.
//
// Torques act at the contact point, the same point for both disks: r_i - delta/2 from centre i and
// r_j - delta/2 from centre j along the line of centres. The two lever arms then add up to the centre
// distance d = r_i + r_j - delta, and the pair of tangential forces (f t on j, -f t on i) has zero net
// moment about any point: the forces' couple is d f (cross(d n, f t) = d f with t = n rotated by +90
// degrees), the torques are -l_i f and -l_j f, and d - l_i - l_j = 0. Lever arms r_i and r_j would add
// up to r_i + r_j and leave a spurious couple -delta f on every sticking or sliding contact, which
// nothing in a free cluster under the atmospheric pressure (zero resultant, zero moment) could absorb.
#include <cmath>

#include "analytic/contact_laws.hpp"
#include "analytic/vec2.hpp"

namespace vac::dem {

enum class NormalLaw { linear, hertz };

struct ContactLawParameters {
  NormalLaw law = NormalLaw::hertz;
  double linear_stiffness_MPa = 1e4;  // k_n of the linear law [N/mm per mm of overlap]
  HertzContactLaw hertz;
  double damping_ratio = 0;            // zeta, from the restitution coefficient
  double friction = 0;                 // mu
  double tangential_stiffness_ratio = 0.79;  // k_t / k_n; Mindlin's 2(1 - nu)/(2 - nu) for nu = 0.35
};

inline double damping_ratio_from_restitution(double e) {
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(3.14159265358979323846 * 3.14159265358979323846 + l * l);
}

struct PairInput {
  Vec2 normal;        // unit, i -> j
  double overlap;     // mm, > 0
  double radius_i, radius_j, reduced_mass;
  double hertz_coefficient;  // K of the pair (hertz_coefficient(law, r_i, r_j)), cached by the caller
  Vec2 relative_velocity;   // v_j - v_i at the centres, mm/s
  double omega_i, omega_j;  // rad/s
  double time_step;         // s, over which the tangential spring advances (World::elapsed)
};

struct PairOutput {
  double normal_force;  // N/mm, compression positive
  double stiffness;     // N/mm per mm, the normal tangent stiffness (for the time-step check)
  Vec2 force_on_j;      // N/mm
  double torque_on_i, torque_on_j;  // N mm/mm
};

inline PairOutput contact_force(const ContactLawParameters& p, const PairInput& in, Vec2& tangential_spring) {
  const ElasticResponse e = p.law == NormalLaw::linear ? linear_response(p.linear_stiffness_MPa, in.overlap)
                                                        : hertz_response(in.hertz_coefficient, in.overlap);
  const double elastic = e.force, k = e.stiffness;
  const double v_n = dot(in.relative_velocity, in.normal);
  double fn = elastic;
  if (p.damping_ratio > 0) fn -= 2.0 * p.damping_ratio * std::sqrt(in.reduced_mass * k) * v_n;
  if (fn < 0) fn = 0;
  PairOutput out{fn, k, fn * in.normal, 0.0, 0.0};
  if (p.friction > 0) {
    const Vec2 t{-in.normal.y, in.normal.x};
    // Slip velocity of j's contact point relative to i's: (v_j - v_i) - (w_i r_i + w_j r_j) t, tangential part.
    const double v_t = dot(in.relative_velocity, t) - (in.omega_i * in.radius_i + in.omega_j * in.radius_j);
    // Keep the spring in the tangent plane as the contact turns, at its length.
    const double along_t = dot(tangential_spring, t);
    const double length = norm(tangential_spring);
    Vec2 spring = (along_t >= 0 ? length : -length) * t;
    spring += v_t * in.time_step * t;
    const double kt = p.tangential_stiffness_ratio * k;
    Vec2 ft = -kt * spring;  // on j
    const double cap = p.friction * fn;
    const double ft_norm = norm(ft);
    if (ft_norm > cap) {
      ft = (ft_norm > 0 ? cap / ft_norm : 0.0) * ft;
      spring = kt > 0 ? (-1.0 / kt) * ft : Vec2{};
    }
    tangential_spring = spring;
    out.force_on_j += ft;
    const double arm_i = in.radius_i - 0.5 * in.overlap, arm_j = in.radius_j - 0.5 * in.overlap;
    out.torque_on_i = cross(arm_i * in.normal, -1.0 * ft);
    out.torque_on_j = cross(-arm_j * in.normal, ft);
  }
  return out;
}

}  // namespace vac::dem
