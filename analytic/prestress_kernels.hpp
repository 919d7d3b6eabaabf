#pragma once
// Stateless force kernels of the vacuum prestress on one covered arc of an edge particle (eqs. 1-7).
// The closed-form calculator, the skin of any packing and the DEM's atmospheric pressure Model all call
// these, so the three can only differ in geometry, never in the force law.
//
// Units: radii in mm, P_v in MPa = N/mm^2, forces in N/mm of depth, torques in N mm/mm.
#include <cmath>

#include "analytic/fast_sin.hpp"
#include "core/vec2.hpp"

namespace vac {

// Eq. 1, Young-Laplace in 2D: tension of a skin arc of radius R_s under pressure P_v.
constexpr double skin_force(double skin_radius_mm, double pressure_MPa) { return skin_radius_mm * pressure_MPa; }

// sin and cos of alpha/2. The kernels take these rather than alpha because a caller may know alpha's
// distance from pi or from 2 pi better than alpha itself, and then
//   cos(alpha/2) = sin((pi - alpha)/2)   keeps its relative accuracy near alpha = pi, and
//   sin(alpha/2) = sin((2 pi - alpha)/2) keeps it near alpha = 2 pi.
struct HalfAngle {
  double sin = 0;
  double cos = 0;
};
// Every argument here is a half-angle in [-pi/2, pi/2], so fast_sin_of_half_angle serves.
inline HalfAngle half_angle(double alpha_rad, double pi_minus_alpha_rad, double two_pi_minus_alpha_rad) {
  const double s =
      fast_sin_of_half_angle(0.5 * (alpha_rad <= two_pi_minus_alpha_rad ? alpha_rad : two_pi_minus_alpha_rad));
  return {s, fast_sin_of_half_angle(0.5 * pi_minus_alpha_rad)};
}

// Eq. 2: resultant of P_v on a covered arc of angle alpha: the chord 2 R_p sin(alpha/2) times P_v.
constexpr double direct_force(double particle_radius_mm, HalfAngle half, double pressure_MPa) {
  return 2.0 * particle_radius_mm * pressure_MPa * half.sin;
}

// Eq. 5 (eq. 3 when the radii are equal): the two skin tensions, tangent at the ends of the covered arc,
// projected on its bisector: each has the component T sin(alpha/2).
constexpr double indirect_force(double skin_radius_start_mm, double skin_radius_end_mm, HalfAngle half,
                                double pressure_MPa) {
  return (skin_radius_start_mm + skin_radius_end_mm) * pressure_MPa * half.sin;
}

// The part across the bisector, positive towards the arc's end: (T_end - T_start) cos(alpha/2).
constexpr double across_bisector_force(double skin_radius_start_mm, double skin_radius_end_mm, HalfAngle half,
                                       double pressure_MPa) {
  return (skin_radius_end_mm - skin_radius_start_mm) * pressure_MPa * half.cos;
}

// Eq. 7: both tensions act tangentially at radius R_p, so their moment about the centre is
// (T_end - T_start) R_p, counter-clockwise positive when the arc runs counter-clockwise.
constexpr double skin_torque(double particle_radius_mm, double skin_radius_start_mm, double skin_radius_end_mm,
                             double pressure_MPa) {
  return (skin_radius_end_mm - skin_radius_start_mm) * pressure_MPa * particle_radius_mm;
}

// The same forces as vectors, for a covered arc that runs counter-clockwise from its start through
// alpha to its end. The skin leaving the start point runs clockwise, along -(tangent); the one leaving the
// end point runs counter-clockwise, along +(tangent).
struct ArcPrestress {
  Vec2 direct;        // N/mm, through the centre, along the inward bisector
  Vec2 skin_start;    // N/mm, applied at the start inflection point
  Vec2 skin_end;      // N/mm, applied at the end inflection point
  Vec2 total;         // N/mm
  double torque = 0;  // N mm/mm about the particle centre, counter-clockwise positive
};

// From the unit directions of the arc's two ends (the skin's evaluation has them from rotations, not
// angles). 2 sin(alpha/2) times the bisector is the chord e - s turned clockwise, so the direct force
// needs neither alpha nor the bisector's angle.
inline ArcPrestress covered_arc_prestress(double particle_radius_mm, Vec2 start_direction, Vec2 end_direction,
                                          double skin_radius_start_mm, double skin_radius_end_mm, double pressure_MPa) {
  const Vec2 s = start_direction, e = end_direction;
  const double chord_pressure = particle_radius_mm * pressure_MPa;
  ArcPrestress p;
  p.direct = chord_pressure * Vec2{s.y - e.y, e.x - s.x};
  p.skin_start = skin_force(skin_radius_start_mm, pressure_MPa) * Vec2{s.y, -s.x};
  p.skin_end = skin_force(skin_radius_end_mm, pressure_MPa) * Vec2{-e.y, e.x};
  p.total = p.direct + p.skin_start + p.skin_end;
  p.torque = skin_torque(particle_radius_mm, skin_radius_start_mm, skin_radius_end_mm, pressure_MPa);
  return p;
}

}  // namespace vac
