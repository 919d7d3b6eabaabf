#pragma once
// The force of one contact: a stateless kernel over the pair's geometry, velocities and tangential
// history. The normal laws are analytic/contact_laws.hpp's, shared with the network solves.
//
// Normal: F = F_elastic(delta) - c v_n (compression positive, never tensile), v_n the separating speed,
// c = 2 zeta sqrt(m* k(delta)) with k the law's tangent stiffness and zeta = -ln e / sqrt(pi^2 + ln^2 e)
// (exact restitution e for the linear law; for Hertz the same zeta on the tangent stiffness gives e
// only approximately, within a few % for e >= 0.5).
// Tangential (friction mu > 0): a spring k_t = ratio * k(delta) on the accumulated tangential slip,
// capped at Coulomb's mu F (the spring then slides back to the cap). In 2D the tangent line is one
// direction, t = n rotated by +90 degrees, so the spring is one signed length along t: as the contact
// turns it stays in the new tangent line at constant length (LAMMPS' pair granular projects its 3D
// spring onto the tangent plane and rescales it to its old length, which in 2D is the same thing, the
// sign kept while the contact turns less than 90 degrees in a step). The slip rate is that of the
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
#include "core/vec2.hpp"

namespace vac::dem {

enum class NormalLaw { linear, hertz };

struct ContactLawParameters {
  NormalLaw law = NormalLaw::hertz;
  double linear_stiffness_MPa = 1e4;  // k_n of the linear law [N/mm per mm of overlap; in 3D: N/mm]
  HertzContactLaw hertz;
  double damping_ratio = 0;                  // zeta, from the restitution coefficient
  double friction = 0;                       // mu
  double tangential_stiffness_ratio = 0.79;  // k_t / k_n; Mindlin's 2(1 - nu)/(2 - nu) for nu = 0.35
};

inline double damping_ratio_from_restitution(double e) {
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(3.14159265358979323846 * 3.14159265358979323846 + l * l);
}

struct PairInput {
  Vec2 normal;     // unit, i -> j
  double overlap;  // mm; <= 0 for a candidate out of contact (zero forces)
  double radius_i, radius_j, reduced_mass;
  double hertz_coefficient;  // K of the pair (hertz_coefficient(law, r_i, r_j)), cached by the caller
  Vec2 relative_velocity;    // v_j - v_i at the centres, mm/s
  double omega_i, omega_j;   // rad/s
  double time_step;          // s, over which the tangential spring advances (World::elapsed)
};

// The force on j is normal_force n + tangential_force t (i gets the opposite); the torques follow from
// the lever arms (pair_torques).
struct PairOutput {
  double normal_force;      // N/mm, compression positive
  double tangential_force;  // N/mm, along t
  double stiffness;         // N/mm per mm, the normal tangent stiffness (for the time-step check)
};

// The variant of the law a run needs, fixed for the whole pair loop so that it compiles without the
// branches of the others: Hertz or linear, with or without a dashpot, with or without friction.
struct LawVariant {
  bool hertz, damped, friction;
};
inline LawVariant variant_of(const ContactLawParameters& p, double other_friction) {
  return {p.law == NormalLaw::hertz, p.damping_ratio > 0, p.friction > 0 || other_friction > 0};
}

// `tangential_spring`: mm along t, the pair's history, advanced in place. `friction`: the pair's mu
// (a bead's contact takes the chain's). A candidate not in contact (overlap <= 0) gets zero forces and
// loses its history, without a branch (each choice is a select): in a packing where a random part of
// the candidates touches, a branch would be mispredicted on every other pair. Sliding is a branch: it
// is rare in the dense packings where speed matters, and it costs a division.
template <bool Hertz, bool Damped, bool Friction>
inline PairOutput contact_force(const ContactLawParameters& p, double friction, const PairInput& in,
                                double& tangential_spring) {
  const bool touching = in.overlap > 0;
  const double overlap = touching ? in.overlap : 0.0;
  double elastic, k;
  if constexpr (Hertz) {  // hertz_response, without its branch: the root of 0 is 0
    const double root = std::sqrt(overlap);
    elastic = in.hertz_coefficient * overlap * root;
    k = 1.5 * in.hertz_coefficient * root;
  } else {
    k = touching ? p.linear_stiffness_MPa : 0.0;
    elastic = k * overlap;
  }
  double fn = elastic;
  if constexpr (Damped)
    fn -= 2.0 * p.damping_ratio * std::sqrt(in.reduced_mass * k) * dot(in.relative_velocity, in.normal);
  fn = fn > 0 ? fn : 0.0;
  PairOutput out{fn, 0.0, k};
  if constexpr (Friction) {
    const Vec2 t{-in.normal.y, in.normal.x};
    const double v_t = dot(in.relative_velocity, t) - (in.omega_i * in.radius_i + in.omega_j * in.radius_j);
    double spring = touching ? tangential_spring + v_t * in.time_step : 0.0;
    const double kt = p.tangential_stiffness_ratio * k;
    double ft = -kt * spring;
    const double cap = friction * fn;
    if (std::fabs(ft) > cap) {
      ft = ft > 0 ? cap : -cap;
      spring = kt > 0 ? -ft / kt : 0.0;
    }
    tangential_spring = spring;
    out.tangential_force = ft;
  } else {
    tangential_spring = 0;
  }
  return out;
}

// The torques of the tangential force f t on j (and -f t on i) about each centre, from the contact
// point at r - delta/2 along the line of centres (derivation above): -arm f for both, since n x t = 1.
struct PairTorques {
  double on_i, on_j;  // N mm/mm
};
inline PairTorques pair_torques(double radius_i, double radius_j, double overlap, double tangential_force) {
  return {-(radius_i - 0.5 * overlap) * tangential_force, -(radius_j - 0.5 * overlap) * tangential_force};
}

}  // namespace vac::dem
